#!/usr/bin/env python3
"""Cost and accuracy of the implicit theta scheme against the explicit
leapfrog on larger scenes, one rank.

    python3 benchmarks/implicit_speed.py [block|collision|all]

block: benchmarks/settling_block.prm (40 000 points, 0.04 s). Runs the
explicit scheme at alpha = 0.25 (dt_exp) and 1.0, the implicit scheme
(theta = 1/2, weighted Jacobi) at dt = 2.5, 5, 10, 25, 50 and 100 dt_exp,
and a
reference: explicit at alpha = 0.1. Accuracy: the vertical momentum history
p_y(t) (the block's sag velocity) against the reference, interpolated
linearly in time: max_t |p_y - p_ref| / max_t |p_ref|. Speed: wall time of
the time loop, and its ratio to the explicit run at alpha = 0.25.

collision: benchmarks/two_disks.prm (102 936 points) to t = 2.4 s, into
the contact (it starts at t = 1.6 s): explicit at its fixed dt = 5e-4 s and
implicit at dt = 10 dt_exp (6.7e-3 s; the strain-increment limit (119),
which would cut dt below 5e-4 s at the contact of these soft disks, is
lifted). Printed: time per step, and the cost of an
implicit step in explicit steps.

Each run prints steps, residual evaluations, Newton and GMRES iterations,
loop seconds (from gmpm's particle-steps/s) and seconds per step.
Builds with scripts/build.sh into $GMPM_BUILD_DIR (default build/).
"""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

from prm_text import last_settings_only

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(gmpm, work, name, prm, replace, extra):
    text = open(os.path.join(TOP, "benchmarks", prm)).read()
    for key, value in replace.items():
        text, n = re.subn(r"set %s *= *[^\n#]*" % re.escape(key), "set %s = %s" % (key, value), text)
        if n == 0:
            raise KeyError(key)
    text += "\nsubsection Output\n  set Directory = %s\n  set Progress interval = 0\nend\n" % name
    text += extra
    path = os.path.join(work, name + ".prm")
    open(path, "w").write(last_settings_only(text))
    result = subprocess.run([gmpm, path], cwd=work, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("%s failed:\n%s%s" % (name, result.stdout, result.stderr))
    finished = re.search(r"Finished: (\d+) steps .*; ([0-9.e+]+) particle-steps/s", result.stdout)
    n_points = int(re.search(r"(\d+) material points", result.stdout).group(1))
    steps, rate = int(finished.group(1)), float(finished.group(2))
    rows = np.loadtxt(os.path.join(work, name, "statistics.csv"), delimiter=",", skiprows=1,
                      ndmin=2).tolist()
    return {"steps": steps, "seconds": n_points * steps / rate, "rows": rows,
            "evaluations": sum(r[26] for r in rows), "newton": sum(r[24] for r in rows),
            "linear": sum(r[25] for r in rows)}


def interpolate(rows, t, column):
    for a, b in zip(rows, rows[1:]):
        if a[1] <= t <= b[1]:
            w = (t - a[1]) / (b[1] - a[1]) if b[1] > a[1] else 0
            return a[column] + w * (b[column] - a[column])
    return rows[-1][column]


def print_run(label, r, extra=""):
    per_newton = r["linear"] / r["newton"] if r["newton"] else 0
    print("%-24s %6d %8d %7d %7d %6.2f %8.2f %9.2f %s" % (
        label, r["steps"], r["evaluations"], r["newton"], r["linear"], per_newton,
        r["seconds"], 1e3 * r["seconds"] / r["steps"], extra))
    sys.stdout.flush()


HEADER = "%-24s %6s %8s %7s %7s %6s %8s %9s" % (
    "run", "steps", "res.ev", "Newton", "GMRES", "GM/N", "loop[s]", "ms/step")
IMPLICIT = "subsection Time integration\n  set Integrator = implicit\nend\n"


def block(gmpm, work):
    print("settling block, 40 000 points, t = 0.04 s")
    print(HEADER + "  error(p_y)  speed-up")
    reference = run(gmpm, work, "reference", "settling_block.prm", {"CFL number": "0.1"}, "")
    p_max = max(abs(r[9]) for r in reference["rows"])
    runs = [("explicit alpha=0.25", {}, ""), ("explicit alpha=1.0", {"CFL number": "1.0"}, "")]
    for k in (2.5, 5, 10, 25, 50, 100):
        runs.append(("implicit dt=%g dt_exp" % k, {"Maximum time step factor": str(k)}, IMPLICIT))
    baseline = None
    for index, (label, replace, extra) in enumerate(runs):
        r = run(gmpm, work, "run%d" % index, "settling_block.prm", replace, extra)
        error = max(abs(row[9] - interpolate(reference["rows"], row[1], 9)) for row in r["rows"]) / p_max
        baseline = baseline or r["seconds"]
        print_run(label, r, "%10.2e %9.2f" % (error, baseline / r["seconds"]))
    print_run("reference alpha=0.1", reference)


def collision(gmpm, work):
    print("two disks, 102 936 points, t = 2.4 s")
    print(HEADER)
    common = {"End time": "2.4", "Statistics interval": "1"}
    e = run(gmpm, work, "explicit", "two_disks.prm", common, "")
    print_run("explicit dt=5e-4", e)
    i = run(gmpm, work, "implicit", "two_disks.prm", dict(common, **{"Time step control": "CFL"}),
            "subsection Time integration\n  set Integrator = implicit\n"
            "  set Maximum strain increment = 1\nend\n"
            "subsection Implicit solver\n  set Characteristic velocity = 0.1\n"
            "  set Preconditioner = weighted Jacobi\n  set Maximum time step factor = 10\nend\n")
    print_run("implicit dt=10 dt_exp", i)
    ratio = (i["seconds"] / i["steps"]) / (e["seconds"] / e["steps"])
    print("one implicit step costs %.1f explicit steps; implicit/explicit wall time %.2f"
          % (ratio, i["seconds"] / e["seconds"]))


def main():
    which = sys.argv[1] if len(sys.argv) > 1 else "all"
    subprocess.run(["bash", os.path.join(TOP, "scripts", "build.sh")], check=True,
                   stdout=subprocess.DEVNULL)
    gmpm = os.path.join(os.environ.get("GMPM_BUILD_DIR", os.path.join(TOP, "build")), "gmpm")
    with tempfile.TemporaryDirectory() as work:
        if which in ("block", "all"):
            block(gmpm, work)
        if which in ("collision", "all"):
            collision(gmpm, work)


if __name__ == "__main__":
    main()
