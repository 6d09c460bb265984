# The problem of unicycle_park_shifted.yaml with the default linearisation at the reference:
# at the parked reference (v = 0) no input moves the lateral position Y, so this controller
# never steers towards it. Kept to show, in the closed-loop test, what the shifted one fixes.
name: unicycle_park_reference
description: Kinematic unicycle parking from a lateral offset, linearised at the reference (the default)
model:
  states: [X, Y, psi]
  inputs: [v, omega]
  dynamics:
    X: v*cos(psi)
    Y: v*sin(psi)
    psi: omega
  discretization: rk4
  Ts: 100 ms
horizon:
  prediction: 30
cost:
  Q: [10, 10, 1]
  R: [0.1, 0.1]
  P: [100, 100, 10]
constraints:
  input_bounds:
    limits:
      v: [-1 m/s, 1 m/s]
      omega: [-90 deg/s, 90 deg/s]
solver:
  max_iterations: 500
