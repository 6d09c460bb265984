# expect: 5:3: 'model' needs the key 'Ts'
# defect: no 'model.Ts'
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
