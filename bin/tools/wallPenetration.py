"""The walls' check for a tutorial's validate: reads postProcessing/<name>/<startTime>/wallPenetration.dat (the
wallPenetration function object's Time inside beyond maxDepth/dx maxDepthId) and says whether any fluid particle got
more than `tolerance` dx past a wall face at any time the object ran."""
import glob
import os


def check(case=".", name="walls", tolerance=0.1):
    """Returns (ok, message)."""
    files = sorted(glob.glob(os.path.join(case, "postProcessing", name, "*", "wallPenetration.dat")))
    if not files:
        return False, f"no postProcessing/{name}/*/wallPenetration.dat (is the wallPenetration function object on?)"
    worst = (0.0, 0.0, 0, 0)  # depth/dx, time, inside, beyond
    rows = 0
    for path in files:
        for line in open(path):
            if not line.strip() or line.startswith("#"):
                continue
            t, inside, beyond, depth = (float(v) for v in line.split()[:4])
            rows += 1
            worst = max(worst, (depth, t, int(inside), int(beyond)))
    depth, t, inside, beyond = worst
    where = f" (at t = {t:.4g} s, {inside} inside, {beyond} past {tolerance} dx)" if depth > 0 else ""
    message = (f"walls: deepest fluid particle {depth:.3f} dx past a wall face{where} over {rows} samples; "
               f"tolerance {tolerance} dx")
    return rows > 0 and depth <= tolerance, message
