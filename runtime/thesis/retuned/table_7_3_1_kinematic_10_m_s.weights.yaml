# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_kinematic_10_m_s.yaml -o runtime/thesis/retuned -j 1
# kin_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_kinematic_10_m_s.yaml, 91 evaluations, seed 1
# start: 0/1 failed, zmax 6.04 cm, dz 0.65 cm, udev 0.780 deg, objective 6.76974
# tuned: 0/1 failed, zmax 5.20 cm, dz 0.72 cm, udev 0.808 deg, objective 6.00112
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_kinematic_10_m_s.weights.yaml ...
variant: kin_lat_hp25_runtime
weights:
  Q.X: 257.63660732319227
  Q.Y: 100
  Q.psi: 0.02448436746822228
  R.delta: 0.001328502265976152
  P.X: 11102.150897583229
  P.Y: 0.89825786203448565
