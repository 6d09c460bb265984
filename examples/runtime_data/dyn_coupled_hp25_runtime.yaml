# examples/thesis/dyn_coupled_hp25.yaml with every weight and limit given at solve time
# (Input::data), the description's values as defaults: the weights and the soft tube's
# penalty for the whole horizon, the limits per stage. The same problem as the thesis variant
# until the caller changes the data; docs/benchmarks.md compares the two.
name: dyn_coupled_hp25_runtime
description: Dynamic coupled MPC (thesis Table 7.2.3) with run-time weights and limits
model:
  states: [X, Y, psi, vx, vy, r]
  inputs: [delta, a]
  constants:
    m: 2278 kg
    Iz: 3210 kg*m^2
    lf: 1.292 m
    lr: 1.515 m
    Cf: 108000 N/rad
    Cr: 108000 N/rad
  dynamics:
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
  Q: { default: [100, 100, 10, 1, 1, 1], runtime: horizon }
  R: { default: [10, 10], runtime: horizon }
  P: { default: [500, 500, 50, 5, 5, 5], runtime: horizon }
constraints:
  input_bounds:
    runtime: stage
    limits:
      delta: [-45 deg, 45 deg]
      a: [-5 m/s^2, 1 m/s^2]
  input_rates:
    runtime: stage
    per: second
    limits:
      delta: 40 deg/s
  tube:
    runtime: stage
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
