# Test problem: a position tracker with no input weight (R = 0) and an input-change cost; its
# QP Hessian is still positive definite (every input moves a weighted state).
name: tracker_r0
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 12
  control: 8
cost:
  Q: [5, 5, 1, 1]
  R: [0, 0]
  P: [50, 50, 10, 10]
  S: [0.5, 0.5]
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
solver:
  max_iterations: 1000
