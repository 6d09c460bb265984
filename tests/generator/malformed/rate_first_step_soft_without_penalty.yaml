# expect: 18:5: 'constraints.input_rates.first_step: soft' needs its penalty in 'constraints.input_rates.first_step_soft: { weight: ... }'
# defect: a soft first step without its penalty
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
    first_step: soft
    limits:
      a: 10
