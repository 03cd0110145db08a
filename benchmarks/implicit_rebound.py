#!/usr/bin/env python3
"""Speed against accuracy on the rebounding grain (Section 8.3, Tables II,
III): explicit leapfrog at alpha = 0.25 and 1.0, and the implicit theta
scheme (theta = 1/2) at dt_max = 1, 2.5, 5 and 10 dt_exp (dt_exp = 0.25 dx /
s), each to t = 2 us (four wall impacts), on one rank.

    python3 benchmarks/implicit_rebound.py [--end-time T]

(builds with scripts/build.sh into $GMPM_BUILD_DIR, default build/).

The implicit runs use prm/rebounding_grain_implicit.prm (Table III but the
weighted Jacobi preconditioner); two more runs use Table III exactly (no
preconditioner, at most 5 Krylov vectors) and Table I's cap of 10 Krylov
vectors without a preconditioner, at dt_max = 2.5 dt_exp.

Printed per run: wall time of the whole run (s), steps, residual
evaluations, Newton and GMRES iterations (total and per Newton iteration),
dt halvings, max |E - E0|/E0, the energy balance (E + dissipated - E0)/E0
at the end (Eq. (85)), the final x-momentum over the initial one, and
whether the grain spalled: points not linked to the largest body by
chains of points less than one cell apart (from the last particle frame).
A run that stops prints where and why.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wave_speed import decode  # noqa: E402

import numpy as np

from prm_text import last_settings_only

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DX = 1.38006e-4 / 17


def points(output_dir):
    """(x, y) of the material points in the last particle frame."""
    pvd = ET.parse(os.path.join(output_dir, "particles.pvd"))
    last = max(pvd.iter("DataSet"), key=lambda d: float(d.get("timestep")))
    piece = ET.parse(os.path.join(output_dir, last.get("file"))).getroot().find(".//Piece")
    n = int(piece.get("NumberOfPoints"))
    xyz = decode(piece.find("Points/DataArray"), 3 * n)
    return [(xyz[3 * i], xyz[3 * i + 1]) for i in range(n)]


def spalled(xy, link):
    """Points outside the largest set linked by distances < link."""
    parent = list(range(len(xy)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    buckets = {}
    for i, (x, y) in enumerate(xy):
        buckets.setdefault((int(x // link), int(y // link)), []).append(i)
    for (bx, by), members in buckets.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in buckets.get((bx + dx, by + dy), []):
                    for i in members:
                        if i < j and (xy[i][0] - xy[j][0]) ** 2 + (xy[i][1] - xy[j][1]) ** 2 < link ** 2:
                            parent[find(i)] = find(j)
    sizes = {}
    for i in range(len(xy)):
        sizes[find(i)] = sizes.get(find(i), 0) + 1
    return len(xy) - max(sizes.values())


def run(gmpm, work, name, prm, replace, extra, end_time):
    text = open(os.path.join(TOP, "prm", prm)).read()
    for key, value in replace.items():
        text = re.sub(r"set %s *= *[^\n#]*" % re.escape(key), "set %s = %s" % (key, value), text)
    text = text.replace("set End time          = 2e-6", "set End time = %g" % end_time)
    text += "\nsubsection Output\n  set Directory = %s\n  set Output interval = %g\n" \
            "  set Progress interval = 0\nend\n" % (name, end_time)
    text += extra
    path = os.path.join(work, name + ".prm")
    open(path, "w").write(last_settings_only(text))
    start = time.monotonic()
    result = subprocess.run([gmpm, path], cwd=work, capture_output=True, text=True)
    seconds = time.monotonic() - start
    rows = np.loadtxt(os.path.join(work, name, "statistics.csv"), delimiter=",", skiprows=1,
                      ndmin=2).tolist()
    return result, seconds, rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--end-time", type=float, default=2e-6)
    args = parser.parse_args()
    subprocess.run(["bash", os.path.join(TOP, "scripts", "build.sh")], check=True,
                   stdout=subprocess.DEVNULL)
    gmpm = os.path.join(os.environ.get("GMPM_BUILD_DIR", os.path.join(TOP, "build")), "gmpm")

    runs = [("explicit a=0.25", "rebounding_grain.prm", {"CFL number": "0.25"}, ""),
            ("explicit a=1.0", "rebounding_grain.prm", {"CFL number": "1.0"}, "")]
    for k in (1, 2.5, 5, 10):
        runs.append(("implicit WJ k=%g" % k, "rebounding_grain_implicit.prm",
                     {"Maximum time step factor": str(k)}, ""))
    runs.append(("implicit none 5 k=2.5", "rebounding_grain_implicit.prm",
                 {"Preconditioner": "none"}, ""))
    runs.append(("implicit none 10 k=2.5", "rebounding_grain_implicit.prm",
                 {"Preconditioner": "none", "Maximum linear iterations": "10"}, ""))

    print("%-22s %7s %6s %8s %7s %7s %6s %6s %8s %8s %8s %7s" %
          ("run", "wall[s]", "steps", "res.ev", "Newton", "GMRES", "GM/N", "halv",
           "max|dE|", "balance", "px/px0", "spalled"))
    with tempfile.TemporaryDirectory() as work:
        for i, (label, prm, replace, extra) in enumerate(runs):
            result, seconds, rows = run(gmpm, work, "run%d" % i, prm, replace, extra, args.end_time)
            newton = sum(r[24] for r in rows)
            linear = sum(r[25] for r in rows)
            line = "%-22s %7.2f %6d %8d %7d %7d %6.2f %6d %8.3f %+8.4f %+8.3f" % (
                label, seconds, rows[-1][0], sum(r[26] for r in rows), newton, linear,
                linear / newton if newton else 0, sum(r[28] for r in rows),
                max(abs(r[7]) for r in rows), rows[-1][23], rows[-1][8] / rows[0][8])
            if result.returncode == 0:
                print(line + " %7d" % spalled(points(os.path.join(work, "run%d" % i)), DX))
            else:
                errors = [l for l in (result.stdout + result.stderr).splitlines() if "error" in l]
                message = errors[-1].strip() if errors else "exit code %d" % result.returncode
                print(line + "  stopped at t = %.4g s: %s" % (rows[-1][1], message[:160]))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
