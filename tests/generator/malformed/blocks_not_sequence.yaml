# expect: 13:11: expected 'horizon.blocks' to be a list, got a scalar
# defect: blocks as one number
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
  blocks: 10
cost:
  Q: [1, 1]
  R: [1]
