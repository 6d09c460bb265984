# examples/thesis/dyn_lat_hp25.yaml with its weights and the soft tube's penalties given at solve
# time (Input::data), the description's values as defaults: what mpcsim tune tunes on closed
# loops for the thesis's Table 7.3.1 under retuned controllers (docs/simulator.md "Tuning"). The
# same problem as the thesis variant until the caller changes the data.
name: dyn_lat_hp25_runtime
description: Dynamic lateral MPC (thesis Table 7.1.4, Hp = 25) with run-time weights
model:
  states: [X, Y, psi, vx, vy, r]
  inputs: [delta]
  parameters: [a]          # longitudinal acceleration planned by the speed loop [m/s^2]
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
  prediction: 25
cost:
  Q: { default: [100, 100, 10, 1, 0, 0], runtime: horizon }   # Table 7.1.4 weighs X, Y, psi, vx
  R: { default: [10], runtime: horizon }
  P: { default: [500, 500, 50, 5, 0, 0], runtime: horizon }
constraints:
  input_bounds:
    limits:
      delta: [-45 deg, 45 deg]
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
      runtime: horizon
solver:
  tolerance: 1e-9
  max_iterations: 1000
  warm_start: true
