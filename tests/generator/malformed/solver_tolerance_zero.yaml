# expect: 17:14: expected 'solver.tolerance' in (0, 1), got '0'
# defect: tolerance 0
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
  tolerance: 0
  max_iterations: 100
  warm_start: true
  precision: double
