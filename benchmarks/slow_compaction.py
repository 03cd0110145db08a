#!/usr/bin/env python3
"""Implicit against explicit under slow loading (issue 13, item 1):
prm/slow_compaction.prm (scene 'column'), the five-disk column of Section
8.4 compressed by its piston at 0.1 m/s (a cosine ramp over 0.2 ms), to
0.5 ms (0.08 % axial strain, 21 wave crossings), or
prm/slow_compaction_granular.prm ('granular'), 36 deposited disks, to
0.2 ms (0.25 % strain, 54 crossings). --set 'Grains/Grain 6/Prescribed
velocity=0; -0.1*min(t/1e-5, 1)' gives the column issue 13's linear ramp
over 10 us, which sets off the column's lowest mode. --end-time 5.005e-3
(column) or 7.97e-4 (granular) gives issue 13's 1 % strain, where both
schemes now become unstable at the contacts (see the scenes' headers).

    python3 benchmarks/slow_compaction.py [column|granular]
        [--alphas 0.25] [--factors 10,100,1000] [--thetas 0.5,1] [--end-time T]
        [--bins 20]
        [--reference DIR] [--jobs 2] [--set 'Geometry/Shape functions=uGIMP' ...]
        [--forces]

Runs the explicit scheme at each alpha of --alphas and the implicit scheme
(the scene's solver settings) at theta in --thetas and dt = k dt_exp for
each k of --factors, and a reference: explicit at alpha = 0.1 (column:
34 000 steps, 3 min on one core; --reference DIR reuses the output
directory of such a run).
--jobs runs that many at a time. --set overrides an entry of the scene in
every run (subsection path/entry=value). Quantities of interest, from the
per-grain table: the piston force history F(t) (grain 6, contact_force_y), as its
mean over each of --bins equal intervals of [0, T] (from the accumulated
impulse, so that runs with different steps compare), error = max over the
intervals |F - F_ref| / max |F_ref|; and the final mean pressure
-(sigma_xx + sigma_yy) / 2 of every disk, error = max over the disks
|p - p_ref| / max |p_ref|. Speed: wall time of the time loop (from gmpm's
particle-steps/s) and its ratio to the first explicit run (alpha = 0.25 by
default).
Builds with scripts/build.sh into $GMPM_BUILD_DIR (default build/).
"""
import argparse
import concurrent.futures
import os
import sys
import tempfile

import numpy as np

from gmpm_runs import TOP, build_gmpm, grain_table, run as run_gmpm

sys.path.insert(0, os.path.join(TOP, "scripts"))
from study import parse_setting, prm_block  # noqa: E402

# Scene file and the number of its piston grain.
SCENES = {"column": ("slow_compaction.prm", 6),
          "granular": ("slow_compaction_granular.prm", 1)}


def interval_means(time, value, edges):
    """Means over the intervals between @p edges of a quantity that is
    @p value[r] (a mean since row r - 1) between time[r - 1] and time[r]."""
    accumulated = np.concatenate([[0.], np.cumsum(value[1:] * np.diff(time))])
    return np.diff(np.interp(edges, time, accumulated)) / np.diff(edges)


