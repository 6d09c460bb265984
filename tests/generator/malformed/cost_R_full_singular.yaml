# expect: 15:6: expected 'cost.R' to be positive definite; its smallest eigenvalue is 0
# defect: a full R that is only semidefinite
name: malformed_case
model:
  states: [x, v]
  inputs: [a, b]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [[1, 1], [1, 1]]
