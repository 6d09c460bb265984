# Weights as mpcsim tune runtime/tunes/kin_lat_corner.yaml wrote them (the comment lines shortened).
variant: kin_lat_hp25_runtime
weights:
  Q.X: 1073.9122165898368
  Q.Y: 52.236069758735404
  R.delta: 146.8868315550157
