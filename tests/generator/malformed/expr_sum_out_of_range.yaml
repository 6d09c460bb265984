# expect: 9:14: '+' gives a value outside the double range
# defect: 1e308+1e308 is not a double
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: 1e308 + 1e308 + x
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
