# expect: 13:15: expected 'horizon.blocks entry' to be a whole number, got '1.5'
# defect: a block of 1.5 stages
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
  blocks: [1, 1.5, 7.5]
cost:
  Q: [1, 1]
  R: [1]
