# expect: 17:15: 'solver.warm_start: shifted' needs 'solver.method: condensed_active_set'
# defect: a shifted warm start for the interior-point method, which has no active set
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
  warm_start: shifted
  method: riccati_interior_point
