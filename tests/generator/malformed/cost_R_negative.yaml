# expect: 15:7: expected 'cost.R' entries to be non-negative, got -1
# defect: a negative input weight (R may be semidefinite, not indefinite)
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
  R: [-1]
