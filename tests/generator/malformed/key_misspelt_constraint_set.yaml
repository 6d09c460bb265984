# expect: 18:5: unknown key 'limit' in 'constraints.input_bounds' (did you mean 'limits'?)
# defect: 'limit' for 'limits'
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
    limit:
      a: [-2 m/s^2, 2 m/s^2]
