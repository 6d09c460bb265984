# expect: 9:8: in the dynamics of 'v': function 'atan2' takes 2 arguments, got 1
# defect: atan2 takes two arguments
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: atan2(a)
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
