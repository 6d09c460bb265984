# expect: 9:12: 'pow(...)' gives a value outside the double range
# defect: pow(10, 400) is not a double
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: u + pow(10, 400)
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
