# expect: 12:3: unknown key 'predicton' in 'horizon' (did you mean 'prediction'?)
# defect: 'predicton' for 'prediction'
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  predicton: 10
cost:
  Q: [1, 1]
  R: [1]
