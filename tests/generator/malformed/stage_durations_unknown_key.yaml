# expect: 15:20: unknown key 'durations' in 'horizon.stage_durations entry' (did you mean 'duration'?)
# defect: a misspelt key in a block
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
    - { stages: 6, durations: 0.5 s }
cost:
  Q: [1, 1]
  R: [1]
