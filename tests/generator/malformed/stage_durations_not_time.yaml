# expect: 15:30: expected 'horizon.stage_durations.duration' in seconds, got '0.5 m'
# defect: a stage duration in metres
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
    - { stages: 6, duration: 0.5 m }
cost:
  Q: [1, 1]
  R: [1]
