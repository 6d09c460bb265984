# Kinematic lateral MPC of the decoupled strategy (thesis section 7.1.1, Table 7.1.1), Hp = 25.
# The speed v follows the longitudinal PI loop; its acceleration is a per-stage parameter.
name: kin_lat_hp25_float
description: Kinematic lateral MPC, decoupled from a PI speed loop (thesis Table 7.1.1, Hp = 25), single precision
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
  tolerance: 1e-5
  max_iterations: 1000
  warm_start: true
  precision: float
