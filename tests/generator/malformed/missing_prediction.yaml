# expect: 12:3: 'horizon' needs the key 'prediction'
# defect: no 'horizon.prediction'
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  control: 5
cost:
  Q: [1, 1]
  R: [1]
