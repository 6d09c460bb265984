# expect: 17:19: expected 'solver.sqp_iterations' between 1 and 100, got '0'
# defect: no QP per solve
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
  Q: [1, 1]
  R: [1]
solver:
  sqp_iterations: 0
