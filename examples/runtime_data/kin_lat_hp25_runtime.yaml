# examples/thesis/kin_lat_hp25.yaml with its weights and the soft tube's penalties given at solve
# time (Input::data), the description's values as defaults: what mpctune tunes on closed loops
# (docs/simulator.md "Tuning"). The same problem as the thesis variant until the caller changes
# the data.
name: kin_lat_hp25_runtime
description: Kinematic lateral MPC (thesis Table 7.1.1, Hp = 25) with run-time weights
model:
  states: [X, Y, psi, v]
  inputs: [delta]
  parameters: [a]          # longitudinal acceleration planned by the speed loop [m/s^2]
  constants:
    L: 2.807 m             # wheelbase of a Cadillac SRX, as in examples/thesis/kin_lat_hp25.yaml
  dynamics:
    X: v*cos(psi)
    Y: v*sin(psi)
    psi: v*tan(delta)/L
    v: a
  discretization: euler
  Ts: 0.01 s
horizon:
  prediction: 25
cost:
  Q: { default: [100, 100, 1, 0], runtime: horizon }
  R: { default: [10], runtime: horizon }
  P: { default: [500, 500, 5, 0], runtime: horizon }
constraints:
  input_bounds:
    limits:
      delta: [-50 deg, 50 deg]
  input_rates:
    per: second
    limits:
      delta: 40 deg/s
  tube:
    limits:
      X: 1 m
      Y: 1 m
    soft:
      weight: 100000
      quadratic_weight: 1000
      slack: shared
      runtime: horizon
solver:
  tolerance: 1e-9
  max_iterations: 1000
  warm_start: true
