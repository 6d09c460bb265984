# expect: 10:5: 'w' in 'model.dynamics' is not a state (did you mean 'x'?)
# defect: 'w' is not a state
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
    w: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
