#!/usr/bin/env python3
"""The speed-accuracy study of a scene: run it over ladders of parameters,
measure cost and error, and plot error against wall time.

    python3 scripts/study.py SCENE.prm [--vary ENTRY=V1,V2,...]...
        [--case "LABEL: ENTRY=V; ENTRY=V"]... [--set ENTRY=V]...
        [--reference "ENTRY=V; ..."] [--qoi QOI]... [--analytic QOI=VALUE]...
        [--baseline LABEL] [--jobs N] [--output DIR]

ENTRY is a parameter's path in the .prm file, its subsections separated by
'/', e.g. "Time integration/CFL number" or "Implicit solver/Maximum time
step factor". The runs are every combination of the --vary ladders (a
ladder of one value is a setting of the ladder runs only), plus one run per
--case; --set applies to every run and to the reference. A ladder whose
values themselves hold commas (a vector: "Geometry/Number of cells") lists
them separated by ';'. Each run gets its own directory DIR/runs/NN-LABEL
(its .prm file, gmpm's log and output) and runs on one core; --jobs runs
(default: the number of cores) run at once.

Measured per run: wall seconds of gmpm's time loop (from its
particle-steps/s) and of the whole process, peak resident memory, steps,
material points, the mean time step, Newton and linear iterations,
residual evaluations and halvings (implicit runs), and the error of each
quantity of interest (QoI):

  energy            max_t |E - E0| / E_s (the relative_energy_change
                    column): an error in itself, no reference needed
  energy_final      |E - E0| / E_s at the end
  energy_numerical  max_t |E - E0 - W + D| / E_s, W the work of the walls,
                    contact corrections, bonds, gravity and drivers, D the
                    friction, plastic and damping dissipation: the energy
                    the scheme itself gains or loses (theta, lumped-mass and
                    leapfrog terms and the unaccounted rest), for scenes
                    with loading or physical dissipation
  momentum          max_t |p(t) - p(0)| / max_t |p(t)|: momentum drift of
                    a scene without external forces
  history:COLUMN    max_t |c(t) - c_ref(t)| / max_t |c_ref| of a statistics
                    column, c_ref interpolated linearly in time
  final:COLUMN      |c_end - c_ref,end| / |c_ref,end|
  mean:COLUMN       |<c> - <c_ref>| / |<c_ref>| of the time average
                    <c> = int c dt / T (trapezoidal over the rows): for
                    waves and contact impulses, where the history's phase
                    dominates history:COLUMN (e.g. the mean piston force)
  COLUMN may name a grain statistics column as grain:N:NAME (grain N from
  1, as in Grains/Grain N; Output/Write grain statistics is switched on).
  histogram_mean    relative error of the mean of the accumulated stress
                    difference histogram (stress_histogram_accumulated)
  histogram_l1      L1 distance sum |f - f_ref| of its area fractions
                    (both switch Output/Write stress diagnostics on)

The reference is the run --reference describes (the --set settings and
these), or else the run with the most particle-steps (the finest run); a
final value, a time average or a histogram mean can be given instead
(--analytic final:COLUMN=VALUE, mean:COLUMN=VALUE, histogram_mean=VALUE).
Errors are relative.

Written to DIR: study.csv (one row per run), for each QoI
front_QOI.png (error against loop wall time, the Pareto front marked) and
convergence_QOI.png (error against the mean time step and against the
resolution h ~ N_points^(-1/dim), each ladder with its observed order),
and, printed at the end, the cheapest run that reaches 1 %, 5 % and 20 %
error of each QoI.
"""
import argparse
import concurrent.futures
import csv
import itertools
import math
import os
import re
import subprocess
import sys
import threading
import time

import numpy as np

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "benchmarks"))
from prm_text import last_settings_only  # noqa: E402

THRESHOLDS = (0.01, 0.05, 0.20)
FLOOR = 1e-16


