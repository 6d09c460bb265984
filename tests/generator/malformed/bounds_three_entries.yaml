# expect: 19:10: expected 'constraints.input_bounds.limits.a' to be [lower, upper], got 3 entries
# defect: an interval with three entries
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
      a: [-2, 0, 2]
