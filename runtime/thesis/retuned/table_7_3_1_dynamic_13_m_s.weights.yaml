# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_dynamic_13_m_s.yaml -o runtime/thesis/retuned -j 1
# dyn_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_dynamic_13_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 500.76 cm, dz 60.20 cm, udev 10.298 deg, objective 1561.99
# tuned: 0/1 failed, zmax 36.14 cm, dz 5.69 cm, udev 0.727 deg, objective 41.9053
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_dynamic_13_m_s.weights.yaml ...
variant: dyn_lat_hp25_runtime
weights:
  Q.X: 60.111054131288952
  Q.Y: 0.8298627836533673
  Q.psi: 4296.2415581218384
  R.delta: 0.0099973661173212644
  P.X: 8270.001040870693
  P.Y: 46683.931606869111
