# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_dynamic_11_m_s.yaml -o runtime/thesis/retuned -j 1
# dyn_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_dynamic_11_m_s.yaml, 91 evaluations, seed 1
# start: 0/1 failed, zmax 26.78 cm, dz 3.38 cm, udev 1.209 deg, objective 30.2799
# tuned: 0/1 failed, zmax 5.20 cm, dz 1.39 cm, udev 0.590 deg, objective 6.65002
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_dynamic_11_m_s.weights.yaml ...
variant: dyn_lat_hp25_runtime
weights:
  Q.X: 12079.806107602542
  Q.Y: 76.951289017638587
  Q.psi: 16.020109865886283
  R.delta: 0.0091802065615212512
  P.X: 0.99071822486347394
  P.Y: 100000
