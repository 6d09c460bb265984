# expect: 9:12: in the dynamics of 'v': sqrt has no derivative where its argument is 0; the model is linearised at every reference, so a solve there would fail; if 'v^2 + x' stays positive, show it: e.g. sqrt(v^2 + x + c) with a small constant c > 0
# defect: sqrt of an argument that can be 0
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a - sqrt(v^2 + x)
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
