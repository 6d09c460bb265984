# expect: 9:12: in the dynamics of 'v': unknown symbol 'w'
# defect: 'w' is not declared
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a - w
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
