# expect: 15:2: YAML syntax error: end of map not found (this line is indented with a tab; YAML allows only spaces)
# defect: YAML syntax: a tab used for indentation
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
