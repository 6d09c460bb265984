# Test problem: the unicycle parking of examples/shifted_linearization/ with full-step SQP at
# every solve (first at the reference, then at each QP solution), to check the SQP fixed point.
name: unicycle_park_sqp
description: Kinematic unicycle parking, SQP from the reference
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
  sqp_iterations: 3
