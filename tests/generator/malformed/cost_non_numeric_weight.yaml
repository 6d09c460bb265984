# expect: 14:10: expected 'cost.Q' to be a finite number, got 'high'
# defect: a weight that is not a number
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
  Q: [1, high]
  R: [1]
