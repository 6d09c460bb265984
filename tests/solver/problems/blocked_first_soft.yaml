# Test problem: move blocking whose first block holds u_0 over two stages, the rate rows on
# u_0 - u_prev soft with their own penalty, the rows between later blocks hard; soft input bounds.
name: blocked_first_soft
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 12
  blocks: [2, 3, 7]
cost:
  Q: [5, 5, 1, 1]
  R: [0.1, 0.2]
  P: [50, 50, 10, 10]
constraints:
  input_bounds:
    limits:
      ax: [-1, 1]
      ay: [-1, 1]
    soft:
      weight: 500
      quadratic_weight: 10
      slack: shared
  input_rates:
    per: step
    first_step: soft
    first_step_soft:
      weight: 20
      quadratic_weight: 5
      slack: shared
    limits:
      ax: 0.3
      ay: 0.3
solver:
  max_iterations: 1000
