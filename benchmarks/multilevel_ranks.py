#!/usr/bin/env python3
"""The paper's multilevel V-cycle on one and two MPI ranks: wall time of
the settling block (prm/settling_block_implicit.prm) with 'Preconditioner =
multilevel' and the matrix-free Krylov operator, and the solver counts,
which must not depend on the number of ranks.

usage: multilevel_ranks.py [--runs N] [--levels L] [--gmpm PATH]
                           [--vs OTHER_GMPM] [--set SUBSECTION/ENTRY=VALUE]

Without --gmpm, gmpm is built with scripts/build.sh. With --vs, the runs of
the two executables alternate (A B A B ...) and the table gives both. The
loop time is that of gmpm's particle-steps/s (the time loop alone).
"""
import argparse
import os
import statistics
import sys
import tempfile

from gmpm_runs import TOP, build_gmpm, run

sys.path.insert(0, os.path.join(TOP, "scripts"))
from study import parse_setting, prm_block  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--levels", type=int, default=5)
    parser.add_argument("--gmpm", default=None)
    parser.add_argument("--vs", default=None, help="a second gmpm executable")
    parser.add_argument("--scene", default="prm/settling_block_implicit.prm")
    parser.add_argument("--set", action="append", default=[])
    args = parser.parse_args()
    # The runs start in a temporary directory: absolute paths.
    executables = {"A": os.path.abspath(args.gmpm) if args.gmpm else build_gmpm()}
    if args.vs:
        executables["B"] = os.path.abspath(args.vs)
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    settings = ["Implicit solver/Preconditioner=multilevel",
                "Implicit solver/Multigrid levels=%d" % args.levels,
                "Implicit solver/Krylov operator=matrix-free"] + args.set
    text = (open(os.path.join(TOP, args.scene)).read()
            + prm_block([parse_setting(s) for s in settings]))
    frames_off = "  set Output interval = 0\n  set Write grid = false\n"
    loops, counts = {}, {}
    with tempfile.TemporaryDirectory() as work:
        for k in range(args.runs):
            for ranks in (1, 2):
                for label, gmpm in executables.items():
                    r = run(gmpm, work, "%s_%d_%d" % (label, ranks, k), text, frames_off, ranks)
                    if "failed" in r:
                        raise SystemExit("%s on %d ranks failed: %s" % (gmpm, ranks, r["failed"]))
                    loops.setdefault((label, ranks), []).append(r["seconds"])
                    counts[(label, ranks)] = r
                    print("%s, %d rank(s), run %d: loop %.2f s" % (label, ranks, k + 1,
                                                                   r["seconds"]), flush=True)
    for label, gmpm in executables.items():
        print("%s = %s" % (label, gmpm))
    print("| gmpm | ranks | steps | Newton | GMRES | GMRES/Newton | evaluations | builds "
          "| median loop [s] | runs [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (label, ranks), times in sorted(loops.items()):
        c = counts[(label, ranks)]
        print("| %s | %d | %d | %d | %d | %.2f | %d | %d | %.2f | %s |" % (
            label, ranks, c["steps"], c["newton"], c["linear"], c["linear"] / max(c["newton"], 1),
            c["evaluations"], c["builds"], statistics.median(times),
            " ".join("%.2f" % t for t in times)))
    for label in executables:
        one, two = statistics.median(loops[(label, 1)]), statistics.median(loops[(label, 2)])
        print("%s: 2 ranks / 1 rank loop time %.2f" % (label, two / one))


if __name__ == "__main__":
    main()
