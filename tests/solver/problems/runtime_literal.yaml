# Test problem: the literal twin of runtime_data.yaml (the same weights and limits, folded).
name: runtime_literal
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 10
  control: 6
cost:
  Q: [[5, 1, 0, 0], [1, 5, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  R: [0.1, 0.2]
  P: [50, 50, 10, 10]
  S: [[2, 0.5], [0.5, 1]]
constraints:
  input_bounds:
    limits:
      ax: [-1, 1]
      ay: [-1, 0.8]
  input_rates:
    per: second
    limits:
      ax: 3
      ay: 3
  tube:
    limits:
      x: 0.5
      y: 0.5
    soft: { weight: 100, quadratic_weight: 10, slack: shared }
  state_bounds:
    limits:
      vx: [-1.5, 1.5]
    soft: { weight: 200, quadratic_weight: 5, slack: shared }
solver:
  max_iterations: 1000
