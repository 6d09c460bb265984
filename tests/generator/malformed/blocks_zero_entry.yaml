# expect: 13:15: expected each 'horizon.blocks' entry to be a number of stages between 1 and the prediction
# defect: a block of no stages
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
  blocks: [1, 0, 9]
cost:
  Q: [1, 1]
  R: [1]