def quantities(directory, edges, piston_grain):
    """Piston force per interval and final mean pressure of every disk."""
    table = grain_table(directory)
    piston = table["grain"] == piston_grain
    force = interval_means(table["time"][piston], table["contact_force_y"][piston], edges)
    last = table["step"] == table["step"].max()
    disks = last & (table["grain"] != piston_grain)
    pressure = -(table["mean_stress_xx"][disks] + table["mean_stress_yy"][disks]) / 2
    return force, pressure


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene", nargs="?", default="column", choices=sorted(SCENES))
    parser.add_argument("--alphas", default="0.25",
                        help="CFL numbers of the explicit runs; the speed-up is "
                        "against the first")
    parser.add_argument("--factors", default="10,100,1000")
    parser.add_argument("--thetas", default="0.5,1")
    parser.add_argument("--end-time", type=float, default=None,
                        help="end time (s); default the scene's")
    parser.add_argument("--bins", type=int, default=20)
    parser.add_argument("--reference", default=None,
                        help="output directory of an explicit alpha = 0.1 run of the scene")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--set", action="append", default=[],
                        help="override an entry in every run: 'path/entry=value'")
    parser.add_argument("--forces", action="store_true",
                        help="also print every run's piston force per interval")
    args = parser.parse_args()
    gmpm = build_gmpm()
    scene_file, piston_grain = SCENES[args.scene]
    scene = open(os.path.join(TOP, "prm", scene_file)).read()
    if args.end_time:
        scene += "\nsubsection Time integration\n  set End time = %g\nend\n" % args.end_time
    scene += prm_block([parse_setting(s) for s in args.set])
    output = "  set Output interval = 0\n  set Statistics interval = 1\n"

    def explicit(alpha):
        return scene + ("\nsubsection Time integration\n  set Integrator = explicit\n"
                        "  set CFL number = %g\nend\n" % alpha)

    def implicit(theta, factor):
        return scene + ("\nsubsection Implicit solver\n  set Theta = %g\n"
                        "  set Maximum time step factor = %g\nend\n" % (theta, factor))

    runs = [("explicit alpha = %g" % float(a), explicit(float(a)))
            for a in args.alphas.split(",")]
    for theta in [float(t) for t in args.thetas.split(",")]:
        runs += [("theta = %g, %g dt_exp" % (theta, float(k)), implicit(theta, float(k)))
                 for k in args.factors.split(",")]
    if not args.reference:
        runs.append(("reference", explicit(0.1)))
    with tempfile.TemporaryDirectory() as work:
        # The packing file of the granular scene is found from the top
        # directory.
        os.symlink(os.path.join(TOP, "prm"), os.path.join(work, "prm"))
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            futures = [pool.submit(run_gmpm, gmpm, work, "run_%d" % i, text, output)
                       for i, (_, text) in enumerate(runs)]
            results = []
            for (label, _), future in zip(runs, futures):
                results.append((label, future.result()))
                print("done: %s" % label, file=sys.stderr)
        if args.reference:
            reference = os.path.abspath(args.reference)
        else:
            label, r = results.pop()
            if "failed" in r:
                sys.exit("reference failed: " + r["failed"])
            reference = r["directory"]
        end = grain_table(reference)["time"].max()
        edges = np.linspace(0, end, args.bins + 1)
        f_ref, p_ref = quantities(reference, edges, piston_grain)
        print("reference (explicit alpha = 0.1) to t = %.4g s: piston force per interval "
              "of %.3g s (N/m):" % (end, end / args.bins))
        print("  " + " ".join("%.0f" % f for f in f_ref))
        print("  final mean pressure of the disks (MPa): "
              + " ".join("%.2f" % (p / 1e6) for p in p_ref))
        print("%-26s %6s %6s %6s %5s %9s %10s %10s %8s" % (
            "run", "steps", "Newton", "GM/N", "halv", "loop [s]", "F error", "p error",
            "speed-up"))
        baseline = results[0][1].get("seconds")
        for label, r in results:
            if "failed" in r:
                print("%-26s failed: %s" % (label, r["failed"]))
                continue
            f, p = quantities(r["directory"], edges, piston_grain)
            newton = r["newton"]
            print("%-26s %6d %6s %6s %5s %9.1f %10.2e %10.2e %8.2f" % (
                label, r["steps"], newton or "-",
                "%.1f" % (r["linear"] / newton) if newton else "-",
                r["halvings"] if newton else "-", r["seconds"],
                np.max(np.abs(f - f_ref)) / np.max(np.abs(f_ref)),
                np.max(np.abs(p - p_ref)) / np.max(np.abs(p_ref)),
                baseline / r["seconds"] if baseline else float("nan")))
            if args.forces:
                print("  " + " ".join("%.0f" % x for x in f))


if __name__ == "__main__":
    main()
