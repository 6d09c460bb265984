# expect: 17:19: expected 'solver.sqp_iterations' to be a whole number, got '1.5'
# defect: a fractional iteration count
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
solver:
  sqp_iterations: 1.5
