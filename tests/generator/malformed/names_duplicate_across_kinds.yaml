# expect: 8:5: duplicate name 'x' (first declared at line 5)
# defect: 'x' is both a state and a constant
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  constants:
    x: 1
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
