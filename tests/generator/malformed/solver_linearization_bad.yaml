# expect: 17:18: expected 'solver.linearization' to be 'reference' or 'shifted', got 'previous'
# defect: an unknown linearisation point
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
solver:
  linearization: previous