def parse_setting(text):
    """'A/B/Entry=value' as (('A', 'B', 'Entry'), 'value')."""
    if "=" not in text:
        sys.exit("study.py: '%s' is not ENTRY=VALUE" % text)
    path, value = text.split("=", 1)
    keys = tuple(k.strip() for k in path.split("/"))
    if not all(keys):
        sys.exit("study.py: '%s' has an empty subsection or entry name" % text)
    return keys, value.strip()


def parse_settings(text):
    """'A/B=1; C=2' as a list of settings ('' is none)."""
    return [parse_setting(s) for s in text.split(";") if s.strip()]


def prm_block(settings):
    """The .prm text that sets @p settings."""
    text = ""
    for keys, value in settings:
        for depth, section in enumerate(keys[:-1]):
            text += "  " * depth + "subsection %s\n" % section
        text += "  " * (len(keys) - 1) + "set %s = %s\n" % (keys[-1], value)
        for depth in reversed(range(len(keys) - 1)):
            text += "  " * depth + "end\n"
    return text


def label_of(settings):
    return ", ".join("%s=%s" % (keys[-1], value) for keys, value in settings) or "scene"


def slug(text):
    return re.sub(r"[^A-Za-z0-9.=-]+", "_", text)[:60].strip("_")


class Run:
    def __init__(self, index, label, settings):
        self.index, self.label, self.settings = index, label, settings
        self.result = {}

    def directory(self, output):
        return os.path.join(output, "runs", "%02d-%s" % (self.index, slug(self.label)))


