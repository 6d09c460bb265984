# expect: 3:1: the description needs the key 'horizon'
# defect: no 'horizon'
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
cost:
  Q: [1, 1]
  R: [1]
