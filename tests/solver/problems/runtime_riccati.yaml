# Test problem: runtime_riccati_literal.yaml with every weight at solve time (the other forms:
# Q diagonal per stage, R full per stage, P full, S diagonal per stage) under a Riccati terminal
# weight, and soft input bounds whose limits and penalty are run-time.
name: runtime_riccati
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 10
  control: 6
cost:
  Q: { default: [5, 5, 1, 1], runtime: stage }
  R: { default: [[0.2, 0.05], [0.05, 0.1]], runtime: stage }
  P: { default: [[50, 5, 0, 0], [5, 50, 0, 0], [0, 0, 10, 0], [0, 0, 0, 10]], runtime: horizon }
  S: { default: [1, 2], runtime: stage }
  terminal_riccati: { stages: 20 }
constraints:
  input_bounds:
    runtime: horizon
    limits: { ax: [-1, 1], ay: [-1, 1] }
    soft: { weight: 500, quadratic_weight: 10, slack: shared, runtime: horizon }
  input_rates:
    runtime: stage
    per: step
    limits: { ax: 0.3, ay: 0.3 }
solver:
  max_iterations: 1000
