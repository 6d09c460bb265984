# expect: 15:21: 'w' in 'constraints.general.rows.lane.states' is not a state (did you mean 'x'?); expected one of: x, v
# defect: a general row names a state that does not exist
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
        states: [x, w]
