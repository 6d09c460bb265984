# dyn_coupled_hp25 (examples/thesis/) for the 1:10 car of the F1TENTH gym: the dynamic coupled MPC
# for steering and acceleration with that car's mass, inertia, axle distances, cornering
# stiffnesses and input limits. Drive it with the same car as plant:
# `mpcsim -c dyn_coupled_f1tenth --vehicle f1tenth -r tests/runtime/data/ellipse_track_1to10.csv -p linear`.
# Car: github.com/f1tenth/f1tenth_gym, gym/f110_gym/envs/f110_env.py default parameters
# (runtime/vehicles/f1tenth.yaml); states ordered [X, Y, psi, vx, vy, r].
name: dyn_coupled_f1tenth
description: Dynamic coupled MPC for the F1TENTH 1:10 car, steering and acceleration (Hp = 25)
model:
  states: [X, Y, psi, vx, vy, r]
  inputs: [delta, a]
  constants:
    m: 3.74 kg             # mass
    Iz: 0.04712 kg*m^2     # yaw inertia
    lf: 0.15875 m          # centre of gravity to front axle
    lr: 0.17145 m          # centre of gravity to rear axle
    Cf: 94.27 N/rad        # front axle: mu C_Sf Fz_front = 1.0489 * 4.718 * 19.05 N
    Cr: 100.95 N/rad       # rear axle: mu C_Sr Fz_rear = 1.0489 * 5.4562 * 17.64 N
  dynamics:                # thesis eq. 4.2.1, as dyn_coupled_hp25
    X: vx*cos(psi) - vy*sin(psi)
    Y: vx*sin(psi) + vy*cos(psi)
    psi: r
    vx: r*vy + Cf*(atan((vy + lf*r)/vx) - delta)*sin(delta)/m + a
    vy: -r*vx - (Cr*atan((vy - lr*r)/vx) + Cf*(atan((vy + lf*r)/vx) - delta)*cos(delta))/m
    r: (lr*Cr*atan((vy - lr*r)/vx) - lf*Cf*(atan((vy + lf*r)/vx) - delta)*cos(delta))/Iz
  discretization: euler
  Ts: 0.01 s
horizon:
  prediction: 25
cost:
  Q: [100, 100, 10, 1, 1, 1]   # thesis Table 7.2.3
  R: [10, 10]
  P: [500, 500, 50, 5, 5, 5]
constraints:
  input_bounds:
    limits:
      delta: [-0.4189 rad, 0.4189 rad]   # s_min, s_max
      a: [-9.51 m/s^2, 9.51 m/s^2]       # a_max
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
