"""Closed loop from Python: the double_integrator solver (examples/linear_model) steers a point
mass around a circle of radius 1 m, starting 1.5 m from the centre, while an unmodelled push of
0.3 m/s^2 acts along x. The push is estimated from each step's prediction error and given to the
solver as the model offset c, so the loop settles on the circle without a steady offset. Plots the
path and the inputs with their bounds to a PNG.

  cmake --build build -j2 --target python_double_integrator
  PYTHONPATH=build/python python3 examples/python/closed_loop.py --output closed_loop.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import double_integrator as mpc  # noqa: E402

TS = mpc.sampling_time
HP = mpc.horizon
OMEGA = 0.5  # rad/s along the circle
PUSH = np.array([0.3, 0.0])  # m/s^2, not in the model


def model_matrices():
    """The double integrator z = (x, y, vx, vy), u = (ax, ay), exactly discretised."""
    A = np.eye(4)
    A[0, 2] = A[1, 3] = TS
    B = np.zeros((4, 2))
    B[0, 0] = B[1, 1] = 0.5 * TS * TS
    B[2, 0] = B[3, 1] = TS
    return A, B


def circle(t):
    """Reference states and inputs on the circle at times t."""
    c, s = np.cos(OMEGA * t), np.sin(OMEGA * t)
    z = np.stack([c, s, -OMEGA * s, OMEGA * c], axis=-1)
    u = np.stack([-OMEGA**2 * c, -OMEGA**2 * s], axis=-1)
    return z, u


def run(steps):
    A, B = model_matrices()
    solver = mpc.Solver()  # keeps its workspace, and so the warm start, from step to step
    z = np.array([1.5, 0.0, 0.0, 0.0])
    u_prev = np.zeros(2)
    push_estimate = np.zeros(2)
    states, inputs, iterations, estimates = [z], [], [], []
    for k in range(steps):
        t = TS * (k + np.arange(HP + 1))
        zref, uref = circle(t)
        c = B @ push_estimate  # z_{i+1} = A z_i + B u_i + c_i with the estimated push
        result = solver.solve(x0=z, zref=zref, uref=uref[:HP], u_prev=u_prev,
                              A=np.broadcast_to(A, (HP, 4, 4)), B=np.broadcast_to(B, (HP, 4, 2)),
                              c=np.broadcast_to(c, (HP, 4)))
        if result.status != mpc.Status.optimal:
            raise SystemExit(f"step {k}: {result.status_text}")
        u_prev = result.u[0]
        predicted = A @ z + B @ u_prev + c
        z = A @ z + B @ (u_prev + PUSH)  # the plant: the model plus the push
        # The velocity error of the prediction is TS times the push the model missed; filter it.
        push_estimate = push_estimate + 0.3 * (z[2:] - predicted[2:]) / TS
        states.append(z)
        inputs.append(u_prev)
        iterations.append(result.iterations)
        estimates.append(push_estimate)
    return np.array(states), np.array(inputs), np.array(iterations), np.array(estimates)


def plot(states, inputs, estimates, output):
    t = TS * np.arange(len(inputs))
    reference, _ = circle(TS * np.arange(len(states)))
    fig, (path, controls) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    path.plot(reference[:, 0], reference[:, 1], "--", color="0.6", label="reference")
    path.plot(states[:, 0], states[:, 1], color="tab:blue", label="closed loop")
    path.plot(states[0, 0], states[0, 1], "o", color="tab:blue")
    path.set_aspect("equal")
    path.set_xlabel("x [m]")
    path.set_ylabel("y [m]")
    path.set_title("Path (unmodelled push of 0.3 m/s² along x)")
    path.legend(loc="lower left")
    controls.step(t, inputs[:, 0], where="post", label="$a_x$")
    controls.step(t, inputs[:, 1], where="post", label="$a_y$")
    controls.plot(t, estimates[:, 0], color="tab:green", linewidth=1, label="estimated push along x")
    for bound in (-1.0, 1.0):
        controls.axhline(bound, color="0.4", linewidth=0.8, linestyle=":")
    controls.set_xlabel("time [s]")
    controls.set_ylabel("acceleration [m/s²]")
    controls.set_title("Inputs and their bounds (±1 m/s²)")
    controls.legend(loc="lower right")
    fig.savefig(output, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="closed_loop.png", help="PNG to write (default: %(default)s)")
    parser.add_argument("--steps", type=int, default=200, help="sampling periods to run (default: %(default)s)")
    args = parser.parse_args()
    states, inputs, iterations, estimates = run(args.steps)
    radius = np.hypot(states[-50:, 0], states[-50:, 1])
    print(f"{args.steps} steps: radius over the last 50 in [{radius.min():.3f}, {radius.max():.3f}] m, "
          f"QP iterations {iterations.min()}-{iterations.max()}")
    plot(states, inputs, estimates, args.output)
    print(f"wrote {args.output}")
    # Exit non-zero unless the loop settled on the circle despite the push.
    raise SystemExit(0 if np.all(np.abs(radius - 1.0) < 0.01) else 1)


if __name__ == "__main__":
    main()
