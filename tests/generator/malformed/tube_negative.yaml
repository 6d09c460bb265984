# expect: 19:10: expected the tube half-width of 'x' to be positive, got '-1 m'
# defect: a negative tube half-width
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
      x: -1 m
    soft:
      weight: 1000
