# expect: 5:11: 'model.states' must name at least one state
# defect: no states
name: malformed_case
model:
  states: []
  inputs: [a]
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
