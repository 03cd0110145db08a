#!/usr/bin/env python3
"""The implicit solver's preconditioners against each other (issue 12), one
rank:

    python3 benchmarks/preconditioners.py table1 [--cells 64] [--rebuild 1]
        [--threshold 0] [--footprint 'carry over'] [--preconditioners P,Q]
    python3 benchmarks/preconditioners.py block [--cells 100,200,400]
        [--factors 10,25,50,100,400] [--steps 8] [--preconditioners P,Q]
    python3 benchmarks/preconditioners.py plate [--factors 25,50,100,400]
        [--preconditioners P,Q]

table1: Table I of the paper: the rebounding grain
(prm/rebounding_grain_implicit.prm, theta = 1/2, dt <= 2.5 dt_exp) on a
64 x 64 grid of the same domain (the grain 17 cells in radius) to
t = 0.5 us, at most 10 Krylov vectors: no preconditioner, weighted Jacobi
(the paper's one level), the paper's multilevel V-cycle with 1 to 6 levels
(1 = weighted Jacobi) and with post-smoothing (2 to 6 levels), algebraic
multigrid, geometric multigrid with 2 to 6 levels (Chebyshev and ILU(0)
smoothing) and incomplete LU (ILU(0)); with --preconditioners only the
rows of those. --footprint sets Preconditioner on footprint change for
every row that allows it (not the multilevel V-cycle with coarse levels,
which always rebuilds).

block: mesh and step independence on the settling block
(benchmarks/settling_block.prm): the block of n x n cells (2 x 2 points per
cell) for each n of --cells, at dt = k dt_exp for each k of --factors,
--steps implicit steps each, for every preconditioner; and --steps * 10
explicit steps (alpha = 0.25) of the same grid for the cost of one explicit
step.

plate: benchmarks/stiff_plate.prm, the settling block under a plate 1000
times stiffer, bonded to it, at dt = k dt_exp of the plate, --steps steps,
with both values of Preconditioner coupling (per grain, contact).

Printed per run: steps, dt halvings, Newton and GMRES iterations (total and
per Newton iteration), residual evaluations per step, preconditioner
builds, seconds of the time loop per step and, for the block, that cost in
explicit steps of the same grid. Builds with scripts/build.sh into
$GMPM_BUILD_DIR (default build/).
"""
import argparse
import math
import os
import re
import sys
import tempfile

from gmpm_runs import TOP, build_gmpm, run as run_gmpm
PRECONDITIONERS = ["weighted Jacobi", "multilevel", "multilevel post-smoothed", "algebraic multigrid",
                   "geometric multigrid", "geometric multigrid ILU-smoothed",
                   "geometric multigrid probed Jacobian", "incomplete LU"]


def substitute(text, key, value):
    text, n = re.subn(r"set %s *= *[^\n#]*" % re.escape(key), "set %s = %s" % (key, value), text)
    if n == 0:
        raise KeyError(key)
    return text


def run(gmpm, work, name, text):
    """Run the scene @p text without frames; its measured totals."""
    return run_gmpm(gmpm, work, name, text, "  set Output interval = 0\n")


HEADER = "%-44s %5s %4s %6s %6s %6s %7s %6s %9s" % (
    "run", "steps", "halv", "Newton", "GMRES", "GM/N", "eval/st", "builds", "ms/step")


def print_run(label, r, extra=""):
    if "failed" in r:
        print("%-44s failed: %s" % (label, r["failed"]))
    else:
        per_newton = r["linear"] / r["newton"] if r["newton"] else 0
        print("%-44s %5d %4d %6d %6d %6.2f %7.2f %6d %9.2f %s" % (
            label, r["steps"], r["halvings"], r["newton"], r["linear"], per_newton,
            r["evaluations"] / r["steps"], r["builds"], 1e3 * r["seconds"] / r["steps"], extra))
    sys.stdout.flush()


