# expect: 14:13: expected 'constraints.terminal_equality.target' to be 'reference' (z_Hp = zref_Hp) or 'input' (z_Hp = Input::terminal_target), got 'zero'
# defect: terminal_equality.target neither reference nor input
name: malformed_case
model:
  type: linear
  states: [x, v]
  inputs: [a]
  Ts: 0.1 s
horizon: { prediction: 5 }
cost: { Q: [1, 1], R: [1] }
constraints:
  terminal_equality:
    states: [v]
    target: zero
