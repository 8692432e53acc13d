#!/usr/bin/python3
"""Prints the instant of the largest heave force |F_z| over the last whole period of a panelPressure record
(F_z = -sum p n_z l over the panels), the instant Allrun holds the plate's load at.
Usage: loadInstant.py RECORD PERIOD"""
import sys

from panelRecord import read, heaveForce

record, period = sys.argv[1], float(sys.argv[2])
panels, rows = read(record)
t, fz = rows[:, 0], heaveForce(panels, rows)
last = t >= t[-1] - period
k = abs(fz * last).argmax()
print(f"{t[k]:.10g}")
