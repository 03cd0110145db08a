#!/usr/bin/env python3
"""Stability at the extremes: a matrix of small scenes pushed to the limits
of time step, resolution, stiffness contrast, speed and point placement.

    python3 tests/stability_01.py GMPM [--dim 2|3] [--jobs N] [--csv FILE]

Every case must either

- hold: run to its end time with every statistics value finite and, for
  the theta scheme (theta >= 1/2, no friction, no plasticity), the energy
  bound of Eqs. (89)-(90), E^n <= E^0 + W^n + 0.01 E_s in every row (W^n
  the work of walls, drivers and gravity: the columns normal_contact_work,
  bond_work, gravity_work, driven_grain_work); an explicit run must not
  blow up silently (E^n <= 10 (E^0 + |W^n|)); or
- stop with a clear message: exit code 1 and 'gmpm: error:' on stderr
  with a message naming the step ('Step N, t = ...') or a parameter;

never crash (a signal), hang (60 s), write nan or inf, or exit 0 having
blown up. A single grain that touches no wall (the faces and periodic
families) must keep its momentum to 1e-9 in every row it wrote.

The faces family found that a grain whose points all lie on cell faces
gives no mass to the nodes on the far side of their cells, whose shape
gradients are not zero: the rigid translation had a strain rate and lost
a quarter of its momentum per step (before ParticleGridTransfer's
point_gradients); now its energy and momentum are exact. The cases (2D; in 3D the same but the contrast family, on a
coarser grid):

  dt        implicit theta = 1/2 and 1 at 1, 10, 50, 100 dt_exp: an
            elastic disk (sphere) hitting a wall at 1 m/s (the wave speed
            is 116 m/s)
  ppc       points per cell 1 to 4 (per direction), explicit and implicit
            at 10 dt_exp, the same impact
  contrast  a box 1000x stiffer resting on a soft box on the floor under
            gravity, explicit and implicit at 10 dt_exp of the stiff box
  fast      the disk hitting the wall at 0.9 of its wave speed, explicit
            and implicit at 1 and 10 dt_exp
  faces     a box with one point per cell moving diagonally by exactly
            half a cell per step (64 m/s, fixed dt = 2^-11 s, periodic
            sides), so that every other step each point lies exactly on
            cell corners; explicit and implicit
  periodic  the disk crossing a periodic side at 5 m/s, explicit and
            implicit

It prints one line per case (family, variant, outcome, steps, largest
energy excess) and exits non-zero if a case fails. --csv writes the
results for scripts/stability_map.py.
"""
import argparse
import concurrent.futures
import csv
import os
import re
import subprocess
import sys
import tempfile

TIMEOUT = 60
WAVE_SPEED = 116.0  # P-wave speed of the soft material (m/s)
FACE_SPEED = 64.0  # m/s per direction: half a cell (1/32 m) per step of
FACE_STEP = 2.0 ** -11  # s (alpha = 0.9 of the CFL step)


