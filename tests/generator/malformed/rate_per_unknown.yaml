# expect: 18:10: expected 'constraints.input_rates.per' to be 'second' or 'step', got 'minute'
# defect: 'per: minute'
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
    per: minute
    limits:
      a: 10
