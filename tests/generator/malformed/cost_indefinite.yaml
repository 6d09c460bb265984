# expect: 14:6: expected 'cost.Q' to be positive semidefinite; its smallest eigenvalue is -1
# defect: a full Q with eigenvalues 3 and -1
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
  Q: [[1, 2], [2, 1]]
  R: [1]
