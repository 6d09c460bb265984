# Test problem (compiled strictly, not solved): only limits and a penalty at solve time, with
# literal weights, a Riccati terminal weight and a per-stage input-change weight: the emitted
# functions that take the Input for run-time weights must compile when they do not use it.
name: runtime_limits_only
model:
  type: linear
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  Ts: 0.1 s
horizon:
  prediction: 8
  control: 4
cost:
  Q: [5, 5, 1, 1]
  R: [0.1, 0.2]
  terminal_riccati: { stages: 5 }
constraints:
  input_rates:
    runtime: stage
    per: step
    limits: { ax: 0.3, ay: 0.3 }
  state_bounds:
    limits: { vx: [-2, 2] }
    soft: { weight: 100, runtime: horizon }
