# expect: 9:12: in the dynamics of 'v': abs has no derivative where its argument is 0; the model is linearised at every reference, so a solve there would fail; use a smooth form such as sqrt((v)^2 + c) with a small constant c > 0
# defect: abs(v): no derivative at v = 0
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a - abs(v)
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
