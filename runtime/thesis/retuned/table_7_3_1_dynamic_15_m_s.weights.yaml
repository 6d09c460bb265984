# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_dynamic_15_m_s.yaml -o runtime/thesis/retuned -j 1
# dyn_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_dynamic_15_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 502.83 cm, dz 97.24 cm, udev 11.192 deg, objective 1601.18
# tuned: 0/1 failed, zmax 95.76 cm, dz 12.53 cm, udev 1.351 deg, objective 108.424
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_dynamic_15_m_s.weights.yaml ...
variant: dyn_lat_hp25_runtime
weights:
  Q.X: 464.15888336127819
  Q.Y: 1.5950234871629032
  Q.psi: 1136.4636663857207
  R.delta: 0.011093168985643503
  P.X: 100
  P.Y: 8990.6568100091445
