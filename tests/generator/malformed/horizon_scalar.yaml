# expect: 11:10: expected 'horizon' to be a mapping of keys, got a scalar
# defect: horizon given as a number instead of a mapping
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon: 10
cost:
  Q: [1, 1]
  R: [1]