def scene(dim, integrator="explicit", theta=0.5, factor=1, ppc=2, speed=1.0,
          periodic=False, contrast=False, faces=False):
    """The .prm text of one case."""
    n = 16 if dim == 2 else 10
    dx = 1.0 / n

    def vec(*values):
        return ", ".join("%.10g" % v for v in values[:dim])

    mid = [0.5] * 3
    grains = []
    if contrast:
        grains.append(("box", vec(0.25, 0, 0.25), vec(0.75, 0.25, 0.75), "soft", vec(0, 0, 0)))
        grains.append(("box", vec(0.25, 0.26, 0.25), vec(0.75, 0.5, 0.75), "stiff",
                       vec(0, 0, 0)))
    elif faces:
        # One point per cell, at the cell centres, moving diagonally by
        # exactly half a cell per step (dx = 1/16 m, v = 64 m/s per
        # direction, dt = 2^-11 s: dyadic numbers, so v and x stay exact):
        # every other step each point sits on a cell corner (an edge or
        # face centre in 3D...). Periodic on every side.
        grains.append(("box", vec(0.25, 0.25, 0.25), vec(0.5, 0.5, 0.5), "soft",
                       vec(FACE_SPEED, FACE_SPEED, FACE_SPEED)))
    else:
        # Edge 0.02 m from the right wall, moving right.
        centre = vec(0.98 - 0.25, *mid[1:]) if not periodic else vec(0.8, *mid[1:])
        grains.append(("disk", centre, "0.25", "soft", vec(speed, 0, 0)))
    text = "set Dimension = %d\n" % dim
    text += ("subsection Geometry\n  set Lower corner = %s\n  set Upper corner = %s\n"
             "  set Number of cells = %s\nend\n" % (vec(0, 0, 0), vec(1, 1, 1),
                                                     ", ".join([str(n)] * dim)))
    # Only the materials the grains use: every material's wave speed enters
    # the explicit step (122).
    materials = (("soft", 1e7), ("stiff", 1e10)) if contrast else (("soft", 1e7),)
    text += "subsection Materials\n  set Number of materials = %d\n" % len(materials)
    for k, (name, young) in enumerate(materials):
        text += ("  subsection Material %d\n    set Name = %s\n    set Density = 1000\n"
                 "    set Elastic constants = Young and Poisson\n"
                 "    set Young's modulus = %g\n    set Poisson's ratio = 0.3\n  end\n"
                 % (k + 1, name, young))
    text += "end\n"
    text += "subsection Grains\n  set Number of grains = %d\n  set Points per cell = %d\n" \
        % (len(grains), ppc)
    for k, g in enumerate(grains):
        text += "  subsection Grain %d\n    set Shape = %s\n" % (k + 1, g[0])
        if g[0] == "box":
            text += "    set Lower corner = %s\n    set Upper corner = %s\n" % (g[1], g[2])
        else:
            text += "    set Center = %s\n    set Radius = %s\n" % (g[1], g[2])
        text += "    set Material = %s\n    set Velocity = %s\n  end\n" % (g[3], g[4])
    text += "end\n"
    # Long enough for the impact (or a period of the stacked boxes, or the
    # crossing of the periodic side).
    end_time = 0.06 if not periodic else 0.08
    if speed > 10:
        end_time = 0.02
    control = "  set Time step control = CFL\n  set CFL number = 0.25\n"
    if faces:
        end_time = 40 * FACE_STEP
        control = "  set Time step control = fixed\n  set Time step = %.17g\n" % FACE_STEP
    text += ("subsection Time integration\n  set Integrator = %s\n  set End time = %.17g\n"
             "%s  set Gravity = %s\nend\n"
             % (integrator, end_time, control,
                vec(0, -10, 0) if contrast else vec(0, 0, 0)))
    text += ("subsection Implicit solver\n  set Theta = %g\n"
             "  set Maximum time step factor = %g\n  set Characteristic velocity = %g\nend\n"
             % (theta, factor, max(speed, 1.0)))
    sides = ["Left", "Right", "Bottom", "Top", "Back", "Front"][:2 * dim]
    text += "subsection Boundary\n"
    for side in sides:
        kind = "periodic" if (periodic and side in ("Left", "Right")) or faces else "wall"
        text += "  set %s = %s\n" % (side, kind)
    text += "end\n"
    text += ("subsection Output\n  set Directory = out\n  set Output interval = 0\n"
             "  set Statistics interval = 1\n  set Progress interval = 0\nend\n")
    return text


def cases(dim):
    """(family, variant, keyword arguments of scene(), energy-bound flag)."""
    found = []
    factors = (1, 10, 50, 100) if dim == 2 else (1, 10, 100)
    for theta in (0.5, 1.0):
        for factor in factors:
            found.append(("dt", "theta=%g %gx" % (theta, factor),
                          dict(integrator="implicit", theta=theta, factor=factor), True))
    for ppc in ((1, 2, 3, 4) if dim == 2 else (1, 2)):
        found.append(("ppc", "explicit ppc=%d" % ppc, dict(ppc=ppc), False))
        found.append(("ppc", "implicit ppc=%d" % ppc,
                      dict(integrator="implicit", factor=10, ppc=ppc), True))
    if dim == 2:
        found.append(("contrast", "explicit", dict(contrast=True), False))
        found.append(("contrast", "implicit 10x",
                      dict(contrast=True, integrator="implicit", factor=10), True))
    fast = 0.9 * WAVE_SPEED
    found.append(("fast", "explicit", dict(speed=fast), False))
    for factor in (1, 10):
        found.append(("fast", "implicit %gx" % factor,
                      dict(speed=fast, integrator="implicit", factor=factor), True))
    found.append(("faces", "explicit", dict(faces=True, ppc=1, speed=FACE_SPEED), False))
    found.append(("faces", "implicit",
                  dict(faces=True, ppc=1, speed=FACE_SPEED, integrator="implicit"), True))
    found.append(("periodic", "explicit", dict(periodic=True, speed=5.0), False))
    found.append(("periodic", "implicit 10x",
                  dict(periodic=True, speed=5.0, integrator="implicit", factor=10), True))
    return found


