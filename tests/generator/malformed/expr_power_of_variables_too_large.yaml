# expect: 9:15: exponent 1000 is too large for a power of a variable expression
# defect: rk4 expands (x+v+u)^1000 for minutes
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: (x+v+u)^1000
  discretization: rk4
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
