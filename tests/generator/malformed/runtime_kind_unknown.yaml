# expect: 14:34: expected 'cost.Q.runtime' to be 'horizon' or 'stage', got 'always'
# defect: an unknown runtime kind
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
  Q: { default: [1, 1], runtime: always }
  R: [1]
