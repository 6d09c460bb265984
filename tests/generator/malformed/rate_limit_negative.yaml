# expect: 20:10: expected the rate limit of 'a' to be positive, got '-3'
# defect: a negative rate limit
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
    per: second
    limits:
      a: -3
