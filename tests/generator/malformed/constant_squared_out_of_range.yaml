# expect: 11:9: '^' gives a value outside the double range
# defect: K = 1e200 squared is not a double
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  constants:
    K: 1e200
  dynamics:
    x: v
    v: K^2*x + u
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
