# expect: 9:13: '*' gives a value outside the double range
# defect: 1e300*1e300 is not a double
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: 1e300*1e300*x
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
