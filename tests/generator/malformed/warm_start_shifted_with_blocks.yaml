# expect: 18:15: 'solver.warm_start: shifted' needs one input move per stage
# defect: a shifted warm start with move blocking, where a control step is not one stage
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
  blocks: [2, 3, 5]
cost:
  Q: [1, 1]
  R: [1]
solver:
  warm_start: shifted
