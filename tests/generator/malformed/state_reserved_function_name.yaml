# expect: 5:15: 'exp' is a reserved word and cannot be used as a name in 'model.states'
# defect: a state named like a function of the expression language
name: malformed_case
model:
  states: [x, exp]
  inputs: [a]
  dynamics:
    x: exp
    exp: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
