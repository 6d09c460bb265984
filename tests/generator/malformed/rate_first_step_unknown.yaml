# expect: 18:17: expected 'constraints.input_rates.first_step' to be 'applied' or 'free' or 'soft', got 'ignored'
# defect: 'first_step: ignored'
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
  input_rates:
    first_step: ignored
    limits:
      a: 10
