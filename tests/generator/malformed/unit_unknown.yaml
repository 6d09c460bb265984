# expect: 19:14: in 'constraints.input_bounds.limits.a': unknown unit 'm/s2'
# defect: 'm/s2' is not a known unit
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
      a: [-2 m/s2, 2 m/s^2]
