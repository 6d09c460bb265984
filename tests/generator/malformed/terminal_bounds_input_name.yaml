# expect: 14:7: 'a' in 'constraints.terminal_bounds.limits' is not a state (did you mean 'x'?); expected one of: x, v
# defect: terminal_bounds names an input
name: malformed_case
model:
  type: linear
  states: [x, v]
  inputs: [a]
  Ts: 0.1 s
horizon: { prediction: 5 }
cost: { Q: [1, 1], R: [1] }
constraints:
  terminal_bounds:
    limits:
      a: [-1, 1]
