# Tunes the kinematic lateral controller's tracking weights on the thesis corner at 10 m/s on
# the linear-tyre plant, from the centre line and from 0.5 m left of it, starting from weights
# that leave the road (Q.X = Q.Y = 0.1, R = 1000). Run it with
# `mpcsim tune runtime/tunes/kin_lat_corner.yaml -o tuned/` (keys: docs/simulator.md "Tuning").
name: kin_lat_corner
variant: kin_lat_hp25_runtime
tune:                           # log scale within [min, max]
  Q.X: {min: 0.01, max: 10000, start: 0.1}
  Q.Y: {min: 0.01, max: 10000, start: 0.1}
  R.delta: {min: 0.01, max: 1000, start: 1000}
scenarios:                      # a sweep spec's defaults / grid / runs, without 'variant'
  defaults: {road: corner, plant: linear, speed: 10, max_time: 20}
  grid:
    offset: [0, 0.5]
objective:                      # failure_penalty per failed run + mean(zmax_cm + dz_cm + 0.1 udev_deg)
  failure_penalty: 1000
  zmax: 1
  dz: 1
  udev: 0.1
optimiser:                      # each phase starts from the best point so far
  - {algorithm: GN_DIRECT_L, evaluations: 20}
  - {algorithm: LN_BOBYQA, evaluations: 20}
seed: 1
