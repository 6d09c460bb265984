# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_kinematic_11_m_s.yaml -o runtime/thesis/retuned -j 1
# kin_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_kinematic_11_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 503.27 cm, dz 90.49 cm, udev 9.816 deg, objective 1594.74
# tuned: 0/1 failed, zmax 31.97 cm, dz 3.26 cm, udev 1.446 deg, objective 35.3725
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_kinematic_11_m_s.weights.yaml ...
variant: kin_lat_hp25_runtime
weights:
  Q.X: 0.22712909164224171
  Q.Y: 103.34753017197991
  Q.psi: 0.14128939292705997
  R.delta: 0.001280942162382119
  P.X: 1800.6964272376667
  P.Y: 10686.439962979899
