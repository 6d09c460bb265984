# kin_lat_hp10 with the first step free of the applied input: no rate row between u_0 and u_prev, as
# CVXGEN formulations often state it. The rate limit binds only inside the plan, so the steering
# applied to the car may move faster than 40 deg/s; the thesis reproduction runs it to show which
# of the thesis's results rest on that (docs/thesis-reproduction.md).
name: kin_lat_hp10_free
description: Kinematic lateral MPC, decoupled from a PI speed loop (thesis Table 7.1.1, Hp = 10); first step free of the applied input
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
  prediction: 10
cost:                      # Table 7.1.1
  Q: [100, 100, 1, 0]
  R: [10]
  P: [500, 500, 5, 0]
constraints:
  input_bounds:
    limits:
      delta: [-50 deg, 50 deg]
  input_rates:
    per: second
    first_step: free       # no row between u_0 and the input applied last period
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
