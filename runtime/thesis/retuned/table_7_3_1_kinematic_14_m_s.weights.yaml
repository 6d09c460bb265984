# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_kinematic_14_m_s.yaml -o runtime/thesis/retuned -j 1
# kin_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_kinematic_14_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 506.90 cm, dz 139.51 cm, udev 12.530 deg, objective 1647.67
# tuned: 1/1 failed, zmax 174.32 cm, dz 20.25 cm, udev 2.082 deg, objective 1194.78
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_kinematic_14_m_s.weights.yaml ...
variant: kin_lat_hp25_runtime
weights:
  Q.X: 19.091160806525508
  Q.Y: 6596.7483932268515
  Q.psi: 6887.3358449263596
  R.delta: 99.532460447173861
  P.X: 85.147867403159538
  P.Y: 85683.020471781507
