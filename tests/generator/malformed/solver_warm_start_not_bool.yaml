# expect: 19:15: expected 'solver.warm_start' to be true, false or shifted, got 'sometimes'
# defect: warm_start must be true, false or shifted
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
  max_iterations: 100
  warm_start: sometimes
  precision: double
