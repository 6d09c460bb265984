# expect: 19:34: expected 'constraints.tube.soft.runtime' to be 'horizon', got 'stage' (one penalty per set)
# defect: soft penalties per stage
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
constraints:
  tube:
    limits: { x: 0.5 }
    soft: { weight: 10, runtime: stage }
