#!/usr/bin/env python3
"""Implicit against explicit where the stiffest material sets the explicit
step (issue 13, item 2): benchmarks/stiff_plate.prm, a soft block (E = 10
MPa) under a bonded plate 1000 x stiffer, settling under gravity on a
sticking floor, to t = 0.04 s (about one period of the block's settling
oscillation).

    python3 benchmarks/stiffness_contrast.py [--factors 10,100,400,1000]
        [--reference DIR]

Runs the explicit scheme at alpha = 0.25 (dt_exp of the plate) and the
implicit scheme at theta = 1/2 and theta = 1 at dt = k dt_exp of the plate
for each k of --factors, with the geometric multigrid on the contact-coupled
operator (Preconditioner coupling = contact), and a reference: explicit at
alpha = 0.1 (about 147 000 steps, 10-15 min; --reference DIR reuses the
output directory of such a run). Quantity of interest: the block's
settlement history u(t) = y_c(t) - y_c(0) of its centre of mass (grain 1 of
the per-grain table), interpolated linearly to the reference's times:
error = max_t |u - u_ref| / max_t |u_ref|. Speed: wall time of the time
loop (from gmpm's particle-steps/s) and its ratio to the explicit run at
alpha = 0.25. Builds with scripts/build.sh into $GMPM_BUILD_DIR (default
build/).
"""
import argparse
import os
import sys
import tempfile

import numpy as np

from gmpm_runs import TOP, build_gmpm, grain_table, run as run_gmpm


def settlement(directory):
    """Time and settlement u(t) of the block's centre of mass (grain 1)."""
    table = grain_table(directory)
    block = table["grain"] == 1
    t, y = table["time"][block], table["center_of_mass_y"][block]
    return t, y - y[0]


def run(gmpm, work, name, extra):
    text = open(os.path.join(TOP, "benchmarks", "stiff_plate.prm")).read() + extra
    return run_gmpm(gmpm, work, name, text,
                    "  set Write grain statistics = true\n  set Statistics interval = 1\n")


def explicit(alpha):
    return ("\nsubsection Time integration\n  set Integrator = explicit\n"
            "  set CFL number = %g\nend\n" % alpha)


def implicit(theta, factor):
    return ("\nsubsection Implicit solver\n  set Theta = %g\n"
            "  set Maximum time step factor = %g\n"
            "  set Preconditioner coupling = contact\nend\n" % (theta, factor))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--factors", default="10,100,400,1000")
    parser.add_argument("--reference", default=None,
                        help="output directory of an explicit alpha = 0.1 run of the scene")
    args = parser.parse_args()
    gmpm = build_gmpm()
    with tempfile.TemporaryDirectory() as work:
        runs = [("explicit alpha = 0.25", explicit(0.25))]
        for theta in (0.5, 1.0):
            runs += [("theta = %g, %g dt_exp" % (theta, float(k)), implicit(theta, float(k)))
                     for k in args.factors.split(",")]
        results = []
        for index, (label, extra) in enumerate(runs):
            results.append((label, run(gmpm, work, "run_%d" % index, extra)))
            print("done: %s" % label, file=sys.stderr)
        if args.reference:
            reference = os.path.abspath(args.reference)
        else:
            r = run(gmpm, work, "reference", explicit(0.1))
            if "failed" in r:
                sys.exit("reference failed: " + r["failed"])
            reference = r["directory"]
        t_ref, u_ref = settlement(reference)
        scale = np.max(np.abs(u_ref))
        print("reference (explicit alpha = 0.1): %d rows, max settlement %.4e m at t = %.4g s"
              % (len(t_ref), scale, t_ref[np.argmax(np.abs(u_ref))]))
        print("%-28s %6s %6s %8s %5s %9s %9s %8s" % (
            "run", "steps", "Newton", "GM/N", "halv", "loop [s]", "error", "speed-up"))
        baseline = results[0][1].get("seconds")
        for label, r in results:
            if "failed" in r:
                print("%-28s failed: %s" % (label, r["failed"]))
                continue
            t, u = settlement(r["directory"])
            error = np.max(np.abs(np.interp(t_ref, t, u) - u_ref)) / scale
            newton = r["newton"]
            print("%-28s %6d %6s %8s %5s %9.2f %9.2e %8.2f" % (
                label, r["steps"], newton or "-",
                "%.2f" % (r["linear"] / newton) if newton else "-",
                r["halvings"] if newton else "-", r["seconds"], error,
                baseline / r["seconds"] if baseline else float("nan")))


if __name__ == "__main__":
    main()
