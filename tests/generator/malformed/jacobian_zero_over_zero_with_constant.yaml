# expect: 11:8: its Jacobian cannot be evaluated with the constants' values
# defect: d/du sqrt(3*K*u - 9*u) = (3*K - 9)/(2*sqrt(...)) is 0/0 with K = 3
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  constants:
    K: 3
  dynamics:
    x: v
    v: sqrt(3*K*u - 9*u) + u
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
