# expect: 14:7: 'class' is a reserved word and cannot be used as a row name in 'constraints.general.rows'; choose another name
# defect: a general row named with a C++ keyword
name: malformed_case
model:
  type: linear
  states: [x, v]
  inputs: [a]
  Ts: 0.1 s
horizon: { prediction: 5 }
cost: { Q: [1, 1], R: [1] }
constraints:
  general:
    rows:
      class:
        states: [x]
