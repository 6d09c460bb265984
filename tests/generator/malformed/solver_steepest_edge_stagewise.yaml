# expect: 16:18: 'solver.steepest_edge' chooses the condensed active-set method's pricing; 'solver.method: riccati_interior_point' has none
# defect: the stage-wise method has no pricing to choose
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
  method: riccati_interior_point
  steepest_edge: true
