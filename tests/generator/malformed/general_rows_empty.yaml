# expect: 13:11: 'constraints.general.rows' must have at least one row
# defect: general.rows is an empty mapping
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
    rows: {}
