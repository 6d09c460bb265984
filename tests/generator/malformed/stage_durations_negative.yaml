# expect: 15:30: expected 'horizon.stage_durations.duration' to be a positive time of at most an hour, got -0.5 s
# defect: a negative stage duration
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
    - { stages: 6, duration: -0.5 s }
cost:
  Q: [1, 1]
  R: [1]
