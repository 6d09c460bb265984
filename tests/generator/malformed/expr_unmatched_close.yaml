# expect: 9:13: in the dynamics of 'v': unmatched ')'
# defect: one ')' too many
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a - v)
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
