# Test problem: runtime_literal.yaml with its weights and limits given at solve time, each
# form once: per stage (Q full, R diagonal, input bounds, tube) and for the whole horizon
# (P diagonal, S full, rates per second, state bounds, the tube's penalty).
name: runtime_data
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 10
  control: 6
cost:
  Q: { default: [[5, 1, 0, 0], [1, 5, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], runtime: stage }
  R: { default: [0.1, 0.2], runtime: stage }
  P: { default: [50, 50, 10, 10], runtime: horizon }
  S: { default: [[2, 0.5], [0.5, 1]], runtime: horizon }
constraints:
  input_bounds:
    runtime: stage
    limits:
      ax: [-1, 1]
      ay: [-1, 0.8]
  input_rates:
    runtime: horizon
    per: second
    limits:
      ax: 3
      ay: 3
  tube:
    runtime: stage
    limits:
      x: 0.5
      y: 0.5
    soft: { weight: 100, quadratic_weight: 10, slack: shared, runtime: horizon }
  state_bounds:
    runtime: horizon
    limits:
      vx: [-1.5, 1.5]
    soft: { weight: 200, quadratic_weight: 5, slack: shared }
solver:
  max_iterations: 1000
