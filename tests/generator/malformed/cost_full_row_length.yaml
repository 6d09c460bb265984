# expect: 14:15: expected each row of 'cost.Q' to have 2 entries, got 1
# defect: a row of a full Q with one entry too few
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
  Q: [[1, 0], [0]]
  R: [1]
