"""The tutorials' cases as the test scripts use them (fuzzApplications, restartEveryTutorial): where they are, and a
copy of each made ready to run (its geometry made, genParticles run), at the dictionaries' own settings."""
import os
import shutil
import subprocess
import sys

APPS = ["genParticles", "deltaSphFluid", "sphSolidFoam", "fsiCoupled", "vortexPlate"]
# Cases whose Allrun makes their geometry before genParticles: the command (relative to the tutorials folder), at the
# -test spacing.
PREPARE = {"sphSolidFoam/pushJig": ["sphSolidFoam/pushJig/makeGeometry.py", "0.01"],
           "sphSolidFoam/pushJigFast": ["sphSolidFoam/pushJig/makeGeometry.py", "0.01", "50"]}
# Cases that read another case's output through a relative path (../<sibling>/...): the sibling, copied beside the
# copy and run first with this command.
SIBLINGS = {"sphSolidFoam/vortexLoadedPlate/solid": ("vortex", ["vortexPlate"])}


def application(case, folder_app):
    """The solver a case runs: its controlDict's application where that is one of APPS (a tutorial of one app's
    folder may hold another app's case: vortexLoadedPlate's vortexPlate and sphSolidFoam runs), else the folder's."""
    if folder_app == "genParticles":
        return folder_app
    try:
        with open(os.path.join(case, "system", "controlDict")) as f:
            for line in f:
                words = line.split()
                if len(words) >= 2 and words[0] == "application" and words[1].rstrip(";") in APPS:
                    return words[1].rstrip(";")
    except OSError:
        pass
    return folder_app


def run(command, cwd, limit):
    """(exit code, output); exit code None when the command did not end within limit seconds."""
    try:
        p = subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=limit, errors="replace")
    except subprocess.TimeoutExpired:
        return None, ""
    return p.returncode, p.stdout + p.stderr


def cases(top, apps=APPS):
    """(app, name, folder) of each tutorial, or of each case folder of a tutorial that holds several; app is the
    solver the case runs (application())."""
    found = []
    for folder_app in APPS:
        appDir = os.path.join(top, "tutorials", folder_app)
        if not os.path.isdir(appDir):
            continue
        for tutorial in sorted(os.listdir(appDir)):
            source = os.path.join(appDir, tutorial)
            if not os.path.isfile(os.path.join(source, "Allrun")):
                continue
            if os.path.isdir(os.path.join(source, "system")):
                found.append((application(source, folder_app), tutorial, source))
            else:
                for sub in sorted(os.listdir(source)):
                    case = os.path.join(source, sub)
                    if os.path.isdir(os.path.join(case, "system")):
                        found.append((application(case, folder_app), f"{tutorial}/{sub}", case))
    return [c for c in found if c[0] in apps]


def prepare(top, app, name, source, base, limit=120):
    """Copies the case to base and makes its particles; returns None, or what failed."""
    ignored = shutil.ignore_patterns("[1-9]*", "0.*", "postProcessing", "log.*")
    if f"{app}/{name}" in SIBLINGS:
        sibling, command = SIBLINGS[f"{app}/{name}"]
        there = os.path.join(os.path.dirname(base), sibling)
        if not os.path.isdir(there):
            shutil.copytree(os.path.join(os.path.dirname(source), sibling), there, ignore=ignored)
            rc, out = run(command, there, limit)
            if rc != 0:
                return f"{app}/{name}: running {' '.join(command)} in its sibling {sibling}/ failed:\n{out[-800:]}"
    shutil.copytree(source, base, ignore=ignored)
    if f"{app}/{name}" in PREPARE:
        script, *arguments = PREPARE[f"{app}/{name}"]
        rc, out = run([sys.executable, os.path.join(top, "tutorials", script)] + arguments, base, limit)
        if rc != 0:
            return f"{app}/{name}: preparing the geometry failed:\n{out[-800:]}"
    if os.path.isfile(os.path.join(base, "system", "genParticlesDict")):
        rc, out = run(["genParticles"], base, limit)
        if rc != 0:
            return f"{app}/{name}: genParticles on the unmutated case failed:\n{out[-800:]}"
    return None
