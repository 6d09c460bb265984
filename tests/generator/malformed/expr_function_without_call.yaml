# expect: 9:10: in the dynamics of 'v': function 'cos' needs an argument list, e.g. 'cos(x)'
# defect: a function name used as a symbol
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a*cos
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
