# expect: 5:15: expected a name in 'model.states' to be an identifier
# defect: a state name starting with a digit
name: malformed_case
model:
  states: [x, 2v]
  inputs: [a]
  dynamics:
    x: a
    2v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
