# One axis of a double integrator with a short horizon whose terminal weight comes from the
# Riccati recursion (cost.terminal_riccati): with no constraint active, u_0 equals the LQ
# controller of the horizon plus the tail, Hp + 200 stages (the tests check it against Eigen).
name: axis_riccati_tail
description: Double-integrator axis, Hp = 5, terminal weight from 200 Riccati stages
model:
  states: [p, v]
  inputs: [a]
  dynamics:
    p: v
    v: a
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 5
cost:
  Q: [1, 0.1]
  R: [0.1]
  P: [1, 0.1]
  terminal_riccati: { stages: 200 }
constraints:
  input_bounds:
    limits:
      a: [-20 m/s^2, 20 m/s^2]
solver:
  tolerance: 1e-9
  max_iterations: 100
  warm_start: true
