# The double integrator seed solved by the stage-wise method (solver.method: riccati_interior_point),
# so the fuzzer reaches the stage-wise emitter too.
name: double_integrator_ipm
description: Planar double integrator given as per-stage A, B, c at solve time
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 15
cost:
  Q: [5, 5, 1, 1]
  R: [0.1, 0.1]
  P: [50, 50, 10, 10]
constraints:
  input_bounds:
    limits:
      ax: [-1, 1]
      ay: [-1, 1]
  input_rates:
    per: second
    limits:
      ax: 5
      ay: 5
  tube:
    limits:
      x: 0.5 m
      y: 0.5 m
    soft:
      weight: 10000
  state_bounds:
    limits:
      vx: [-2, 2]
      vy: [-2, 2]
    soft:
      weight: 1000
solver:
  tolerance: 1e-9
  max_iterations: 1000
  warm_start: true
  method: riccati_interior_point
