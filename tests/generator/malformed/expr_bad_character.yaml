# expect: 9:12: in the dynamics of 'v': unexpected character '$'
# defect: '$' is not part of the expression language
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a - $v
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
