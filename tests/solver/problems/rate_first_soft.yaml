# Test problem: the rate rows on u_0 - u_prev soft with their own penalty, the later rate rows
# hard; soft input bounds so that step 0 also has bound rows.
name: rate_first_soft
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
