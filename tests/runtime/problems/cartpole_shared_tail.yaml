# Test problem: examples/cartpole/cartpole_shared.yaml with the terminal weight the cost-to-go
# of 500 further stages (terminal_riccati), as examples/cartpole/cartpole.yaml has.
name: cartpole_shared_tail
description: Cart-pole, one shared slack, terminal weight the cost-to-go of 500 stages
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
cost: { Q: [10, 1, 100, 1], R: [0.01], P: [100, 10, 1000, 10], terminal_riccati: { stages: 500 } }
constraints:
  input_bounds: { limits: { F: [-5 N, 5 N] } }
  state_bounds:
    limits: { x: [-1 m, 1 m] }
    soft: { weight: 10000, quadratic_weight: 100, slack: shared }
solver: { max_iterations: 500 }
