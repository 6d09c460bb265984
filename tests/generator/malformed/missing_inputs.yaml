# expect: 5:3: 'model' needs the key 'inputs'
# defect: no 'model.inputs'
name: malformed_case
model:
  states: [x, v]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
