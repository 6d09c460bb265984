# expect: 14:6: expected 'cost.Q' to be symmetric
# defect: a full Q that is not symmetric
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
  Q: [[1, 0.5], [0, 1]]
  R: [1]
