# Table 7.3.1, dynamic, 10 m/s, retuned for this speed alone (the thesis's protocol for the test):
# the dynamic lateral MPC with run-time weights on the linear-tyre plant at a constant 10 m/s through
# the thesis corner, from the weights of Table 7.1.4. Limits unchanged (40 deg/s steering rate).
# runtime/thesis/retune.sh runs every spec of this folder into runtime/thesis/retuned/; keys:
# docs/simulator.md "Tuning". max_time 20 s: a run that completes takes about 10 s at 10 m/s, so it
# decides the same runs as the thesis reproduction's 60 s.
name: table_7_3_1_dynamic_10_m_s
variant: dyn_lat_hp25_runtime
tune:                           # log scale within [min, max]
  Q.X: {min: 0.1, max: 100000, start: 100}
  Q.Y: {min: 0.1, max: 100000, start: 100}
  Q.psi: {min: 0.01, max: 100000, start: 10}
  R.delta: {min: 0.001, max: 1000, start: 10}
  P.X: {min: 0.1, max: 100000, start: 500}
  P.Y: {min: 0.1, max: 100000, start: 500}
scenarios:
  defaults: {road: corner, plant: linear, strategy: cruise, cruise_speed: 10, max_time: 20}
  runs: [{}]
objective:                      # 1000 per failed run, then zmax_cm + dz_cm + 0.1 udev_deg
  failure_penalty: 1000
  zmax: 1
  dz: 1
  udev: 0.1
optimiser:                      # a global search, then a local one from its best point
  - {algorithm: GN_DIRECT_L, evaluations: 60}
  - {algorithm: LN_BOBYQA, evaluations: 30}
seed: 1
