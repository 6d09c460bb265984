# Test problem: move blocking (horizon.blocks) with an input-change cost between the blocks
# (u_{-1} = u_prev), hard input bounds and hard rates between consecutive blocks.
name: blocked_change_cost
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 12
  blocks: [1, 1, 2, 3, 5]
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
