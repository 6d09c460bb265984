# expect: 15:24: 'x' appears twice in 'constraints.general.rows.lane.states'
# defect: a state listed twice in a general row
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
        states: [x, v, x]
