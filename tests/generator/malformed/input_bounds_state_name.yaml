# expect: 19:7: 'x' in 'constraints.input_bounds.limits' is not an input (did you mean 'a'?)
# defect: 'x' is a state, not an input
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
      x: [-2 m/s^2, 2 m/s^2]
