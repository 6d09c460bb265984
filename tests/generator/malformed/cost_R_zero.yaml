# expect: 15:7: expected 'cost.R' entries to be positive, got 0
# defect: R must be positive definite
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
  R: [0]
