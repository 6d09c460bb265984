# Test problem: every kind of row on z_Hp, hard: an absolute box on x, a general row on
# (x, vx) with run-time coefficients, and the velocities equal to their reference.
name: terminal_rows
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
      ax: [-3, 3]
      ay: [-3, 3]
  terminal_bounds:
    limits:
      x: [-0.4 m, 0.6 m]
  terminal_general:
    rows:
      stop_line:
        states: [x, vx]
        upper: 0.5
  terminal_equality:
    states: [vx, vy]
solver:
  max_iterations: 1000
