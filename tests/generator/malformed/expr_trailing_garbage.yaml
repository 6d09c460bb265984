# expect: 9:10: in the dynamics of 'v': trailing input after expression: 'v' cannot follow here (missing operator?)
# defect: two operands without an operator
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a v
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
