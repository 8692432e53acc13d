#!/bin/sh
# Speed against error on the pushJig tutorial (the seed's case B, 3D, adaptive time step, to t = 1e-4 s): runs it at
# three or more particle spacings, prints a table, and writes pushJigResolution.csv and pushJigResolution.png
# (plastic-zone change against the finest run, against wall time; particle-steps/s against particles).
# Usage: test/benchmarks/pushJigResolution.sh [-threads N] [-spacings "0.01 0.005 0.0025"] [-o DIR]
# Run it on an otherwise idle machine. Needs sphSolidFoam, genParticles and opDictionary on PATH (etc/bashrc).
set -e
here=$(cd "$(dirname "$0")" && pwd)
tutorial="$here/../../tutorials/sphSolidFoam/pushJig"
threads=2; spacings="0.01 0.005 0.0025"; out=$(pwd)
while [ $# -gt 0 ]; do
    case "$1" in
        -threads) threads=$2; shift ;;
        -spacings) spacings=$2; shift ;;
        -o) out=$2; shift ;;
        -h|-help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) echo "pushJigResolution.sh: unknown option '$1' (valid: -threads -spacings -o -help)" >&2; exit 1 ;;
    esac
    shift
done
mkdir -p "$out"
csv="$out/pushJigResolution.csv"
echo "dx_m,particles,steps,wall_s,particle_steps_per_s,zone_area_m2,max_vonMises_Pa" > "$csv"
for dx in $spacings; do
    work=$(mktemp -d /tmp/opPushJig.XXXXXX)
    cp -r "$tutorial/system" "$tutorial/constant" "$tutorial"/*.py "$work/"
    rm -rf "$work/constant/particles"
    cd "$work"
    /usr/bin/python3 makeGeometry.py "$dx"
    opDictionary system/controlDict -entry endTime -set 1e-4 > /dev/null
    genParticles > log.genParticles
    start=$(date +%s.%N)
    sphSolidFoam -threads "$threads" > log.sphSolidFoam
    end=$(date +%s.%N)
    zone=$(/usr/bin/python3 plasticZone.py -time 1e-4)
    /usr/bin/python3 - "$start" "$end" "$dx" "$zone" >> "$csv" <<'PY'
import re, sys
wall = float(sys.argv[2]) - float(sys.argv[1])
log = open("log.sphSolidFoam").read()
particles = int(re.search(r"Solid: (\d+) particles", log).group(1))
steps, rate = re.search(r"Steps: (\d+), particle-steps/s: ([\d.e+-]+)", log).groups()
f = sys.argv[4].split()
print(f"{sys.argv[3]},{particles},{steps},{wall:.2f},{float(rate):.4g},{f[5]},{f[9]}")
PY
    cd - > /dev/null
    rm -rf "$work"
done
/usr/bin/python3 - "$csv" <<'PY'
import sys
import numpy as np
rows = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
finest = rows["zone_area_m2"][np.argmin(rows["dx_m"])]
print(f"{'dx [mm]':>8} {'particles':>10} {'steps':>6} {'wall [s]':>9} {'p-steps/s':>10} {'zone [mm^2]':>12} {'vs finest':>10}")
for r in rows:
    print(f"{r['dx_m'] * 1e3:8.3g} {int(r['particles']):10d} {int(r['steps']):6d} {r['wall_s']:9.1f} "
          f"{r['particle_steps_per_s']:10.3g} {r['zone_area_m2'] * 1e6:12.0f} {(r['zone_area_m2'] / finest - 1) * 100:+9.1f} %")
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
coarse = rows["dx_m"] > rows["dx_m"].min()
a.loglog(rows["wall_s"][coarse], np.abs(rows["zone_area_m2"][coarse] / finest - 1) * 100, "o-")
for r in rows[coarse]:
    a.annotate(f"dx {r['dx_m'] * 1e3:g} mm", (r["wall_s"], abs(r["zone_area_m2"] / finest - 1) * 100))
a.set_xlabel("wall time [s]")
a.set_ylabel("|plastic zone / finest - 1| [%]")
a.set_title("push jig, t = 1e-4 s: error against time")
b.semilogx(rows["particles"], rows["particle_steps_per_s"], "s-")
b.set_xlabel("particles")
b.set_ylabel("particle-steps / s")
b.set_title("throughput (3D, plasticity, contact)")
fig.tight_layout()
fig.savefig(sys.argv[1].replace(".csv", ".png"), dpi=110)
PY
