# Test problem: R = 0 and only the positions weighted, so the last inputs (which move only the
# velocities at Hp) do not enter the cost: the QP Hessian is singular and u_{Hp-1} not unique.
name: tracker_r0_singular
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 12
cost:
  Q: [5, 5, 0, 0]
  R: [[0, 0], [0, 0]]
  P: [50, 50, 0, 0]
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
