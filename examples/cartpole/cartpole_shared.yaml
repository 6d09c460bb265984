# The issue #9 reproducer: the cart-pole with one slack shared by the whole soft set (an
# L-infinity penalty, soft.slack: shared). Once the set is violated, the controller has no
# reason to come back: tests/runtime/test_cartpole.cpp shows it stays outside the bound.
name: cartpole_shared
description: Cart-pole, soft cart-position bound with one shared slack (issue 9 reproducer)
model:
  states: [x, xd, theta, thetad]
  inputs: [F]
  constants: { M: 1.0 kg, m: 0.1 kg, l: 0.5 m, g: 9.81 m/s^2 }
  dynamics:
    x: xd
    xd: (F + m*sin(theta)*(l*thetad^2 - g*cos(theta))) / (M + m*sin(theta)^2)
    theta: thetad
    thetad: ((M + m)*g*sin(theta) - cos(theta)*(F + m*l*thetad^2*sin(theta))) / (l*(M + m*sin(theta)^2))
  discretization: rk4
  Ts: 20 ms
horizon: { prediction: 40 }
cost: { Q: [10, 1, 100, 1], R: [0.01], P: [100, 10, 1000, 10] }
constraints:
  input_bounds: { limits: { F: [-5 N, 5 N] } }
  state_bounds:
    limits: { x: [-1 m, 1 m] }
    soft: { weight: 10000, quadratic_weight: 100, slack: shared }
solver: { max_iterations: 500 }
