# expect: 14:17: expected 'cost.Q.default' to have 2 entries (one per state), got 3
# defect: a run-time weight whose default has the wrong size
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
  Q: { default: [1, 1, 1], runtime: horizon }
  R: [1]
