# expect: 3:7: 'class' is a reserved word and cannot be used as 'name'
# defect: 'name' is a C++ keyword
name: class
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
