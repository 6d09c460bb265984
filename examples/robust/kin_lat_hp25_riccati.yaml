# kin_lat_hp25 with a terminal weight from the Riccati recursion (cost.terminal_riccati, 100 stages:
# 1 s of unconstrained LQ tail). Kept to show what that ingredient does for a path tracker in
# global coordinates: docs/robustness.md measures it (it does not stabilise the rate-limited
# steering and loses the corner).
name: kin_lat_hp25_riccati
description: Kinematic lateral MPC, decoupled from a PI speed loop (thesis Table 7.1.1, Hp = 25); terminal weight from the Riccati recursion
model:
  states: [X, Y, psi, v]
  inputs: [delta]
  parameters: [a]          # longitudinal acceleration planned by the speed loop [m/s^2]
  constants:
    # Wheelbase lf + lr of a Cadillac SRX: M. Althoff and J. M. Dolan, "Online verification of
    # automated road vehicles using reachability analysis", IEEE Trans. Robotics 30(4), 2014.
    L: 2.807 m
  dynamics:                # thesis eq. 4.1.1
    X: v*cos(psi)
    Y: v*sin(psi)
    psi: v*tan(delta)/L
    v: a
  discretization: euler
  Ts: 0.01 s
horizon:
  prediction: 25
cost:                      # Table 7.1.1
  Q: [100, 100, 1, 0]
  R: [10]
  P: [500, 500, 5, 0]
  terminal_riccati: { stages: 100 }
constraints:
  input_bounds:
    limits:
      delta: [-50 deg, 50 deg]
  input_rates:
    per: second
    limits:
      delta: 40 deg/s
  tube:                    # the reachable sets of fig. 5.6.1: stay within the 2 m road
    limits:
      X: 1 m
      Y: 1 m
    soft:
      weight: 100000
      quadratic_weight: 1000
      slack: shared
solver:
  tolerance: 1e-9
  max_iterations: 1000
  warm_start: true
