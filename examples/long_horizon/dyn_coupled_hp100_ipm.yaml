# dyn_coupled_hp25 (examples/thesis/) with a 1 s look-ahead: Hp = 100 at Ts = 10 ms, solved by
# the stage-wise QP method, whose time and memory grow linearly in Hp (README "Long horizons").
# Model, weights and constraints are dyn_coupled_hp25's; `mpcbench --horizon-sweep` times it
# beside the condensed method at the same horizon.
# Dynamic bicycle with linear tyres (thesis eq. 4.2.1); states ordered [X, Y, psi, vx, vy, r].
name: dyn_coupled_hp100_ipm
description: Dynamic coupled MPC for steering and acceleration, Hp = 100, stage-wise QP
model:
  states: [X, Y, psi, vx, vy, r]
  inputs: [delta, a]
  constants:
    # Cadillac SRX: M. Althoff and J. M. Dolan, "Online verification of automated road
    # vehicles using reachability analysis", IEEE Trans. Robotics 30(4), 2014.
    m: 2278 kg             # mass
    Iz: 3210 kg*m^2        # yaw inertia
    lf: 1.292 m            # centre of gravity to front axle
    lr: 1.515 m            # centre of gravity to rear axle
    Cf: 108000 N/rad       # front axle cornering stiffness
    Cr: 108000 N/rad       # rear axle cornering stiffness
  dynamics:
    # Slip angles alpha_f = atan((vy + lf r)/vx) - delta, alpha_r = atan((vy - lr r)/vx);
    # tyre forces F12 = -Cf alpha_f, F34 = -Cr alpha_r.
    X: vx*cos(psi) - vy*sin(psi)
    Y: vx*sin(psi) + vy*cos(psi)
    psi: r
    vx: r*vy + Cf*(atan((vy + lf*r)/vx) - delta)*sin(delta)/m + a
    vy: -r*vx - (Cr*atan((vy - lr*r)/vx) + Cf*(atan((vy + lf*r)/vx) - delta)*cos(delta))/m
    r: (lr*Cr*atan((vy - lr*r)/vx) - lf*Cf*(atan((vy + lf*r)/vx) - delta)*cos(delta))/Iz
  discretization: euler
  Ts: 0.01 s
horizon:
  prediction: 100
cost:
  Q: [100, 100, 10, 1, 1, 1]   # Table 7.2.3
  R: [10, 10]
  P: [500, 500, 50, 5, 5, 5]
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
  method: riccati_interior_point
  tolerance: 1e-9
  max_iterations: 1000
  warm_start: true
