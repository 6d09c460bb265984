# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_kinematic_12_m_s.yaml -o runtime/thesis/retuned -j 1
# kin_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_kinematic_12_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 502.22 cm, dz 67.80 cm, udev 10.852 deg, objective 1571.11
# tuned: 0/1 failed, zmax 77.40 cm, dz 7.79 cm, udev 1.436 deg, objective 85.3337
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_kinematic_12_m_s.weights.yaml ...
variant: kin_lat_hp25_runtime
weights:
  Q.X: 3.1790268217680957
  Q.Y: 99.326945750058826
  Q.psi: 2.1169667209095495
  R.delta: 83.805196908045716
  P.X: 328.63464690859581
  P.Y: 107.76004118475625
