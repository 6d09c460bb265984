# expect: 7:3: state 'v' has no dynamics; add 'v: <expression for d(v)/dt>' to 'model.dynamics'
# defect: 'v' has no right-hand side
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
