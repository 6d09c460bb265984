# expect: 14:30: the first stage must last one sampling period (model.Ts = 0.1 s), got 0.2 s
# defect: the first stage is longer than Ts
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
    - { stages: 4, duration: 0.2 s }
    - { stages: 6, duration: 0.1 s }
cost:
  Q: [1, 1]
  R: [1]
