# expect: 12:15: expected 'horizon.prediction' to be a whole number, got '2.5'
# defect: Hp = 2.5
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 2.5
cost:
  Q: [1, 1]
  R: [1]
