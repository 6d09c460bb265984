# expect: 5:3: 'model' needs the key 'dynamics'
# defect: a nonlinear model without 'dynamics'
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
