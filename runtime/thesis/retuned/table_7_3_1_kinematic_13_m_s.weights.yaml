# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_kinematic_13_m_s.yaml -o runtime/thesis/retuned -j 1
# kin_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_kinematic_13_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 503.68 cm, dz 91.65 cm, udev 11.456 deg, objective 1596.47
# tuned: 1/1 failed, zmax 122.82 cm, dz 12.86 cm, udev 1.840 deg, objective 1135.86
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_kinematic_13_m_s.weights.yaml ...
variant: kin_lat_hp25_runtime
weights:
  Q.X: 0.19511809911930145
  Q.Y: 9907.3004303522011
  Q.psi: 8187.6670215481881
  R.delta: 88.197335418087675
  P.X: 1.5190126394695267
  P.Y: 46783.865515208658
