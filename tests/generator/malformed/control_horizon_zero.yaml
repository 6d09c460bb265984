# expect: 13:12: expected 'horizon.control' between 1 and the prediction horizon 10, got 0
# defect: Hc = 0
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
  control: 0
cost:
  Q: [1, 1]
  R: [1]
