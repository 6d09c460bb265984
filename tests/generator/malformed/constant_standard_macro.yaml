# expect: 8:5: 'M_PI' is a macro of the C/C++ standard headers the emitted code includes and cannot be used as a constant name
# defect: a constant named like a <cmath> macro
name: malformed_case
model:
  states: [x, v]
  inputs: [a]
  constants:
    M_PI: 3.14
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 10
cost:
  Q: [1, 1]
  R: [1]
