#!/bin/sh
# Throughput of deltaSphFluid on the issue-3 reference case (DualSPHysics 5.4 ran it here: 21,001 particles, 35,359
# steps, 327 s, 2.3e6 particle-steps/s, front RMS 0.30 in Z over T <= 2.5). Prints particles, steps, wall seconds,
# particle-steps/s, pair interactions/s and the surge-front RMS error against Martin & Moyce (1952).
# Usage: test/benchmarks/deltaSphThroughput.sh [-threads N] [-endTime T] [-spacing DX] [-integrator NAME]
set -e
here=$(cd "$(dirname "$0")" && pwd)
threads=2; endTime=1.0; spacing=0.01; integrator=symplectic
while [ $# -gt 0 ]; do
    case "$1" in
        -threads) threads=$2; shift ;;
        -endTime) endTime=$2; shift ;;
        -spacing) spacing=$2; shift ;;
        -integrator) integrator=$2; shift ;;
        *) echo "unknown option $1" >&2; exit 1 ;;
    esac
    shift
done
work=$(mktemp -d /tmp/opThroughput.XXXXXX)
cp -r "$here/deltaSphThroughput/." "$work/"
cd "$work"
opDictionary system/controlDict -entry endTime -set "$endTime"
opDictionary system/genParticlesDict -entry spacing -set "$spacing"
opDictionary system/sphSchemes -entry timeIntegration/type -set "$integrator"
genParticles > log.genParticles
start=$(date +%s.%N)
deltaSphFluid -threads "$threads" > log.deltaSphFluid
end=$(date +%s.%N)
/usr/bin/python3 - "$start" "$end" "$integrator" <<'PY'
import re, sys
import numpy as np
wall = float(sys.argv[2]) - float(sys.argv[1])
log = open("log.deltaSphFluid").read()
particles = re.search(r"Particles: fluid (\d+), wall (\d+)", log)
nf, nw = int(particles.group(1)), int(particles.group(2))
stats = re.search(r"Steps: (\d+), particle-steps/s: ([\d.e+-]+), mean neighbours of a fluid particle: ([\d.e+-]+), "
                  r"pair interactions/s: ([\d.e+-]+)", log)
steps, nbrs = int(stats.group(1)), float(stats.group(3))
ps = (nf + nw) * steps / wall
evaluations = 1  # every integrator evaluates the rates once per step
pairs = nf * steps * evaluations * nbrs / wall
front = np.loadtxt("postProcessing/front/0/surgeFront.dat", comments="#")
a, g = 1.0, 9.81
T = front[:, 0] * np.sqrt(2 * g / a)
Z = front[:, 1] / a
rows = [l.split(",") for l in open("martinMoyce1952.csv") if l.strip() and not l.startswith("#")][1:]
refT, refZ = np.array([float(r[1]) for r in rows]), np.array([float(r[2]) for r in rows])
sel = refT <= min(2.5, T.max())
err = np.interp(refT[sel], T, Z) - refZ[sel]
print(f"{sys.argv[3]}: particles {nf + nw} (fluid {nf}), steps {steps}, wall {wall:.1f} s, particle-steps/s {ps:.3g}, "
      f"pair interactions/s {pairs:.3g}, neighbours {nbrs:.1f}, front RMS (T <= 2.5) {np.sqrt(np.mean(err ** 2)):.3f}")
PY
echo "case folder: $work"
