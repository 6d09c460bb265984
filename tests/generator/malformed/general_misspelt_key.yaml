# expect: 16:9: unknown key 'uper' in 'constraints.general.rows.lane' (did you mean 'upper'?); expected one of: states, inputs, lower, upper
# defect: 'uper' for 'upper' in a general row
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
        states: [x]
        uper: 1 m
