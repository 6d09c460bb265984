# expect: 16:9: lower bound above upper bound in 'constraints.general.rows.lane' (2 m > 1 m)
# defect: a general row's default lower bound above its upper bound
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
        lower: 2 m
        upper: 1 m
