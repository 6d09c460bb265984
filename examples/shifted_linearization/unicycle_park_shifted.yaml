# A kinematic unicycle parking at the origin from 1 m to its side. Linearised at the parked
# reference (v = 0) the lateral position Y cannot be moved by any input (dY/dpsi = v cos psi = 0),
# so the reference linearisation never steers towards it (unicycle_park_reference.yaml, the same
# problem with the default, stays 1 m off for ever). Linearised at the previous plan shifted by
# one stage (real-time iteration), the plan's own speed couples the heading into Y and the
# controller turns in and parks.
name: unicycle_park_shifted
description: Kinematic unicycle parking from a lateral offset, linearised at the shifted previous plan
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
  linearization: shifted
