# A cart-pole linearised about the upright, for the outside-project test (tests/package). The
# name is quoted on purpose: mpcgen_add_solver reads it with a YAML parser.
name: "cartpole"
model:
  states: [p, theta, v, omega]
  inputs: [F]
  constants:
    m_cart: 1.0
    m_pole: 0.1
    l: 0.5
    g: 9.81
  dynamics:
    p: v
    theta: omega
    v: (F + m_pole*l*omega^2*sin(theta) - m_pole*g*sin(theta)*cos(theta)) / (m_cart + m_pole*sin(theta)^2)
    omega: (g*sin(theta) - cos(theta)*(F + m_pole*l*omega^2*sin(theta))/(m_cart + m_pole)) / (l*(4/3 - m_pole*cos(theta)^2/(m_cart + m_pole)))
  discretization: rk4
  Ts: 20 ms
horizon:
  prediction: 40
cost:
  Q: [10, 100, 1, 1]
  R: [0.01]
  P: [100, 1000, 10, 10]
constraints:
  input_bounds:
    limits:
      F: [-20, 20]
