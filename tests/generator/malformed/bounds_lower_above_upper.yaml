# expect: 19:10: lower bound above upper bound in 'constraints.input_bounds.limits.a' (2 m/s^2 > -2 m/s^2)
# defect: input bound [2, -2]
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
constraints:
  input_bounds:
    limits:
      a: [2 m/s^2, -2 m/s^2]
