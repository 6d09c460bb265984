# Test problem: an input-change cost and rate rows that leave u_0 free of u_prev.
name: change_cost_free
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 12
  control: 8
cost:
  Q: [5, 5, 1, 1]
  R: [0.1, 0.2]
  P: [50, 50, 10, 10]
  S: [3, 1]
  S_first_step: free
constraints:
  input_bounds:
    limits:
      ax: [-1, 1]
      ay: [-1, 1]
  input_rates:
    per: step
    first_step: free
    limits:
      ax: 0.3
      ay: 0.3
solver:
  max_iterations: 1000
