# expect: 15:11: expected 'solver.method' to be 'condensed_active_set' or 'riccati_interior_point', got 'riccati'
# defect: a method name that does not exist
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
solver:
  method: riccati
