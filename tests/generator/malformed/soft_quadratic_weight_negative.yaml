# expect: 22:25: expected 'constraints.tube.soft.quadratic_weight' to be positive (it keeps the QP strictly convex)
# defect: a negative quadratic slack weight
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
  tube:
    limits:
      x: 0.5 m
    soft:
      weight: 1000
      quadratic_weight: -1
      slack: shared
