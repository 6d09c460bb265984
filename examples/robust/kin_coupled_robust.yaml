# Kinematic coupled MPC with the thesis's weights and 25 stages, made robust by looking further ahead:
# 5 stages of 10 ms, then 20 of 50 ms (1.05 s instead of kin_coupled_hp25's 0.25 s). Same model, weights
# and limits, including the 40 deg/s steering-rate limit on the first step against the applied input.
# The inputs of the last 16 stages are held in pairs (17 optimised inputs, a QP of 35 variables instead
# of 51): over the longer plan the acceleration bounds are active at many stages while the car brakes,
# and without blocking the QP needed 13 active-set changes at the median instead of 1, its step 1.7-2.3x
# kin_coupled_hp25's (README "Robust variants").
name: kin_coupled_robust
description: Kinematic coupled MPC for steering and acceleration (thesis Table 7.2.1); horizon of 1.05 s in 25 unequal stages
model:
  states: [X, Y, psi, v]
  inputs: [delta, a]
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
  blocks: [1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2]   # 9 single stages, then 8 pairs
cost:                      # Table 7.2.1
  Q: [300, 300, 30, 3]
  R: [20, 10]
  P: [500, 500, 50, 5]
constraints:
  input_bounds:
    limits:
      delta: [-45 deg, 45 deg]
      a: [-5 m/s^2, 1 m/s^2]
  input_rates:
    per: second
    limits:
      delta: 40 deg/s
  tube:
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
