# expect: 10:7: expected 'model.Ts' to be a positive sampling time, got '0 s'
# defect: Ts = 0
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