def read_statistics(path):
    with open(path) as f:
        names = f.readline().strip().split(",")
        rows = [[float(x) for x in line.split(",")] for line in f if line.strip()]
    return [dict(zip(names, row)) for row in rows]


FREE = ("faces", "periodic")


def run_case(gmpm, dim, case, work):
    family, variant, kwargs, bound = case
    os.makedirs(work, exist_ok=True)
    prm = os.path.join(work, "case.prm")
    with open(prm, "w") as f:
        f.write(scene(dim, **kwargs))
    result = {"family": family, "variant": variant, "steps": 0, "excess": 0.0, "why": ""}
    try:
        p = subprocess.run([gmpm, prm], cwd=work, capture_output=True, text=True,
                           errors="replace", timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return dict(result, outcome="FAILED", why="hang (no end within %d s)" % TIMEOUT)
    if p.returncode < 0 or p.returncode > 1:
        return dict(result, outcome="FAILED", why="exit %d (signal or crash): %s"
                    % (p.returncode, p.stderr.strip()[-200:]))
    statistics = os.path.join(work, "out", "statistics.csv")
    rows = read_statistics(statistics) if os.path.exists(statistics) else []
    if any(v != v or abs(v) == float("inf") for row in rows for v in row.values()):
        return dict(result, outcome="FAILED", why="nan or inf in the statistics")
    result["steps"] = int(rows[-1]["step"]) if rows else 0
    if rows:
        E0 = rows[0]["total_energy"]
        scale = E0 if E0 > 0 else max(r["total_energy"] for r in rows)
        work_done = [r["normal_contact_work"] + r["bond_work"] + r["gravity_work"] +
                     r["driven_grain_work"] for r in rows]
        result["excess"] = max((r["total_energy"] - w - E0) / scale
                               for r, w in zip(rows, work_done))
        blown_up = any(r["total_energy"] > 10 * (E0 + abs(w)) for r, w in zip(rows, work_done))
        if family in FREE:
            axes = [c for c in ("momentum_x", "momentum_y", "momentum_z") if c in rows[0]]
            p0 = max(abs(rows[0][c]) for c in axes)
            drift = max(abs(r[c] - rows[0][c]) for r in rows for c in axes) / p0
            if drift > 1e-9:
                return dict(result, outcome="FAILED",
                            why="the momentum of a free grain changed by %.3g of p0" % drift)
    if p.returncode == 1:
        message = p.stderr.split("gmpm: error:", 1)
        text = " ".join(message[1].split()) if len(message) == 2 else ""
        if not re.search(r"Step \d+, t = |'[A-Z][^']*'|<[A-Z][^>]*>", text):
            return dict(result, outcome="FAILED",
                        why="exit 1 without a message naming the step or a parameter: "
                        + p.stderr.strip()[-200:])
        return dict(result, outcome="stopped", why=text[:160])
    if not rows:
        return dict(result, outcome="FAILED", why="exit 0 without statistics")
    if bound and result["excess"] > 0.01:
        return dict(result, outcome="FAILED",
                    why="exit 0 with E - W - E0 = %.3g E_s > 0.01" % result["excess"])
    if blown_up:
        return dict(result, outcome="FAILED", why="exit 0 with E > 10 (E0 + |W|)")
    return dict(result, outcome="holds")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("gmpm")
    parser.add_argument("--dim", type=int, default=2, choices=(2, 3))
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--csv", help="write the results to this CSV file")
    args = parser.parse_args()
    gmpm = os.path.abspath(args.gmpm)
    matrix = cases(args.dim)
    with tempfile.TemporaryDirectory() as top:
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            results = list(pool.map(
                lambda k: run_case(gmpm, args.dim, matrix[k],
                                   os.path.join(top, "%02d" % k)), range(len(matrix))))
    print("%dD stability matrix: %d cases" % (args.dim, len(results)))
    for r in results:
        print("%-9s %-16s %-8s steps %5d  max (E - W - E0)/E_s %+.2e  %s"
              % (r["family"], r["variant"], r["outcome"], r["steps"], r["excess"], r["why"]))
    counts = {k: sum(r["outcome"] == k for r in results) for k in ("holds", "stopped", "FAILED")}
    print("holds %d, stopped with a message %d, failed %d"
          % (counts["holds"], counts["stopped"], counts["FAILED"]))
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=["family", "variant", "outcome", "steps",
                                                   "excess", "why"])
            writer.writeheader()
            writer.writerows(results)
    return 1 if counts["FAILED"] or not results else 0


if __name__ == "__main__":
    sys.exit(main())