def solver(preconditioner, levels=None, krylov=None, rebuild=None, coupling=None, threshold=None,
           footprint=None):
    """The Implicit solver subsection; "multilevel post-smoothed" is the
    multilevel V-cycle with Multilevel post-smoothing = true, "geometric
    multigrid ILU-smoothed" the geometric multigrid with Multigrid smoother
    = incomplete LU, "geometric multigrid probed Jacobian" the geometric
    multigrid with Krylov operator = probed Jacobian."""
    post = preconditioner == "multilevel post-smoothed"
    ilu_smoothed = preconditioner == "geometric multigrid ILU-smoothed"
    probed = preconditioner == "geometric multigrid probed Jacobian"
    text = "\nsubsection Implicit solver\n  set Preconditioner = %s\n" % (
        "multilevel" if post else
        "geometric multigrid" if ilu_smoothed or probed else preconditioner)
    if post:
        text += "  set Multilevel post-smoothing = true\n"
    if ilu_smoothed:
        text += "  set Multigrid smoother = incomplete LU\n"
    if probed:
        text += "  set Krylov operator = probed Jacobian\n"
    if coupling:
        text += "  set Preconditioner coupling = %s\n" % coupling
    if rebuild:
        text += "  set Preconditioner rebuild interval = %d\n" % rebuild
    if threshold:
        text += "  set Preconditioner rebuild threshold = %g\n" % threshold
    if footprint and not (preconditioner.startswith("multilevel") and levels and levels > 1):
        text += "  set Preconditioner on footprint change = %s\n" % footprint
    if levels:
        text += "  set Multigrid levels = %d\n" % levels
    if krylov:
        text += "  set Maximum linear iterations = %d\n" % krylov
    return text + "end\n"


def table1(gmpm, work, cells, rebuild, threshold, footprint, preconditioners):
    base = open(os.path.join(TOP, "prm", "rebounding_grain_implicit.prm")).read()
    base = substitute(base, "Number of cells", "%d, %d" % (cells, cells))
    base = substitute(base, "End time", "0.5e-6")
    print("Table I: rebounding grain, %d x %d grid, t = 0.5 us, <= 10 Krylov vectors, "
          "preconditioner rebuilt every %d steps%s, on footprint change: %s" % (
              cells, cells, rebuild,
              " or after a step above %g GMRES per Newton iteration" % threshold if threshold else "",
              footprint))
    print(HEADER + "  max|dE|/E0")
    runs = [("no preconditioner", "none", solver("none", krylov=10, footprint=footprint)),
            ("weighted Jacobi (1 level)", "weighted Jacobi",
             solver("weighted Jacobi", krylov=10, rebuild=rebuild, threshold=threshold, footprint=footprint))]
    runs += [("multilevel V-cycle, %d levels" % l, "multilevel",
              solver("multilevel", l, 10, rebuild, threshold=threshold, footprint=footprint))
             for l in range(1, 7)]
    runs += [("multilevel post-smoothed, %d levels" % l, "multilevel post-smoothed",
              solver("multilevel post-smoothed", l, 10, rebuild, threshold=threshold, footprint=footprint))
             for l in range(2, 7)]
    runs += [("algebraic multigrid", "algebraic multigrid",
             solver("algebraic multigrid", krylov=10, rebuild=rebuild, threshold=threshold, footprint=footprint))]
    runs += [("geometric multigrid, %d levels" % l, "geometric multigrid",
              solver("geometric multigrid", l, 10, rebuild, threshold=threshold, footprint=footprint))
             for l in range(2, 7)]
    runs += [("geometric multigrid ILU(0)-smoothed, %d levels" % l,
              "geometric multigrid ILU-smoothed",
              solver("geometric multigrid ILU-smoothed", l, 10, rebuild, threshold=threshold, footprint=footprint))
             for l in range(2, 7)]
    runs += [("incomplete LU, ILU(0)", "incomplete LU",
              solver("incomplete LU", krylov=10, rebuild=rebuild, threshold=threshold, footprint=footprint))]
    for index, (label, preconditioner, extra) in enumerate(runs):
        if preconditioners and preconditioner not in preconditioners:
            continue
        r = run(gmpm, work, "table1_%d" % index, base + extra)
        print_run(label, r, "%10.4f" % r.get("max_energy_change", math.nan))


