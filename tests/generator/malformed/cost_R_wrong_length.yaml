# expect: 15:6: expected 'cost.R' to have 1 entry (one per input), got 2
# defect: two R entries for one input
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
  R: [1, 1]
