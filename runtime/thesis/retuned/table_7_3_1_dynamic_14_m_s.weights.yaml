# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_dynamic_14_m_s.yaml -o runtime/thesis/retuned -j 1
# dyn_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_dynamic_14_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 501.84 cm, dz 70.23 cm, udev 10.531 deg, objective 1573.12
# tuned: 0/1 failed, zmax 61.65 cm, dz 9.89 cm, udev 1.097 deg, objective 71.654
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_dynamic_14_m_s.weights.yaml ...
variant: dyn_lat_hp25_runtime
weights:
  Q.X: 666.66068040443258
  Q.Y: 143.34632554236492
  Q.psi: 4115.8895017322557
  R.delta: 0.86135209339978702
  P.X: 14.004878550466071
  P.Y: 16208.413626752901
