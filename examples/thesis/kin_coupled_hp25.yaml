# Kinematic coupled MPC: one controller for steering and acceleration (thesis section 7.2.1,
# Table 7.2.1), Hp = 25.
name: kin_coupled_hp25
description: Kinematic coupled MPC for steering and acceleration (thesis Table 7.2.1)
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
