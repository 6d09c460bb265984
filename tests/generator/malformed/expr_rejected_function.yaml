# expect: 9:8: in the dynamics of 'v': function 'max' is not supported: it is not differentiable; use a soft constraint or a smooth approximation
# defect: 'max' is deliberately not offered (not differentiable)
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: max(a, v)
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
