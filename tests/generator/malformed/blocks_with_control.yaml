# expect: 14:3: 'horizon.blocks' and 'horizon.control' together: the blocks already say which inputs are o
# defect: blocks together with control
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
  control: 3
  blocks: [1, 1, 8]
cost:
  Q: [1, 1]
  R: [1]
