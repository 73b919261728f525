#!/usr/bin/env python3
"""A numpy peer of `statics sweep` for the speed comparison in scripts/bench.sh: the
planar-3r pose sweep of figure 6.2 (y = 0, phi = 0, F = (0, 10, 0)) over N points, with
closed-form elbow-up inverse kinematics and tau = J^T F, vectorised, written with
np.savetxt in the same columns (x, q1..q3 in degrees, tau1..tau3, g1..g3).
usage: python3 scripts/numpy_sweep.py N OUT.csv"""
import sys

import numpy as np

n = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
out = sys.argv[2] if len(sys.argv) > 2 else "/dev/null"
a1, a2, a3 = 0.5, 0.5, 0.1
x = np.linspace(0.2, 1.1, n)
y = np.zeros(n)
phi = np.zeros(n)
# Wrist point, then the 2R law of cosines, elbow up (theta2 <= 0).
wx = x - a3 * np.cos(phi)
wy = y - a3 * np.sin(phi)
c2 = np.clip((wx**2 + wy**2 - a1**2 - a2**2) / (2 * a1 * a2), -1.0, 1.0)
t2 = -np.arccos(c2)
t1 = np.arctan2(wy, wx) - np.arctan2(a2 * np.sin(t2), a1 + a2 * np.cos(t2))
t3 = phi - t1 - t2
fx, fy, mz = 0.0, 10.0, 0.0
# Joint positions; tau_i = (z x (p - o_i)) . F + mz.
o2x, o2y = a1 * np.cos(t1), a1 * np.sin(t1)
o3x, o3y = o2x + a2 * np.cos(t1 + t2), o2y + a2 * np.sin(t1 + t2)
tau1 = -(y - 0.0) * fx + (x - 0.0) * fy + mz
tau2 = -(y - o2y) * fx + (x - o2x) * fy + mz
tau3 = -(y - o3y) * fx + (x - o3x) * fy + mz
zero = np.zeros(n)
table = np.column_stack([x, np.degrees(t1), np.degrees(t2), np.degrees(t3), tau1, tau2, tau3, zero, zero, zero])
np.savetxt(out, table, delimiter=",", header="x,q1,q2,q3,tau1,tau2,tau3,g1,g2,g3", comments="", fmt="%.17g")
