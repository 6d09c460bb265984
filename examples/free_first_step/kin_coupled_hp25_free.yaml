# kin_coupled_hp25 with the first step free of the applied input: no rate row between u_0 and u_prev, as
# CVXGEN formulations often state it. The rate limit binds only inside the plan, so the steering
# applied to the car may move faster than 40 deg/s; the thesis reproduction runs it to show which
# of the thesis's results rest on that (docs/thesis-reproduction.md).
name: kin_coupled_hp25_free
description: Kinematic coupled MPC for steering and acceleration (thesis Table 7.2.1); first step free of the applied input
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
    first_step: free       # no row between u_0 and the input applied last period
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
