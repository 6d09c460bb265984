# expect: 9:9: '^' gives a value outside the double range
# defect: 9^9^9 = 9^387420489 would be evaluated exactly without end
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: 9^9^9
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
