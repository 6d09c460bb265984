# expect: 3:7: expected 'name' to be an identifier
# defect: 'name' with a hyphen
name: my-solver
model:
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
