# expect: 18:3: unknown key 'max_iteration' in 'solver' (did you mean 'max_iterations'?)
# defect: 'max_iteration' for 'max_iterations'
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
  tolerance: 1e-8
  max_iteration: 100
  warm_start: true
  precision: double
