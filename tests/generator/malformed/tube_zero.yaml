# expect: 19:10: expected the tube half-width of 'x' to be positive, got '0 m'
# defect: a tube half-width of 0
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
      x: 0 m
    soft:
      weight: 1000
