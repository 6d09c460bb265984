# expect: 14:7: row 'lane' in 'constraints.general.rows' has no coefficient that may be nonzero; list the states and inputs it involves in 'states' and 'inputs'
# defect: a general row with neither states nor inputs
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
      lane:
        upper: 1 m
