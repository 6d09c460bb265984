# expect: 6:4: YAML syntax error: end of map not found (is this line indented differently from the keys above it?)
# defect: YAML syntax: 'inputs' indented deeper than its sibling 'states'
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
