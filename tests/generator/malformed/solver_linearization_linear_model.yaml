# expect: 15:18: 'solver.linearization: shifted' needs a nonlinear model
# defect: a linear model has no point to linearise at (A_i, B_i, c_i come from the caller)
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
  linearization: shifted
