# expect: 7:16: duplicate name 'a' (first declared at line 6)
# defect: 'a' is both an input and a parameter
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  parameters: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
