# expect: 9:14: '*' gives a value outside the double range
# defect: 1e-300*1e-300 rounds to 0
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: 1e-300*1e-300*x
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
