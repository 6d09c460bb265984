# One axis of a jerk-limited trajectory tracker (a UAV or machine-tool axis): position, velocity,
# acceleration and jerk in a chain, the snap as input, 40 stages, no input weight (R = 0) and a
# small weight on the snap's changes (S). Point-to-point moves push the velocity, acceleration and
# jerk bounds active at once, so a cold solve needs many active-set changes:
# `mpcbench --variant axis_jerk_hp40` times it on such moves (docs/benchmarks.md), and
# tests/solver/axis_tracker_closed_loop_test.cpp drives them on an exact plant.
name: axis_jerk_hp40
description: Jerk-limited axis tracker, position to jerk chain with snap input, 40 stages, R = 0 and a snap-change cost
model:
  states: [p, v, a, j]
  inputs: [snap]
  dynamics:
    p: v
    v: a
    a: j
    j: snap
  discretization: rk4   # exact here: the chain is nilpotent of order 4
  Ts: 0.05 s
horizon:
  prediction: 40
cost:
  Q: [100, 1, 0.1, 0.01]
  R: [0]
  S: [1e-4]              # on snap_j - snap_{j-1}, snap_{-1} = the applied snap
  P: [1000, 10, 1, 0.1]
constraints:
  input_bounds:
    limits:
      snap: [-200, 200]
  state_bounds:
    limits:
      v: [-2 m/s, 2 m/s]
      a: [-4 m/s^2, 4 m/s^2]
      j: [-20, 20]
solver:
  tolerance: 1e-9
  max_iterations: 2000
  warm_start: shifted  # measured in docs/benchmarks.md ("Shifted warm start")
  steepest_edge: true  # cold starts with many changes: docs/benchmarks.md ("Steepest edge for long cold starts")
