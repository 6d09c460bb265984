# expect: 9:8: its Jacobian has a number outside the double range
# defect: d/dx of 1e308*x^2 is 2e308*x
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: u + 1e308*x^2
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
