#!/usr/bin/python3
"""The free swing of a plate on a heave spring from its force.dat (motion { type free; }): the mean period between
upward crossings of the rest position and the mean |z - z_eq| of the extremes between the first and last
crossings. `freeSwing.py CASE` prints the two (amplitude [m], period [s]); validate imports swing()."""
import sys

import numpy as np


def swing(case, rest):
    d = np.loadtxt(f"{case}/postProcessing/forces/0/force.dat", comments="#")
    t, z = d[:, 0], d[:, 4] - rest
    up = [t[i - 1] + (t[i] - t[i - 1]) * -z[i - 1] / (z[i] - z[i - 1]) for i in range(1, len(z)) if z[i - 1] < 0 <= z[i]]
    if len(up) < 2:
        raise SystemExit(f"{case}: fewer than two upward crossings of the rest position: no period to measure")
    inside = (t > up[0]) & (t < up[-1])
    extremes = [abs(z[i]) for i in range(1, len(z) - 1) if inside[i] and (z[i] - z[i - 1]) * (z[i + 1] - z[i]) <= 0]
    peaks = [z[i] for i in range(1, len(z) - 1) if z[i] > 0 and z[i] > z[i - 1] and z[i] >= z[i + 1]]
    return float(np.mean(extremes)), (up[-1] - up[0]) / (len(up) - 1), peaks, d


if __name__ == "__main__":
    A, T, _, _ = swing(sys.argv[1], float(sys.argv[2]))
    print(f"{A:.5f} {T:.5f}")
