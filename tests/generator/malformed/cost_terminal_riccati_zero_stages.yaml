# expect: 16:31: expected 'cost.terminal_riccati.stages' between 1 and 1000, got 0
# defect: a Riccati tail of no stages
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
  terminal_riccati: { stages: 0 }
