# expect: 18:11: 'solver.method: riccati_interior_point' does not support constraints.terminal_equality yet; use 'condensed_active_set'
# defect: a terminal equality with the stage-wise method
name: malformed_case
model:
  type: linear
  states: [x, v]
  inputs: [a]
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
constraints:
  terminal_equality:
    states: [x]
solver:
  method: riccati_interior_point
