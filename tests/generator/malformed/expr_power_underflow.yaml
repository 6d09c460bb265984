# expect: 9:14: '^' gives a value outside the double range
# defect: 1e-300^100000 would be evaluated exactly (a 3e7-digit rational) and is 0 in double
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: 1e-300^100000*x + u
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
