# expect: 16:3: 'cost.S_first_step' needs an input-change weight 'cost.S'
# defect: S_first_step without S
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
  S_first_step: free
