# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_kinematic_16_m_s.yaml -o runtime/thesis/retuned -j 1
# kin_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_kinematic_16_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 504.94 cm, dz 102.53 cm, udev 6.261 deg, objective 1608.1
# tuned: 1/1 failed, zmax 287.85 cm, dz 39.23 cm, udev 2.962 deg, objective 1327.38
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_kinematic_16_m_s.weights.yaml ...
variant: kin_lat_hp25_runtime
weights:
  Q.X: 446.16578931765849
  Q.Y: 1304.9500882266216
  Q.psi: 5053.3593923390908
  R.delta: 127.9302469127816
  P.X: 113.35327516796511
  P.Y: 52598.643450415286
