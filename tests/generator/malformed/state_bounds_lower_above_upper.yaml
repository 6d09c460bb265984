# expect: 19:10: lower bound above upper bound in 'constraints.state_bounds.limits.v' (5 m/s > -5 m/s)
# defect: state bound [5, -5]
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
  state_bounds:
    limits:
      v: [5 m/s, -5 m/s]
