# Tuned by: mpcsim tune runtime/thesis/retune/table_7_3_1_dynamic_16_m_s.yaml -o runtime/thesis/retuned -j 1
# dyn_lat_hp25_runtime on 1 scenarios of runtime/thesis/retune/table_7_3_1_dynamic_16_m_s.yaml, 91 evaluations, seed 1
# start: 1/1 failed, zmax 506.14 cm, dz 153.60 cm, udev 12.169 deg, objective 1660.96
# tuned: 0/1 failed, zmax 96.83 cm, dz 35.71 cm, udev 1.572 deg, objective 132.698
# Rerun one scenario with: mpcsim --weights runtime/thesis/retuned/table_7_3_1_dynamic_16_m_s.weights.yaml ...
variant: dyn_lat_hp25_runtime
weights:
  Q.X: 108.69549851274787
  Q.Y: 27.087135573660838
  Q.psi: 9207.164116197082
  R.delta: 890.35204091694288
  P.X: 1.0001671215436136
  P.Y: 6680.2597029000881
