"""The uniaxial-stress curve of the seed's Table 2 (seedTables.csv): eps = sigma/E + epsbar_p(sigma), with
d sigma_y / d epsbar_p = H' on each stress range; unloading and reloading along the elastic line from the largest
strain reached (the lower of that line and the monotonic curve)."""
import os

import numpy as np

E = 68.0e9
HERE = os.path.dirname(os.path.abspath(__file__))
ROWS = np.loadtxt(os.path.join(HERE, "seedTables.csv"), delimiter=",", comments="#", skiprows=4)
YIELD = ROWS[0, 0]


def plastic_strain(q):
    ep = 0.0
    for k, (s, h) in enumerate(ROWS):
        if q <= s:
            break
        top = ROWS[k + 1, 0] if k + 1 < len(ROWS) else q
        ep += (min(q, top) - s) / h
    return ep


def monotonic(eps):
    lo, hi = 0.0, 1e10
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if mid / E + plastic_strain(mid) < eps:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def stress(strain):
    """Analytic stress along a strain history (numpy array)."""
    peak = np.maximum.accumulate(strain)
    return np.array([min(monotonic(e), monotonic(p) + E * (e - p)) for e, p in zip(strain, peak)])
