# expect: 15:6: expected 'cost.R' to be positive semidefinite; its smallest eigenvalue is -1
# defect: a full R with eigenvalues 3 and -1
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
  R: [[1, 2], [2, 1]]
