# expect: 11:1: unknown key 'horizn' at the top level of the description (did you mean 'horizon'?)
# defect: 'horizn' for 'horizon'
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizn:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
