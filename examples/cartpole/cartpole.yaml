# Cart-pole of issue #9: catch the pole from x = 0.5 m, theta = 0.3 rad and come back inside the
# soft cart limit |x| <= 1 m. One exact (L1) penalty per row (soft.slack: per_row, the default):
# every violated row costs its own violation. The terminal weight is the cost-to-go of 500 further
# stages (terminal_riccati): the cart is non-minimum phase (to move in, it first moves out), and
# over the 0.8 s horizon alone, with P as given, that excursion costs more penalty than coming
# back saves: the closed loop then rests at |x| = 1.103 m (docs/problem-format.md, "Soft").
name: cartpole
description: Cart-pole, soft cart-position bound with one exact penalty per row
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
    soft: { weight: 10000 }
solver: { max_iterations: 500 }
