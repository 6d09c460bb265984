# expect: 11:9: '^' gives a value outside the double range
# defect: 2^K with K = 1e200 would be evaluated exactly
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  constants:
    K: 1e200
  dynamics:
    x: v
    v: 2^K + u
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
