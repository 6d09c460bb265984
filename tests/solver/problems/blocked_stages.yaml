# Test problem: move blocking on stages of unequal duration (4 of 0.1 s, then 8 of 0.3 s): the
# stage costs weighted by dt_i / Ts, the rate rows between blocks scaled by the duration of the
# stage before each block.
name: blocked_stages
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 12
  blocks: [1, 1, 2, 2, 3, 3]
  stage_durations:
    - { stages: 4, duration: 0.1 s }
    - { stages: 8, duration: 0.3 s }
cost:
  Q: [5, 5, 1, 1]
  R: [0.1, 0.2]
  P: [50, 50, 10, 10]
  S: [[2, 0.5], [0.5, 1]]
constraints:
  input_bounds:
    limits:
      ax: [-1, 1]
      ay: [-1, 1]
  input_rates:
    per: step
    limits:
      ax: 0.3
      ay: 0.3
solver:
  max_iterations: 1000
