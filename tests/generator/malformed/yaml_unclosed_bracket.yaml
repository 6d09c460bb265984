# expect: 6:9: YAML syntax error: end of sequence flow not found (a '[' above is not closed by ']')
# defect: YAML syntax: a flow list that is never closed
name: malformed_case
model:
  states: [x, v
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
