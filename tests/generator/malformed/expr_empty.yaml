# expect: 9:5: expected a value for 'model.dynamics.v'
# defect: a state whose right-hand side is empty
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v:
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
