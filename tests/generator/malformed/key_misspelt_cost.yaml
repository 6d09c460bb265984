# expect: 14:3: unknown key 'q' in 'cost' (did you mean 'Q'?)
# defect: 'q' for 'Q'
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
  q: [1, 1]
  R: [1]
