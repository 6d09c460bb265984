# expect: 10:7: expected 'model.Ts' to be a time (a plain number of seconds, or with the unit s or ms), got '0.1 m'
# defect: Ts in metres
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 m
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
