# expect: 9:12: in the dynamics of 'v': 'log(...)' gives a complex value here
# defect: log of a negative constant is complex
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a + log(-1)
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
