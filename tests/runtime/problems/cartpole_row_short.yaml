# Test problem: examples/cartpole/cartpole.yaml with the terminal weight P as given (no
# terminal_riccati): the closed loop rests outside the soft bound (tests/runtime/test_cartpole.cpp).
name: cartpole_row_short
description: Cart-pole, per-row soft bound, terminal weight P as given (no cost-to-go)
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
    soft: { weight: 10000 }
solver: { max_iterations: 500 }
