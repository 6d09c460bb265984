# kin_lat_robust with a terminal weight from the Riccati recursion (cost.terminal_riccati, 20
# stages of 50 ms). Kept to show what that ingredient adds to the longer horizon: docs/robustness.md
# measures it (it recovers, but tracks worse than kin_lat_robust).
name: kin_lat_robust_riccati
description: Kinematic lateral MPC, decoupled from a PI speed loop (thesis Table 7.1.1, Hp = 25); horizon of 1.05 s in 25 unequal stages; terminal weight from the Riccati recursion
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
  stage_durations:         # 1.05 s of look-ahead with the thesis's 25 stages
    - { stages: 5, duration: 10 ms }
    - { stages: 20, duration: 50 ms }
cost:                      # Table 7.1.1
  Q: [100, 100, 1, 0]
  R: [10]
  P: [500, 500, 5, 0]
  terminal_riccati: { stages: 20 }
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
