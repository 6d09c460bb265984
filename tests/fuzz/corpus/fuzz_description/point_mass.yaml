# The smallest useful description: a point mass on a line, no constraints, no parameters.
# It keeps the constraint-free code path compiling warning-free (strict_compile.point_mass).
name: point_mass
model:
  states: [x, v]
  inputs: [a]
  dynamics:
    x: v
    v: a
  Ts: 0.1 s
horizon:
  prediction: 5
cost:
  Q: [1, 1]
  R: [1]
