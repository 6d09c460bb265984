# expect: 9:12: in the dynamics of 'v': unknown function 'sgn'
# defect: 'sgn' is not a function of the expression language
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a - sgn(v)
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
