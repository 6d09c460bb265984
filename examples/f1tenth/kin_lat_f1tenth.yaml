# kin_lat_hp25 (examples/thesis/) for the 1:10 car of the F1TENTH gym: the kinematic lateral MPC
# of the decoupled strategy with that car's wheelbase and steering limits. Drive it with the same
# car as plant: `mpcsim -c kin_lat_f1tenth --vehicle f1tenth -r tests/runtime/data/ellipse_track_1to10.csv`.
# Car: github.com/f1tenth/f1tenth_gym, gym/f110_gym/envs/f110_env.py default parameters
# (runtime/vehicles/f1tenth.yaml).
name: kin_lat_f1tenth
description: Kinematic lateral MPC for the F1TENTH 1:10 car, decoupled from a PI speed loop (Hp = 25)
model:
  states: [X, Y, psi, v]
  inputs: [delta]
  parameters: [a]          # longitudinal acceleration planned by the speed loop [m/s^2]
  constants:
    L: 0.3302 m            # wheelbase lf + lr = 0.15875 m + 0.17145 m
  dynamics:                # thesis eq. 4.1.1
    X: v*cos(psi)
    Y: v*sin(psi)
    psi: v*tan(delta)/L
    v: a
  discretization: euler
  Ts: 0.01 s
horizon:
  prediction: 25
cost:                      # thesis Table 7.1.1
  Q: [100, 100, 1, 0]
  R: [10]
  P: [500, 500, 5, 0]
constraints:
  input_bounds:
    limits:
      delta: [-0.4189 rad, 0.4189 rad]   # s_min, s_max
  input_rates:
    per: second
    limits:
      delta: 3.2 rad/s                   # sv_max
  tube:                    # a tenth of the thesis's 1 m
    limits:
      X: 0.1 m
      Y: 0.1 m
    soft:
      weight: 100000
      quadratic_weight: 1000
      slack: shared
solver:
  tolerance: 1e-9
  max_iterations: 1000
  warm_start: true
