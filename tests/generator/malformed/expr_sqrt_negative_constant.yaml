# expect: 11:8: 'sqrt(...)' gives a complex value here with the constants' values
# defect: sqrt(-K) with K = 3 > 0 is NaN at run time
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  constants:
    K: 3
  dynamics:
    x: v
    v: sqrt(-K)*x + u
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
