#!/usr/bin/env python3
"""Writes ellipse_track.csv: a closed 60 m x 25 m (semi-axes) ellipse in the TUMFTM
racetrack-database layout, points about 0.5 m apart, with 5 mm of Gaussian noise on the
positions rounded to 1 mm, so the smoothing spline has something to remove. Right edge 1.2 m,
left edge 1.0 m from the centre line, varying by 0.1 m around the lap. Deterministic (fixed seed).
With --scale S every length (the noise included) is multiplied by S and printed to 0.1 mm: the
1:10 track for the F1TENTH car is --scale 0.1.

    python3 tests/runtime/data/make_ellipse_track.py > tests/runtime/data/ellipse_track.csv
    python3 tests/runtime/data/make_ellipse_track.py --scale 0.1 > tests/runtime/data/ellipse_track_1to10.csv
"""
import argparse
import math
import random

parser = argparse.ArgumentParser(description="the ellipse test track in the racetrack-database layout")
parser.add_argument("--scale", type=float, default=1.0, help="multiplies every length (default 1)")
scale = parser.parse_args().scale
if not scale > 0:
    parser.error("--scale must be positive")
A, B, SPACING, NOISE = 60.0 * scale, 25.0 * scale, 0.5 * scale, 0.005 * scale
DIGITS = 3 if scale == 1.0 else 4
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
    right = (1.2 + 0.1 * math.sin(3 * t)) * scale
    left = (1.0 + 0.1 * math.cos(2 * t)) * scale
    print(f"{x:.{DIGITS}f},{y:.{DIGITS}f},{right:.{DIGITS}f},{left:.{DIGITS}f}")
