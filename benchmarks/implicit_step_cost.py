#!/usr/bin/env python3
"""What one implicit step costs in explicit steps of the same grid (issue 12):

    python3 benchmarks/implicit_step_cost.py [--runs 3] [--scene prm/settling_block_implicit.prm]
        [--set 'Implicit solver/Preconditioner rebuild interval=10' ...]

Runs the scene as it is (implicit) and with Integrator = explicit, in turn,
--runs times each, without frames; prints each run's time loop (from the
particle-steps/s gmpm reports), the median per step of each integrator,
their ratio, and the whole-run speed-up of the implicit run. --set overrides
an entry of the scene (SUBSECTION/ENTRY=VALUE) for both integrators. Builds
with scripts/build.sh into $GMPM_BUILD_DIR (default build/).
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
    parser.add_argument("--scene", default="prm/settling_block_implicit.prm")
    parser.add_argument("--set", action="append", default=[],
                        help="SUBSECTION/ENTRY=VALUE, for both integrators")
    args = parser.parse_args()
    gmpm = build_gmpm()
    base = open(os.path.join(TOP, args.scene)).read()
    # Appended entries override the scene's (gmpm_runs.run keeps the last);
    # the Implicit solver subsection does not affect the explicit runs.
    implicit = base + prm_block([parse_setting(s) for s in args.set])
    explicit = implicit + prm_block([parse_setting("Time integration/Integrator=explicit")])
    frames_off = "  set Output interval = 0\n  set Write grid = false\n"
    loops = {"implicit": [], "explicit": []}
    counts = {}
    with tempfile.TemporaryDirectory() as work:
        for k in range(args.runs):
            for name, text in (("implicit", implicit), ("explicit", explicit)):
                r = run(gmpm, work, "%s_%d" % (name, k), text, frames_off)
                if "failed" in r:
                    raise SystemExit("%s run failed: %s" % (name, r["failed"]))
                loops[name].append(r["seconds"])
                counts[name] = r
                print("%s run %d: %d steps, loop %.2f s" % (name, k + 1, r["steps"], r["seconds"]),
                      flush=True)
    i, e = counts["implicit"], counts["explicit"]
    per_step = {name: statistics.median(loops[name]) / counts[name]["steps"] for name in loops}
    print("implicit: %d steps, %d Newton, %d GMRES (%.2f per Newton), %d residual evaluations, "
          "%d preconditioner builds, %d halvings" % (
              i["steps"], i["newton"], i["linear"], i["linear"] / max(i["newton"], 1),
              i["evaluations"], i["builds"], i["halvings"]))
    print("median loop: implicit %.2f s (%.2f ms/step), explicit %.2f s (%.2f ms/step, %d steps)" % (
        statistics.median(loops["implicit"]), 1e3 * per_step["implicit"],
        statistics.median(loops["explicit"]), 1e3 * per_step["explicit"], e["steps"]))
    print("one implicit step = %.2f explicit steps; whole-run speed-up %.2f" % (
        per_step["implicit"] / per_step["explicit"],
        statistics.median(loops["explicit"]) / statistics.median(loops["implicit"])))


if __name__ == "__main__":
    main()
