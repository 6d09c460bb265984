# expect: 12:15: expected 'horizon.prediction' between 1 and 500, got -5
# defect: Hp < 0
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: -5
cost:
  Q: [1, 1]
  R: [1]
