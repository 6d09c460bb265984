# expect: 9:9: raises 0 to a power that is not a positive constant
# defect: 0^x is undefined for x <= 0
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: 0^x
  discretization: euler
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
