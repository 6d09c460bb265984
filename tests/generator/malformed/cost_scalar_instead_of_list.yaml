# expect: 14:6: expected 'cost.Q' to be a list, got a scalar
# defect: Q given as one number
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
  Q: 1
  R: [1]
