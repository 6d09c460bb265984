# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_dynamic_12_m_s.yaml -o runtime/thesis/retuned -j 1
# dyn_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_dynamic_12_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 501.35 cm, dz 48.27 cm, udev 7.507 deg, objective 1550.37
# tuned: 0/1 failed, zmax 5.11 cm, dz 1.09 cm, udev 0.537 deg, objective 6.24669
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_dynamic_12_m_s.weights.yaml ...
variant: dyn_lat_hp25_runtime
weights:
  Q.X: 3.7207288313187439
  Q.Y: 0.86018450059534357
  Q.psi: 0.12248913018128835
  R.delta: 0.0010646494824115519
  P.X: 6939.6268860242508
  P.Y: 1977.0266565158095
