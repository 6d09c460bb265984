# Test problem: the literal twin of runtime_riccati.yaml.
name: runtime_riccati_literal
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 10
  control: 6
cost:
  Q: [5, 5, 1, 1]
  R: [[0.2, 0.05], [0.05, 0.1]]
  P: [[50, 5, 0, 0], [5, 50, 0, 0], [0, 0, 10, 0], [0, 0, 0, 10]]
  S: [1, 2]
  terminal_riccati: { stages: 20 }
constraints:
  input_bounds:
    limits: { ax: [-1, 1], ay: [-1, 1] }
    soft: { weight: 500, quadratic_weight: 10, slack: shared }
  input_rates:
    per: step
    limits: { ax: 0.3, ay: 0.3 }
solver:
  max_iterations: 1000
