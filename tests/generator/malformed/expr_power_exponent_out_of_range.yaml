# expect: 9:13: '^' gives a value outside the double range
# defect: 2^1e308 would be evaluated exactly without end
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: u + 2^1e308
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
