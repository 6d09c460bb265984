# expect: 17:3: unknown key 'input_bound' in 'constraints' (did you mean 'input_bounds'?)
# defect: 'input_bound' for 'input_bounds'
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
  input_bound:
    limits:
      a: [-2 m/s^2, 2 m/s^2]
