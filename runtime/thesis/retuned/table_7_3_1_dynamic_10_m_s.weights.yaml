# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_dynamic_10_m_s.yaml -o runtime/thesis/retuned -j 1
# dyn_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_dynamic_10_m_s.yaml, 91 evaluations, seed 1
# start: 0/1 failed, zmax 3.25 cm, dz 0.43 cm, udev 0.386 deg, objective 3.71209
# tuned: 0/1 failed, zmax 1.16 cm, dz 0.24 cm, udev 0.379 deg, objective 1.44192
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_dynamic_10_m_s.weights.yaml ...
variant: dyn_lat_hp25_runtime
weights:
  Q.X: 106.85253270856583
  Q.Y: 209.48639990885135
  Q.psi: 6.0866293209665603
  R.delta: 0.038658944534494928
  P.X: 23.905670921748417
  P.Y: 281.00834186263342
