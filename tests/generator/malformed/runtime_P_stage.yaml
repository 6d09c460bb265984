# expect: 16:34: expected 'cost.P.runtime' to be 'horizon', got 'stage' (there is one terminal stage)
# defect: a terminal weight per stage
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
  R: [1]
  P: { default: [1, 1], runtime: stage }
