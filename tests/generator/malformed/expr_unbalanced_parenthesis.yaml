# expect: 9:14: in the dynamics of 'v': expected ')' to close the '(' 6 characters earlier, found end of input
# defect: '(' is never closed
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: (a - v
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
