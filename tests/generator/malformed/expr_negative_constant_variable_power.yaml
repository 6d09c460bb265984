# expect: 9:12: raises a negative constant to a power that is not a constant integer
# defect: (-2)^x is not real for non-integer x (NaN at run time)
name: malformed_case
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: (-2)^x + u
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
