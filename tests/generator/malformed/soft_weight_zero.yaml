# expect: 21:15: expected 'constraints.tube.soft.weight' to be positive
# defect: an exact-penalty weight of 0
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
constraints:
  tube:
    limits:
      x: 0.5 m
    soft:
      weight: 0
