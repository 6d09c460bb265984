# expect: 16:7: expected 'cost.S' entries to be non-negative, got -1
# defect: a negative input-change weight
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
  S: [-1]
