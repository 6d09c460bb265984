# expect: 13:11: 'horizon.blocks' covers 9 stages; expected all 10 of 'horizon.prediction'
# defect: blocks covering 9 of the 10 stages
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
  blocks: [1, 2, 6]
cost:
  Q: [1, 1]
  R: [1]
