# expect: 14:6: expected 'cost.Q' to have 2 entries (one per state), got 3
# defect: three Q entries for two states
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
  Q: [1, 1, 1]
  R: [1]
