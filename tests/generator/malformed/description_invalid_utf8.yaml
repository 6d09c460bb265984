# expect: 4:17: the description is not valid UTF-8: byte 0xFF
# defect: a byte that is not UTF-8 in a text field (the JSON manifest cannot hold it)
name: malformed_case
description: cafÿ
model:
  states: [x, v]
  inputs: [u]
  dynamics:
    x: v
    v: u
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
