# expect: 10:19: expected 'model.discretization' to be 'euler' or 'rk4', got 'rk45'
# defect: 'rk45' is not a discretization
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  discretization: rk45
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
