# expect: 20:14: expected 'solver.precision' to be 'double' or 'float', got 'half'
# defect: 'half' precision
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
  warm_start: true
  precision: half
