# expect: 9:3: 'model.discretization' does not apply to a linear model: its A_i, B_i, c_i are given at solve time
# defect: a linear model is already discrete
name: malformed_case
model:
  type: linear
  states: [x, v]
  inputs: [a]
  Ts: 0.1 s
  discretization: euler
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
