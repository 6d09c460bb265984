# expect: 16:3: duplicate key 'R' in 'cost'
# defect: the key 'R' given twice in 'cost'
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
  R: [2]
