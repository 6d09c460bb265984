# expect: 9:13: in the dynamics of 'v': a power with a fractional exponent below 1 has no derivative where its base is 0
# defect: v^0.5 at v = 0
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a - v^0.5
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
