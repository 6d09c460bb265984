# expect: 5:3: 'model' needs the key 'states'
# defect: no 'model.states'
name: malformed_case
model:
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
