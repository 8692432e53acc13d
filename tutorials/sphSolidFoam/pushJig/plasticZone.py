#!/usr/bin/python3
"""The seed's output of the push-jig case: the von Mises stress of the plate on the central cross-section (the xz
plane through the jig's centre, y = 70 mm) at a time, and the size of the plastic zone there.

    plasticZone.py [-case DIR] [-time T] [-png FILE]
prints one line:  time T  dx  zone_area_m2  yielded_area_m2  max_vonMises_Pa  particles_in_zone
zone: plate particles of the section with sigma_vM >= 49 MPa (Table 1's yield stress; red in the seed's picture);
yielded: those with any plastic strain. Each particle of the section stands for dx^2 of it."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("OCEANPARTICLES_DIR", os.path.dirname(__file__) + "/../../.."),
                                "bin", "tools"))
from vtpRead import read_vtp, read_series  # noqa: E402

YIELD = 49e6
SECTION_Y = 0.070

ap = argparse.ArgumentParser()
ap.add_argument("-case", default=".")
ap.add_argument("-time", type=float, default=1e-4)
ap.add_argument("-png", default=None)
args = ap.parse_args()

series = read_series(os.path.join(args.case, "solid.vtp.series"))
path, t = min(series, key=lambda e: abs(e[1] - args.time))
if abs(t - args.time) > 1e-3 * args.time:
    sys.exit(f"plasticZone.py: {args.case} has no time {args.time:g} (nearest {t:g})")
d = read_vtp(path)
spacing = None
for line in open(os.path.join(args.case, "constant/particles/particleInfo")):
    if line.strip().startswith("spacing"):
        spacing = float(line.split()[1].rstrip(";"))
x0 = d.points - d.arrays["displacement"]  # where each particle started: picks the same section at every time
aluminium = d.arrays["material"] == 0
section = (np.abs(x0[:, 1] - SECTION_Y) < 0.5 * spacing)
plate = section & aluminium
vm = d.arrays["vonMises"]
zone = plate & (vm >= YIELD)
yielded = plate & (d.arrays["plasticStrain"] > 0)
print(f"time {t:g} dx {spacing:g} zone_area_m2 {zone.sum() * spacing**2:.6e} yielded_area_m2 "
      f"{yielded.sum() * spacing**2:.6e} max_vonMises_Pa {vm[plate].max():.6e} particles_in_zone {zone.sum()}")

if args.png:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LinearSegmentedColormap

    fig, ax = plt.subplots(figsize=(8, 3.6))
    s = plate
    jig = section & ~aluminium
    ax.scatter(d.points[jig, 0] * 1e3, d.points[jig, 2] * 1e3, c="#999999", s=4e4 * spacing**2 * (8 / 3.6) * 120,
               marker="s", linewidths=0, label="steel jig")
    # blue -> green -> yellow below yield, red above it (the seed's colouring)
    cmap = LinearSegmentedColormap.from_list("vm", ["#1f3fbf", "#2ca02c", "#f0e020"])
    below = s & (vm < YIELD)
    size = 4e4 * spacing**2 * (8 / 3.6)
    sc = ax.scatter(d.points[below, 0] * 1e3, d.points[below, 2] * 1e3, c=vm[below] / 1e6, cmap=cmap,
                    vmin=0, vmax=YIELD / 1e6, s=size * 120, marker="s", linewidths=0)
    above = s & (vm >= YIELD)
    ax.scatter(d.points[above, 0] * 1e3, d.points[above, 2] * 1e3, c="#d62728", s=size * 120, marker="s",
               linewidths=0, label=r"$\sigma_{vM} \geq$ 49 MPa")
    fig.colorbar(sc, ax=ax, label=r"$\sigma_{vM}$ [MPa] (below yield)")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("z [mm]")
    ax.set_title(f"von Mises stress, central section y = 70 mm, t = {t:g} s, dx = {spacing * 1e3:g} mm: "
                 f"plastic zone {zone.sum() * spacing**2 * 1e6:.0f} mm$^2$", fontsize=9)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
