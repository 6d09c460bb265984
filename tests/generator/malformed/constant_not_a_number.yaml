# expect: 8:8: in 'model.constants.m': expected a number, e.g. '50 deg' or '1.5'
# defect: a constant without a number
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  constants:
    m: heavy
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