def execute(gmpm, scene_text, run, output, extra_output):
    """Run gmpm on the scene with the run's settings; fill run.result."""
    directory = run.directory(output)
    os.makedirs(directory, exist_ok=True)
    text = scene_text + "\n" + prm_block(run.settings) + (
        "subsection Output\n  set Directory = out\n  set Progress interval = 0\n%send\n"
        % extra_output)
    prm = os.path.join(directory, "run.prm")
    with open(prm, "w") as f:
        f.write(last_settings_only(text))
    log_path = os.path.join(directory, "log")
    start = time.monotonic()
    with open(log_path, "w") as log:
        process = subprocess.Popen([gmpm, prm], cwd=directory, stdout=log,
                                   stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(process.pid, 0)
    process.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - start
    log = open(log_path).read()
    r = {"wall_seconds": wall, "peak_memory_MB": usage.ru_maxrss / 1024.0,
         "directory": os.path.join(directory, "out")}
    if process.returncode != 0:
        lines = log.strip().splitlines()
        r["failed"] = lines[-1] if lines else "exit code %d" % process.returncode
        run.result = r
        return
    finished = re.search(r"Finished: (\d+) steps to t = ([0-9.e+-]+) s; .*; "
                         r"([0-9.e+]+) particle-steps/s", log)
    points = re.search(r"(\d+) material points", log)
    if not finished or not points:
        r["failed"] = "no 'Finished:' line or point count in %s" % log_path
        run.result = r
        return
    steps, end_time, rate = int(finished.group(1)), float(finished.group(2)), \
        float(finished.group(3))
    r.update({"steps": steps, "points": int(points.group(1)), "end_time": end_time,
              "loop_seconds": int(points.group(1)) * steps / rate if rate > 0 else 0.,
              "mean_dt": end_time / steps if steps else 0.,
              "newton": 0, "linear": 0, "evaluations": 0, "halvings": 0})
    totals = re.search(r"Newton iterations (\d+), linear iterations (\d+), .*residual "
                       r"evaluations (\d+), preconditioner builds (\d+), dt halvings (\d+)", log)
    if totals:
        r.update({"newton": int(totals.group(1)), "linear": int(totals.group(2)),
                  "evaluations": int(totals.group(3)), "halvings": int(totals.group(5))})
    run.result = r


def read_csv(path):
    """A gmpm CSV table as a dict of numpy columns by name."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[0] == 0 or data.shape[1] != len(names):
        raise ValueError("%s: no rows, or %d columns for %d names"
                         % (path, data.shape[1], len(names)))
    return {name: data[:, k] for k, name in enumerate(names)}


def column(directory, spec):
    """(time, values) of a statistics column or grain:N:NAME."""
    if spec.startswith("grain:"):
        _, grain, name = spec.split(":", 2)
        table = read_csv(os.path.join(directory, "grain_statistics.csv"))
        rows = table["grain"] == int(grain)
        if not rows.any():
            raise ValueError("no grain %s in grain_statistics.csv" % grain)
        if name not in table:
            raise ValueError("no grain statistics column '%s'" % name)
        return table["time"][rows], table[name][rows]
    table = read_csv(os.path.join(directory, "statistics.csv"))
    if spec not in table:
        raise ValueError("no statistics column '%s'" % spec)
    return table["time"], table[spec]


def histogram(directory):
    """(area fractions, mean) of the accumulated stress histogram."""
    table = read_csv(os.path.join(directory, "stress_histogram_accumulated.csv"))
    summary = {}
    for line in open(os.path.join(directory, "stress_histogram_accumulated_summary.txt")):
        if " = " in line:
            key, value = line.split(" = ", 1)
            summary[key.strip()] = float(value)
    return table["area_fraction"], summary["mean_Pa"]


def time_average(t, c):
    """int c dt / (t_end - t_0), trapezoidal over the rows."""
    if len(t) < 2 or t[-1] <= t[0]:
        raise ValueError("a time average needs rows at two times")
    return float(np.sum(0.5 * (c[1:] + c[:-1]) * np.diff(t)) / (t[-1] - t[0]))


def relative(a, b):
    return abs(a - b) / abs(b) if b != 0 else abs(a - b)


def qoi_error(qoi, directory, reference, analytic):
    """The error of @p qoi in the run at @p directory."""
    if qoi == "energy":
        return np.abs(column(directory, "relative_energy_change")[1]).max()
    if qoi == "energy_final":
        return abs(column(directory, "relative_energy_change")[1][-1])
    if qoi == "energy_numerical":
        s = read_csv(os.path.join(directory, "statistics.csv"))
        E = s["total_energy"]
        W = s["normal_contact_work"] + s["bond_work"] + s["gravity_work"] + \
            s["driven_grain_work"]
        D = s["friction_dissipation"] + s["plastic_dissipation"] + s["damping_dissipation"]
        scale = E[0] if E[0] > 0 else np.abs(E).max()
        return np.abs(E - E[0] - W + D).max() / scale if scale > 0 else 0.
    if qoi == "momentum":
        table = read_csv(os.path.join(directory, "statistics.csv"))
        p = np.array([table[c] for c in ("momentum_x", "momentum_y", "momentum_z")
                      if c in table]).T
        scale = np.linalg.norm(p, axis=1).max()
        return np.linalg.norm(p - p[0], axis=1).max() / scale if scale > 0 else 0.
    if qoi.startswith("history:"):
        t, c = column(directory, qoi[8:])
        t_ref, c_ref = column(reference, qoi[8:])
        scale = np.abs(c_ref).max()
        error = np.abs(c - np.interp(t, t_ref, c_ref)).max()
        return error / scale if scale > 0 else error
    if qoi.startswith("final:"):
        value = column(directory, qoi[6:])[1][-1]
        target = analytic[qoi] if qoi in analytic else column(reference, qoi[6:])[1][-1]
        return relative(value, target)
    if qoi.startswith("mean:"):
        value = time_average(*column(directory, qoi[5:]))
        target = analytic[qoi] if qoi in analytic else time_average(*column(reference, qoi[5:]))
        return relative(value, target)
    if qoi == "histogram_mean":
        mean = histogram(directory)[1]
        return relative(mean, analytic[qoi] if qoi in analytic else histogram(reference)[1])
    if qoi == "histogram_l1":
        f, f_ref = histogram(directory)[0], histogram(reference)[0]
        if len(f) != len(f_ref):
            raise ValueError("histograms with %d and %d bins" % (len(f), len(f_ref)))
        return np.abs(f - f_ref).sum()
    raise ValueError("unknown quantity of interest '%s'" % qoi)


def needs_reference(qoi, analytic):
    return (qoi.startswith("history:") or qoi == "histogram_l1" or
            ((qoi.startswith(("final:", "mean:")) or qoi == "histogram_mean") and
             qoi not in analytic))


def pareto(points):
    """Indices of the (cost, error) pairs that no other pair beats in both."""
    front, best = [], math.inf
    for i in sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1])):
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def observed_order(x, y):
    """Slope of log y against log x (least squares), or None."""
    keep = [(a, b) for a, b in zip(x, y) if a > 0 and b > 0]
    if len(keep) < 2 or len(set(a for a, _ in keep)) < 2:
        return None
    return float(np.polyfit(np.log([a for a, _ in keep]), np.log([b for _, b in keep]), 1)[0])


def plot(output, qoi, runs, ladders, dim):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in runs if qoi in r.result]
    if not ok:
        return []

    def error(r):
        """The error on a log axis: below FLOOR drawn at FLOOR."""
        return max(r.result[qoi], FLOOR)

    name = re.sub(r"[^A-Za-z0-9_]+", "_", qoi)
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    cost = [(max(r.result["loop_seconds"], 1e-3), error(r)) for r in ok]
    ax.loglog([c for c, _ in cost], [e for _, e in cost], "o", color="0.6")
    for (c, e), r in zip(cost, ok):
        ax.annotate(r.label, (c, e), fontsize=6, xytext=(3, 3), textcoords="offset points")
    front = pareto(cost)
    ax.loglog([cost[i][0] for i in front], [cost[i][1] for i in front], "o-", color="C3",
              label="Pareto front")
    ax.set_xlabel("wall time of the time loop [s]")
    ax.set_title("error of %s" % qoi, fontsize=10)
    ax.set_ylabel("error (below %g drawn at %g)" % (FLOOR, FLOOR))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    files = [os.path.join(output, "front_%s.png" % name)]
    fig.savefig(files[0], dpi=120)
    plt.close(fig)

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.5))
    groups = {}
    for r in ok:
        # Runs that differ only in one ladder form one convergence line.
        for k, (keys, _) in enumerate(ladders):
            rest = tuple(v for j, v in enumerate(r.ladder_values) if j != k) \
                if hasattr(r, "ladder_values") else None
            if rest is not None:
                groups.setdefault((keys[-1], rest), []).append(r)
    for (entry, rest), members in groups.items():
        if len(members) < 2:
            continue
        tag = entry + ("" if not rest else " (%s)" % ", ".join(rest))
        for axis, measure in ((left, lambda r: r.result["mean_dt"]),
                              (right, lambda r: r.result["points"] ** (-1.0 / dim))):
            x = [measure(r) for r in members]
            y = [error(r) for r in members]
            if len(set(x)) < 2:
                continue
            order = observed_order(x, y)
            axis.loglog(x, y, "o-", label="%s: order %.2f" % (tag, order)
                        if order is not None else tag)
    for r in ok:
        if not hasattr(r, "ladder_values"):
            left.loglog(r.result["mean_dt"], error(r), "s", color="0.5")
            right.loglog(r.result["points"] ** (-1.0 / dim), error(r), "s", color="0.5")
    left.set_xlabel("mean time step [s]")
    right.set_xlabel("resolution h ~ N_points^(-1/%d)" % dim)
    for axis in (left, right):
        axis.set_ylabel("error of %s" % qoi)
        axis.grid(True, which="both", alpha=0.3)
        if axis.get_legend_handles_labels()[0]:
            axis.legend(fontsize=7)
    fig.tight_layout()
    files.append(os.path.join(output, "convergence_%s.png" % name))
    fig.savefig(files[1], dpi=120)
    plt.close(fig)
    return files


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="\n\n".join(__doc__.split("\n\n")[1:]))
    parser.add_argument("scene", help="the scene's .prm file")
    parser.add_argument("--vary", action="append", default=[], metavar="ENTRY=V1,V2,...")
    parser.add_argument("--case", action="append", default=[], metavar="'LABEL: ENTRY=V; ...'")
    parser.add_argument("--set", action="append", default=[], metavar="ENTRY=V")
    parser.add_argument("--reference", metavar="'ENTRY=V; ...'",
                        help="settings of the reference run (default: the finest run)")
    parser.add_argument("--qoi", action="append", default=[],
                        help="quantity of interest (default: energy); see below")
    parser.add_argument("--analytic", action="append", default=[], metavar="QOI=VALUE")
    parser.add_argument("--baseline", help="label of the run speed-ups are measured against")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--output", default=os.path.join(TOP, "output", "study"))
    parser.add_argument("--gmpm", help="gmpm executable (default: build with scripts/build.sh)")
    args = parser.parse_args()

    if not os.path.isfile(args.scene):
        sys.exit("study.py: no scene file '%s'" % args.scene)
    scene_text = open(args.scene).read()
    dimension = re.search(r"^\s*set\s+Dimension\s*=\s*(\d)", scene_text, re.M)
    dim = int(dimension.group(1)) if dimension else 2
    qois = args.qoi or ["energy"]
    analytic = {}
    for a in args.analytic:
        key, value = a.rsplit("=", 1)
        analytic[key.strip()] = float(value)
    common = [parse_setting(s) for s in args.set]

    ladders = []
    for v in args.vary:
        keys, values = parse_setting(v)
        ladders.append((keys, [x.strip() for x in values.split(";" if ";" in values else ",")]))
    runs = []
    if ladders:
        for combination in itertools.product(*[values for _, values in ladders]):
            settings = [(keys, value) for (keys, _), value in zip(ladders, combination)]
            run = Run(len(runs), label_of([s for s, (_, values) in zip(settings, ladders)
                                           if len(values) > 1]) or label_of(settings),
                      common + settings)
            run.ladder_values = [v for v, (_, values) in zip(combination, ladders)]
            runs.append(run)
    for case in args.case:
        label, _, settings = case.partition(":")
        runs.append(Run(len(runs), label.strip(), common + parse_settings(settings)))
    if not runs:
        runs.append(Run(0, "scene", common))
    reference = None
    if args.reference is not None:
        reference = Run(len(runs), "reference", common + parse_settings(args.reference))
    # Only varied ladders tell convergence lines apart.
    varied = [(k, vals) for k, vals in ladders if len(vals) > 1]
    for run in runs:
        if hasattr(run, "ladder_values"):
            run.ladder_values = [v for v, (_, vals) in zip(run.ladder_values, ladders)
                                 if len(vals) > 1]

    extra_output = ""
    if any("grain:" in q for q in qois):
        extra_output += "  set Write grain statistics = true\n"
    if any(q.startswith("histogram_") for q in qois):
        extra_output += "  set Write stress diagnostics = true\n"
    gmpm = os.path.abspath(args.gmpm) if args.gmpm else None
    if gmpm is not None and not os.access(gmpm, os.X_OK):
        sys.exit("study.py: --gmpm %s is not an executable" % args.gmpm)
    if gmpm is None:
        subprocess.run(["bash", os.path.join(TOP, "scripts", "build.sh")], check=True,
                       stdout=subprocess.DEVNULL)
        gmpm = os.path.join(os.environ.get("GMPM_BUILD_DIR", os.path.join(TOP, "build")), "gmpm")
    args.output = os.path.abspath(args.output)
    os.makedirs(args.output, exist_ok=True)

    everything = runs + ([reference] if reference else [])
    print("study of %s: %d runs%s, %d at once, output in %s"
          % (args.scene, len(runs), " and a reference" if reference else "", args.jobs,
             args.output), flush=True)
    lock, done = threading.Lock(), [0]

    def one(run):
        execute(gmpm, scene_text, run, args.output, extra_output)
        with lock:
            done[0] += 1
            r = run.result
            state = ("FAILED: " + r["failed"]) if "failed" in r else \
                "%d steps, loop %.2f s, %.0f MB" % (r["steps"], r["loop_seconds"],
                                                    r["peak_memory_MB"])
            print("[%d/%d] %s: %s" % (done[0], len(everything), run.label, state), flush=True)

    started = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        list(pool.map(one, everything))

    succeeded = [r for r in everything if "failed" not in r.result]
    if reference is None and succeeded and any(needs_reference(q, analytic) for q in qois):
        reference = max(succeeded, key=lambda r: r.result["points"] * r.result["steps"])
        print("reference: the finest run, %s" % reference.label)
    if reference is not None and "failed" in reference.result and \
            any(needs_reference(q, analytic) for q in qois):
        sys.exit("study.py: the reference run failed: %s" % reference.result["failed"])
    for run in runs:
        if "failed" in run.result:
            continue
        for qoi in qois:
            try:
                run.result[qoi] = qoi_error(qoi, run.result["directory"],
                                            reference.result["directory"] if reference else None,
                                            analytic)
            except (ValueError, OSError, KeyError) as e:
                sys.exit("study.py: %s of run '%s': %s" % (qoi, run.label, e))
    baseline = next((r for r in runs if r.label == args.baseline), None)
    if args.baseline and baseline is None:
        sys.exit("study.py: no run labelled '%s' for --baseline" % args.baseline)

    fields = ["label", "failed", "steps", "points", "mean_dt", "loop_seconds", "wall_seconds",
              "peak_memory_MB", "newton", "linear", "linear_per_newton", "evaluations",
              "halvings"] + qois + (["speed_up"] if baseline else [])
    table = os.path.join(args.output, "study.csv")
    with open(table, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(fields + [keys[-1] for keys, _ in varied])
        for run in everything:
            r = dict(run.result, label=run.label, failed=run.result.get("failed", ""))
            if r.get("newton"):
                r["linear_per_newton"] = r["linear"] / r["newton"]
            if baseline and "loop_seconds" in r and "loop_seconds" in baseline.result:
                r["speed_up"] = baseline.result["loop_seconds"] / r["loop_seconds"]
            writer.writerow([("%.12g" % r[k]) if isinstance(r.get(k), float) else r.get(k, "")
                             for k in fields] + list(getattr(run, "ladder_values", [])))

    widths = [max(11, len(q)) for q in qois]
    print("\n%-40s %6s %9s %8s %6s %8s" % ("run", "steps", "loop [s]", "res.ev", "lin/N",
                                           "MB") + "".join(" %*s" % (w, q) for w, q in
                                                           zip(widths, qois))
          + ("  speed-up" if baseline else ""))
    for run in everything:
        r = run.result
        if "failed" in r:
            print("%-40s FAILED: %s" % (run.label[:40], r["failed"]))
            continue
        line = "%-40s %6d %9.2f %8d %6.2f %8.0f" % (
            run.label[:40], r["steps"], r["loop_seconds"], r["evaluations"],
            r["linear"] / r["newton"] if r["newton"] else 0, r["peak_memory_MB"])
        line += "".join(" %*.3e" % (w, r[q]) if q in r else " %*s" % (w, "(reference)")
                        for w, q in zip(widths, qois))
        if baseline:
            line += "  %8.2f" % (baseline.result["loop_seconds"] / r["loop_seconds"])
        print(line)
    for qoi in qois:
        for threshold in THRESHOLDS:
            within = [r for r in runs if qoi in r.result and r.result[qoi] <= threshold]
            best = min(within, key=lambda r: r.result["loop_seconds"]) if within else None
            print("cheapest run with %s error <= %g %%: %s" % (
                qoi, 100 * threshold,
                "%s (%.2f s)" % (best.label, best.result["loop_seconds"]) if best else "none"))
    files = []
    for qoi in qois:
        files += plot(args.output, qoi, runs, varied, dim)
    print("study took %.0f s; wrote %s%s" % (time.monotonic() - started, table,
                                              "".join(", " + f for f in files)))
    if not succeeded:
        sys.exit("study.py: every run failed")


if __name__ == "__main__":
    main()
