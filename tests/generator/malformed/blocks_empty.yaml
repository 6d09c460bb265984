# expect: 13:11: 'horizon.blocks' covers 0 stages; expected all 10 of 'horizon.prediction'
# defect: no blocks at all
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
  blocks: []
cost:
  Q: [1, 1]
  R: [1]
