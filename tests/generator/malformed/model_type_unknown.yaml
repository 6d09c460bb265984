# expect: 5:9: expected 'model.type' to be 'nonlinear' or 'linear', got 'nonlinar'
# defect: 'nonlinar' is not a model type
name: malformed_case
model:
  type: nonlinar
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
  R: [1]
