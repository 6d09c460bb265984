# expect: 7:3: unknown key 'dynamic' in 'model' (did you mean 'dynamics'?)
# defect: 'dynamic' for 'dynamics'
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamic:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
