#!/usr/bin/env python3
"""Writes ellipse_track.csv: a closed 60 m x 25 m (semi-axes) ellipse in the TUMFTM
racetrack-database layout, points about 0.5 m apart, with 5 mm of Gaussian noise on the
positions rounded to 1 mm, so the smoothing spline has something to remove. Right edge 1.2 m,
left edge 1.0 m from the centre line, varying by 0.1 m around the lap. Deterministic (fixed seed).

    python3 tests/runtime/data/make_ellipse_track.py > tests/runtime/data/ellipse_track.csv
"""
import math
import random

A, B, SPACING, NOISE = 60.0, 25.0, 0.5, 0.005
rng = random.Random(11)
# Equal arc-length steps: integrate ds/dtheta on a fine grid, then pick thetas.
fine = 200000
theta = [2 * math.pi * k / fine for k in range(fine + 1)]
s = [0.0]
for k in range(1, fine + 1):
    t0, t1 = theta[k - 1], theta[k]
    s.append(s[-1] + math.hypot(A * (math.cos(t1) - math.cos(t0)), B * (math.sin(t1) - math.sin(t0))))
count = round(s[-1] / SPACING)
print("# x_m,y_m,w_tr_right_m,w_tr_left_m")
k = 0
for j in range(count):  # the last point is not repeated, as in the racetrack database
    target = s[-1] * j / count
    while s[k + 1] < target:
        k += 1
    t = theta[k] + (theta[k + 1] - theta[k]) * (target - s[k]) / (s[k + 1] - s[k])
    x = A * math.cos(t) + rng.gauss(0.0, NOISE)
    y = B * math.sin(t) + rng.gauss(0.0, NOISE)
    right = 1.2 + 0.1 * math.sin(3 * t)
    left = 1.0 + 0.1 * math.cos(2 * t)
    print(f"{x:.3f},{y:.3f},{right:.3f},{left:.3f}")
