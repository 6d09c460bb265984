# expect: 5:18: duplicate name 'x' (first declared at line 5)
# defect: the state 'x' declared twice
name: malformed_case
model:
  states: [x, v, x]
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
