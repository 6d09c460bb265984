# expect: 18:19: expected 'solver.max_iterations' between 1 and 100000, got '0'
# defect: no iterations allowed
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
  tolerance: 1e-8
  max_iterations: 0
  warm_start: true
  precision: double
