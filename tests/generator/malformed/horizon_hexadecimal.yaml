# expect: 12:15: expected 'horizon.prediction' to be a whole number, got '0x10'
# defect: Hp written in hex (yaml-cpp alone would read 16)
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 0x10
cost:
  Q: [1, 1]
  R: [1]
