# expect: 13:21: 'horizon.blocks' covers more than the 10 stages of 'horizon.prediction'
# defect: blocks covering more than the 10 stages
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
  blocks: [1, 2, 4, 5]
cost:
  Q: [1, 1]
  R: [1]
