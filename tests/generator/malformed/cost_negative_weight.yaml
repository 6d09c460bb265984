# expect: 14:10: expected 'cost.Q' entries to be non-negative, got -1
# defect: a negative diagonal entry of Q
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
  Q: [1, -1]
  R: [1]
