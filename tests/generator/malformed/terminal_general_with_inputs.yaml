# expect: 16:9: 'constraints.terminal_general.rows.stop.inputs': a terminal row constrains z_Hp only (there is no input u_Hp); use 'constraints.general' for rows with inputs
# defect: a terminal row with input columns
name: malformed_case
model:
  type: linear
  states: [x, v]
  inputs: [a]
  Ts: 0.1 s
horizon: { prediction: 5 }
cost: { Q: [1, 1], R: [1] }
constraints:
  terminal_general:
    rows:
      stop:
        states: [x]
        inputs: [a]
