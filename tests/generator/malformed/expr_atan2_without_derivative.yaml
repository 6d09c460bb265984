# expect: 9:12: in the dynamics of 'v': atan2 has no derivative where both arguments are 0
# defect: atan2 at the origin
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a - atan2(v, x)
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
