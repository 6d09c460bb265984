# expect: 9:9: in the dynamics of 'v': cannot evaluate '/'
# defect: a constant division by zero
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a/0
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
