# expect: 15:18: expected 'solver.steepest_edge' to be true or false, got 'often'
# defect: steepest_edge is a yes-or-no choice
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
  steepest_edge: often
