# expect: 22:11: 'solver.method: riccati_interior_point' does not support constraints.general yet; use 'condensed_active_set'
# defect: general rows with the stage-wise method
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
  general:
    rows:
      speed:
        states: [v]
        inputs: [a]
        upper: 1
solver:
  method: riccati_interior_point
