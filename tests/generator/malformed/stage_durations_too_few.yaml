# expect: 14:5: 'horizon.stage_durations' covers 8 stages; expected all 10 of 'horizon.prediction'
# defect: the blocks cover 8 of 10 stages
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
  stage_durations:
    - { stages: 4, duration: 0.1 s }
    - { stages: 4, duration: 0.5 s }
cost:
  Q: [1, 1]
  R: [1]
