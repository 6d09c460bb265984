"""The consumer's closed loop of main.cpp, from Python through the installed package's module:
the pole starts 0.2 rad off upright and must be upright within 10 s on the model itself."""
import numpy as np

import cartpole

solver = cartpole.Solver()
z = np.array([0.0, 0.2, 0.0, 0.0])
u_prev = np.zeros(1)
zref = np.zeros((cartpole.horizon + 1, cartpole.num_states))
for step in range(500):
    result = solver.solve(x0=z, zref=zref, u_prev=u_prev)
    if result.status != cartpole.Status.optimal:
        raise SystemExit(f"step {step}: {result.status_text}")
    u_prev = result.u[0]
    z = cartpole.discrete_dynamics(z, u_prev)
upright = abs(z[1]) < 1e-3 and abs(z[0]) < 1e-2
print(f"after 10 s: p = {z[0]:+.5f} m, theta = {z[1]:+.6f} rad: {'upright' if upright else 'NOT upright'}")
raise SystemExit(0 if upright else 1)
