# Test problem: soft_rows.yaml with every set soft per row (the default: one exact L1 penalty per
# row side, in the QP dual, no slack variable): general rows (Hc = Hp), terminal
# general rows, and a terminal equality to a run-time target (Input::terminal_target).
name: soft_rows_per_row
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
  terminal_general:
    rows:
      heading:
        states: [vx, vy]
        lower: -0.2
        upper: 0.2
    soft:
      weight: 30
  terminal_equality:
    states: [x, y]
    target: input
    soft:
      weight: 40
solver:
  max_iterations: 1000
