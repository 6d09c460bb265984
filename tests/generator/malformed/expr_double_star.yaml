# expect: 9:13: in the dynamics of 'v': '**' is not an operator; use '^' for powers
# defect: '**' instead of '^'
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a - v**2
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
