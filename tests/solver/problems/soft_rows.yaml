# Test problem: the new sets soft, each with its own slack: general rows (Hc = Hp), terminal
# general rows, and a terminal equality to a run-time target (Input::terminal_target).
name: soft_rows
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [5, 5, 1, 1]
  R: [0.1, 0.2]
  P: [50, 50, 10, 10]
constraints:
  input_bounds:
    limits:
      ax: [-1, 1]
      ay: [-1, 1]
  general:
    rows:
      corridor:
        states: [x, y]
        lower: -0.5 m
        upper: 0.5 m
      push:
        states: [vx]
        inputs: [ax]
        upper: 0.8
    soft:
      weight: 50
      quadratic_weight: 5
      slack: shared
  terminal_general:
    rows:
      heading:
        states: [vx, vy]
        lower: -0.2
        upper: 0.2
    soft:
      weight: 30
      quadratic_weight: 3
      slack: shared
  terminal_equality:
    states: [x, y]
    target: input
    soft:
      weight: 40
      quadratic_weight: 10
      slack: shared
solver:
  max_iterations: 1000
