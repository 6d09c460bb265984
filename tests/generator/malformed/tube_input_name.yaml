# expect: 19:7: 'a' in 'constraints.tube.limits' is not a state (did you mean 'x'?)
# defect: 'a' is an input, not a state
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
constraints:
  tube:
    limits:
      a: 0.5
    soft:
      weight: 1000
