# expect: 9:8: the discretised model has a number outside the double range
# defect: Euler's 0.1*1e-307*x is 1e-308*x, a denormal coefficient (cln rounds it to 0)
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: u + 1e-307*x
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
