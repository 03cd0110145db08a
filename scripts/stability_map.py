#!/usr/bin/env python3
"""The stability map: which extreme cases of tests/stability_01.py hold.

    python3 scripts/stability_map.py [--gmpm build/gmpm] [--out stability_map.png]

Runs the 2D and 3D stability matrices (tests/stability_01.py, a minute or
two on one core each) and draws one row per case family and one cell per
variant: green, the run held (finite, and the energy bound for the theta
scheme); amber, it stopped with a clear message naming the step or a
parameter; red, a failure. Prints the path of the PNG.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
COLOURS = {"holds": "#4caf50", "stopped": "#ffb300", "FAILED": "#e53935"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--gmpm", default=os.path.join(TOP, "build", "gmpm"))
    parser.add_argument("--out", default=os.path.join(TOP, "output", "stability_map.png"))
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    if not os.access(args.gmpm, os.X_OK):
        sys.exit("stability_map.py: no gmpm executable at %s (build it with "
                 "scripts/build.sh)" % args.gmpm)
    results = {}
    with tempfile.TemporaryDirectory() as work:
        for dim in (2, 3):
            table = os.path.join(work, "%dd.csv" % dim)
            subprocess.run([sys.executable, os.path.join(TOP, "tests", "stability_01.py"),
                            os.path.abspath(args.gmpm), "--dim", str(dim), "--jobs",
                            str(args.jobs), "--csv", table], check=False)
            with open(table) as f:
                results[dim] = list(csv.DictReader(f))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    fig, axes = plt.subplots(1, 2, figsize=(15, 5.5))
    for ax, dim in zip(axes, (2, 3)):
        families = []
        for r in results[dim]:
            if r["family"] not in families:
                families.append(r["family"])
        width = max(sum(r["family"] == f for r in results[dim]) for f in families)
        for row, family in enumerate(families):
            cases = [r for r in results[dim] if r["family"] == family]
            for col, r in enumerate(cases):
                y = len(families) - 1 - row
                ax.add_patch(plt.Rectangle((col, y), 0.95, 0.9,
                                           color=COLOURS.get(r["outcome"], "black")))
                ax.text(col + 0.47, y + 0.45, "%s\n%s" % (r["variant"], r["outcome"]),
                        ha="center", va="center", fontsize=7)
        ax.set_xlim(0, width)
        ax.set_ylim(0, len(families))
        ax.set_yticks([len(families) - 1 - k + 0.45 for k in range(len(families))])
        ax.set_yticklabels(families)
        ax.set_xticks([])
        ax.set_title("%dD" % dim)
    fig.legend(handles=[Patch(color=c, label=k) for k, c in COLOURS.items()],
               loc="lower center", ncol=3)
    fig.suptitle("gmpm stability at the extremes (tests/stability_01.py)")
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=110)
    print(args.out)


if __name__ == "__main__":
    main()
