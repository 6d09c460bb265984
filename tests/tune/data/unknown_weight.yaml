variant: kin_lat_hp25_runtime
weights:
  Q.Z:   1
