# Test problem: general stage rows lower_i <= C_i z_i + D_i u_i <= upper_i with a declared
# pattern: a half-plane on the position (states only, stages 1..Hp-1), a friction-like edge on
# the inputs (stage 0 too) and a row on a velocity and its input. Hard.
# Here with move blocking (horizon.blocks), the general rows at every stage of a block.
name: general_rows_blocked
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 12
  blocks: [1, 2, 4, 5]
cost:
  Q: [5, 5, 1, 1]
  R: [0.1, 0.2]
  P: [50, 50, 10, 10]
constraints:
  input_bounds:
    limits:
      ax: [-1, 1]
      ay: [-1, 1]
  input_rates:
    per: step
    limits:
      ax: 0.3
      ay: 0.3
  general:
    rows:
      lane:                   # a x + b y <= upper (no lower bound by default)
        states: [x, y]
        upper: 1 m
      friction:               # a ax + b ay within [-0.8, 0.8]
        inputs: [ax, ay]
        lower: -0.8
        upper: 0.8
      braking:                # vy + c ay >= lower
        states: [vy]
        inputs: [ay]
        lower: -1.5
solver:
  max_iterations: 1000
