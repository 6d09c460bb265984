# expect: 3:1: the description needs the key 'model'
# defect: no 'model'
name: malformed_case
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
