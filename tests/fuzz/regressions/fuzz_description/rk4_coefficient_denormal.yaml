# A user-defined model, to show what the thesis variants do not use: RK4 discretisation, a
# control horizon shorter than the prediction horizon, a full (non-diagonal) state weight,
# soft input rates per step and soft state bounds.
name: unicycle
description: Unicycle robot with acceleration and turn-rate inputs, RK4, Hc < Hp
model:
  states: [X, Y, psi, v]
  inputs: [a, omega]
  dynamics:
    X: v*cos(psi)
    Y: v*sin(psi)
    psi: omega/1e308
    v: a
  discretization: rk4
  Ts: 50 ms
horizon:
  prediction: 20
  control: 8
cost:
  Q: [[10, 2, 0, 0], [2, 10, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  R: [1, 0.5]
  P: [[50, 0, 0, 0], [0, 50, 0, 0], [0, 0, 5, 0], [0, 0, 0, 5]]
constraints:
  input_bounds:
    limits:
      a: [-2 m/s^2, 2 m/s^2]
      omega: [-90 deg/s, 90 deg/s]
  input_rates:
    per: step
    limits:
      a: 0.5 m/s^2
      omega: 20 deg/s
    soft:
      weight: 1000
  state_bounds:
    limits:
      v: [0, 3]
    soft:
      weight: 10000
      quadratic_weight: 100
      slack: shared
solver:
  tolerance: 1e-9
  max_iterations: 300
  warm_start: true
