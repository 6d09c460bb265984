# expect: 14:3: 'cost' needs the key 'Q'
# defect: no 'cost.Q'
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
  R: [1]
