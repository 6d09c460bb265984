# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_kinematic_15_m_s.yaml -o runtime/thesis/retuned -j 1
# kin_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_kinematic_15_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 502.63 cm, dz 142.22 cm, udev 8.419 deg, objective 1645.7
# tuned: 1/1 failed, zmax 229.55 cm, dz 28.98 cm, udev 2.502 deg, objective 1258.78
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_kinematic_15_m_s.weights.yaml ...
variant: kin_lat_hp25_runtime
weights:
  Q.X: 88.915582622158439
  Q.Y: 8901.4469498704129
  Q.psi: 5241.4473248602117
  R.delta: 145.56773797712913
  P.X: 84.58109791719329
  P.Y: 100000
