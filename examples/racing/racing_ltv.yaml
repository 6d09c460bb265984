# LTV racing MPC in track (curvilinear) coordinates, in the CVXGEN style: the caller linearises
# its vehicle model along the previous plan every sampling period and gives A_t, B_t, c_t per
# stage (model.type: linear), together with the track boundaries as half-planes recomputed at
# each stage's linearisation point (constraints.general) and on z_Hp (constraints.terminal_general).
#   s: progress along the centre line, n: lateral offset (left positive), mu: heading relative to
#   the centre line, v: speed, delta: steering angle, a: acceleration; inputs are their rates.
# tests/solver/racing_closed_loop_test.cpp drives it around a track with curves, with one weight
# set and with two switched at run time.
name: racing_ltv
description: LTV racing MPC in track coordinates with half-plane track boundaries given per stage
model:
  type: linear
  states: [s, n, mu, v, delta, a]
  inputs: [delta_rate, jerk]
  Ts: 50 ms
horizon:
  prediction: 20
# The weights and the input bounds are run-time data (Input::data): racing controllers switch
# weight sets while they drive (the closed-loop test holds the line more tightly where the track
# narrows) and rescale limits.
cost:
  Q: { default: [1, 0.05, 2, 1, 0, 0], runtime: horizon }
  R: { default: [10, 0.05], runtime: horizon }
  P: { default: [5, 0.2, 10, 5, 0, 0], runtime: horizon }
constraints:
  input_bounds:                # run-time too (Input::data.input_bounds): e.g. rescaled with speed
    limits:
      delta_rate: [-0.6 rad/s, 0.6 rad/s]
      jerk: [-20, 20]
    runtime: horizon
  state_bounds:
    limits:
      delta: [-0.4 rad, 0.4 rad]
      a: [-6 m/s^2, 3 m/s^2]
    soft:
      weight: 1000
      quadratic_weight: 100
      slack: shared
  general:
    rows:
      left_boundary:           # the front axle stays right of the left edge: upper = edge offset
        states: [s, n, mu]
      right_boundary:          # ... and left of the right edge: lower = -edge offset
        states: [s, n, mu]
      lateral_acceleration:    # v^2 tan(delta) / L linearised, within +-limit
        states: [v, delta]
        lower: -7 m/s^2
        upper: 7 m/s^2
    soft:
      weight: 10000
      quadratic_weight: 1000
      slack: shared
  terminal_general:
    rows:
      left_boundary:
        states: [s, n, mu]
      right_boundary:
        states: [s, n, mu]
    soft:
      weight: 10000
      quadratic_weight: 1000
      slack: shared
solver:
  max_iterations: 1000
