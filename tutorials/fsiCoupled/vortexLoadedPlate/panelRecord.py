"""Reads vortexPlate's panelPressure record (libsrc/vortex/functionObjects/PanelPressure.hpp): the panels' header
lines (x, z, nx, nz, length per panel, in the body's frame) and the rows (time, a_x, a_z, p per panel)."""
import numpy as np

LABELS = ("x[m]", "z[m]", "nx", "nz", "length[m]")


def read(path):
    panels = {}
    with open(path) as f:
        for line in f:
            words = line.split()
            if line.startswith("#") and len(words) > 2 and words[1] in LABELS:
                panels[words[1]] = np.array(words[2:], float)
    return panels, np.loadtxt(path, comments="#")


def heaveForce(panels, rows):
    """F_z = -sum_j p_j n_z,j l_j for each row [N/m]."""
    return -(rows[:, 3:] * panels["nz"] * panels["length[m]"]).sum(axis=1)


def at(rows, t):
    """The row at time t, interpolated linearly (as the solid's load takes it)."""
    return np.array([np.interp(t, rows[:, 0], rows[:, k]) for k in range(rows.shape[1])])
