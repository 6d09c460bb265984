# expect: 21:7: 'constraints.tube.soft' needs the key 'weight'
# defect: 'soft' without 'weight'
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
      quadratic_weight: 10
      slack: shared