def settling_block(cells, factor, steps, implicit):
    text = open(os.path.join(TOP, "benchmarks", "settling_block.prm")).read()
    text = substitute(text, "Number of cells", "%d, %d" % (round(1.2 * cells), round(1.1 * cells)))
    text = substitute(text, "End time", "10")
    text = substitute(text, "Maximum time step factor", str(factor))
    text += "\nsubsection Time integration\n  set Maximum number of steps = %d\n" % steps
    if implicit:
        text += "  set Integrator = implicit\n"
    return text + "end\n"


def block(gmpm, work, cells_list, factors, steps, preconditioners=PRECONDITIONERS):
    print("settling block, %d implicit steps per run, one rank" % steps)
    print(HEADER + "  explicit steps")
    for cells in cells_list:
        e = run(gmpm, work, "explicit_%d" % cells, settling_block(cells, 1, 10 * steps, False))
        explicit = e["seconds"] / e["steps"]
        print_run("%d^2 cells: explicit alpha = 0.25" % cells, e)
        for k in factors:
            for p in preconditioners:
                name = "block_%d_%g_%s" % (cells, k, p.replace(" ", "_"))
                r = run(gmpm, work, name, settling_block(cells, k, steps, True) + solver(p))
                print_run("%d^2, %g dt_exp, %s" % (cells, k, p), r,
                          "%8.2f" % (r["seconds"] / r["steps"] / explicit) if "seconds" in r else "")


def plate(gmpm, work, factors, steps, preconditioners=PRECONDITIONERS):
    base = open(os.path.join(TOP, "benchmarks", "stiff_plate.prm")).read()
    print("settling block under a plate 1000 x stiffer, %d steps per run" % steps)
    print(HEADER)
    for k in factors:
        for coupling in ["per grain", "contact"]:
            for p in preconditioners:
                text = substitute(base, "Maximum time step factor", str(k))
                text += "\nsubsection Time integration\n  set Maximum number of steps = %d\nend\n" % steps
                name = "plate_%g_%s_%s" % (k, p.replace(" ", "_"), coupling.replace(" ", "_"))
                r = run(gmpm, work, name, text + solver(p, coupling=coupling))
                print_run("%g dt_exp, %s, %s" % (k, coupling, p), r)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("which", choices=["table1", "block", "plate"])
    parser.add_argument("--cells", default=None)
    parser.add_argument("--factors", default=None)
    parser.add_argument("--steps", type=int, default=8)
    parser.add_argument("--preconditioners", default=None,
                        help="comma-separated subset of " + ", ".join(PRECONDITIONERS) +
                        " (table1: also none; default: all)")
    parser.add_argument("--rebuild", type=int, default=1,
                        help="table1: Preconditioner rebuild interval")
    parser.add_argument("--threshold", type=float, default=0,
                        help="table1: Preconditioner rebuild threshold")
    parser.add_argument("--footprint", default="rebuild", choices=["rebuild", "carry over"],
                        help="table1: Preconditioner on footprint change")
    args = parser.parse_args()
    gmpm = build_gmpm()
    with tempfile.TemporaryDirectory() as work:
        if args.which == "table1":
            table1(gmpm, work, int(args.cells or 64), args.rebuild, args.threshold,
                   args.footprint, args.preconditioners.split(",") if args.preconditioners else None)
        elif args.which == "block":
            block(gmpm, work, [int(c) for c in (args.cells or "100,200,400").split(",")],
                  [float(k) for k in (args.factors or "10,25,50,100,400").split(",")],
                  args.steps, (args.preconditioners or ",".join(PRECONDITIONERS)).split(","))
        else:
            plate(gmpm, work, [float(k) for k in (args.factors or "25,50,100,400").split(",")],
                  args.steps, (args.preconditioners or ",".join(PRECONDITIONERS)).split(","))


if __name__ == "__main__":
    main()
