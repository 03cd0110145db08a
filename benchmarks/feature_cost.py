"""What the features a scene does not use cost it (issue 16, item 4).

Each scene below leaves some features of gmpm unused: contact with a single
grain, bonds between grains that are not bonded, wall contact where no
grain reaches a wall, plastic state of elastic grains, stress diagnostics,
particle and grid output, periodic sides, the implicit solver in an explicit
run, checkpoints. The scene is run under `perf record` (DWARF call graphs)
and every sample of the time loop (Simulator::advance) is attributed to each
feature whose code is on its call stack. The share of the time loop is the
cost of the unused feature per particle-step; the goal is < 2 %.

  /usr/bin/python3 benchmarks/feature_cost.py [--frequency HZ] [--scene NAME]

Needs perf (Debian package linux-perf, installed by the script if missing).
The statistical error of a share p from n samples is sqrt(p (1 - p) / n),
printed with each row; a feature with no sample costs less than 3 / n (95 %).
Code that is inlined into the shared loops (the contact fields in the
particle-to-grid sum, the zeroing of their vectors) is not seen by the
symbols; the contact vectors are allocated only where contact or gap walls
need them.
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

from gmpm_runs import TOP, build_gmpm

# The code of each feature, by the symbols on the call stack.
FEATURES = [
    ("grain contact", r"GrainContact<|contact_fields|coulomb|ContactDecisions"),
    ("bonds", r"[Bb]ond"),
    ("walls", r"Walls<"),
    ("plastic state", r"VonMises|equivalent_plastic_strain"),
    ("stress diagnostics", r"stress_histogram|StressHistogram|point_stress"),
    ("particle output", r"ParticleFrame|FrameSeries"),
    ("grid output", r"GridFrame|write_grid_frame|sum_grains"),
    ("periodic sides", r"PeriodicNodes|periodic"),
    ("implicit solver", r"ThetaResidual|ImplicitTheta|NewtonKrylov|ProbedJacobian|"
                        r"Multigrid|NOX::|Belos|Epetra"),
    ("checkpoints", r"[Cc]heckpoint"),
]
TIME_LOOP = re.compile(r"Simulator<\d>::advance")

ELASTIC = """
subsection Materials
  subsection Material 1
    set Name              = elastic
    set Density           = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus   = 10e6
    set Poisson's ratio   = 0.3
  end
end
"""
OPEN_SIDES = """
subsection Boundary
  set Bottom = open
  set Top    = open
  set Left   = open
  set Right  = open
%s
end
"""


def statistics_only(stress_diagnostics=False):
    """Output: a statistics row every step, no frames."""
    return """
subsection Output
  set Output interval          = 0
  set Write grid               = false
  set Statistics interval      = 1
  set Progress interval        = 0
  set Write stress diagnostics = %s
end
""" % ("true" if stress_diagnostics else "false")


def disk(number, centre, velocity, radius=0.25):
    return """
  subsection Grain %d
    set Shape    = disk
    set Center   = %s
    set Radius   = %g
    set Material = elastic
    set Velocity = %s
  end""" % (number, centre, radius, velocity)


def single_grain_2d(stress_diagnostics):
    return ("set Dimension = 2\nsubsection Geometry\n  set Lower corner = 0, 0\n"
            "  set Upper corner = 1.2, 1.2\n  set Number of cells = 120, 120\nend\n"
            + ELASTIC + "subsection Grains\n  set Number of grains = 1\n"
            "  set Points per cell = 2\n" + disk(1, "0.6, 0.6", "1, 0.5", 0.4) + "\nend\n"
            + OPEN_SIDES % "" + statistics_only(stress_diagnostics)
            + "subsection Time integration\n  set End time = 0.04\nend\n")


# name: (what it leaves unused, scene text). Grids of 120^2 and 32^3 cells.
SCENES = {
    "single grain 2D": ("one elastic disk in free flight, open sides",
                        single_grain_2d(False)),
    # What the stress diagnostics cost where a scene asks for them.
    "single grain 2D, stress diagnostics on": (
        "as single grain 2D with Output/Write stress diagnostics = true",
        single_grain_2d(True)),
    "two grains apart 2D": (
        "two elastic disks that never touch, no bonds, walls no grain reaches",
        "set Dimension = 2\nsubsection Geometry\n  set Lower corner = 0, 0\n"
        "  set Upper corner = 1.2, 1.2\n  set Number of cells = 120, 120\nend\n"
        + ELASTIC + "subsection Grains\n  set Number of grains = 2\n  set Points per cell = 2\n"
        + disk(1, "0.3, 0.6", "0, 0.5") + disk(2, "0.9, 0.6", "0, -0.5") + "\nend\n"
        + statistics_only()
        + "subsection Time integration\n  set End time = 0.04\nend\n"),
    "single grain 3D": (
        "one elastic ball in free flight, open sides",
        "set Dimension = 3\nsubsection Geometry\n  set Lower corner = 0, 0, 0\n"
        "  set Upper corner = 1.2, 1.2, 1.2\n  set Number of cells = 32, 32, 32\nend\n"
        + ELASTIC + "subsection Grains\n  set Number of grains = 1\n  set Points per cell = 2\n"
        + disk(1, "0.6, 0.6, 0.6", "1, 0.5, 0", 0.4) + "\nend\n"
        + (OPEN_SIDES % "  set Front = open\n  set Back = open") + statistics_only()
        + "subsection Time integration\n  set End time = 0.2\nend\n"),
}


def ensure_perf():
    if subprocess.run(["sh", "-c", "command -v perf"], capture_output=True).returncode != 0:
        subprocess.run(["bash", os.path.join(TOP, "scripts", "install_dependencies.sh"),
                        "linux-perf"], check=True)


def samples(script_output):
    """The call stacks (lists of symbol lines) of perf script's output."""
    stack = []
    for line in script_output.splitlines():
        if not line.strip():
            if stack:
                yield stack
            stack = []
        else:
            stack.append(line)
    if stack:
        yield stack


def measure(gmpm, work, name, text, frequency):
    path = os.path.join(work, re.sub(r"\W+", "_", name) + ".prm")
    open(path, "w").write(text)
    data = path + ".perf"
    run = subprocess.run(["perf", "record", "-q", "-o", data, "-F", str(frequency),
                          "--call-graph", "dwarf,32768", "--", gmpm, path],
                         cwd=work, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("%s failed:\n%s" % (name, (run.stdout + run.stderr)[-2000:]))
    points = int(re.search(r"(\d+) material points", run.stdout).group(1))
    steps = int(re.search(r"Finished: (\d+) steps", run.stdout).group(1))
    script = subprocess.run(["perf", "script", "-i", data, "-F", "ip,sym", "--no-inline"],
                            cwd=work, capture_output=True, text=True, check=True).stdout
    os.remove(data)
    loop = 0
    hits = [0] * len(FEATURES)
    patterns = [re.compile(p) for _, p in FEATURES]
    for stack in samples(script):
        text = "\n".join(stack)
        if not TIME_LOOP.search(text):
            continue
        loop += 1
        for i, p in enumerate(patterns):
            if p.search(text):
                hits[i] += 1
    if loop == 0:
        sys.exit("%s: no sample in Simulator::advance (perf without call graphs?)" % name)
    return points, steps, loop, hits


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frequency", type=int, default=999, help="perf samples per second")
    parser.add_argument("--scene", action="append", choices=list(SCENES),
                        help="only this scene (repeatable)")
    args = parser.parse_args()
    ensure_perf()
    gmpm = build_gmpm()
    with tempfile.TemporaryDirectory() as work:
        for name in args.scene or SCENES:
            unused, text = SCENES[name]
            points, steps, loop, hits = measure(gmpm, work, name, text, args.frequency)
            print("\n%s (%s): %d points, %d steps, %d samples in the time loop"
                  % (name, unused, points, steps, loop), flush=True)
            print("  %-20s %8s  %s" % ("feature", "share", "error"))
            for (feature, _), n in zip(FEATURES, hits):
                p = n / loop
                if n == 0:
                    # No sample: below 3 / n at 95 % confidence.
                    print("  %-20s %7.2f%%  < %.2f%%" % (feature, 0, 300 / loop))
                else:
                    print("  %-20s %7.2f%%  +- %.2f%%"
                          % (feature, 100 * p, 100 * math.sqrt(p * (1 - p) / loop)))


if __name__ == "__main__":
    main()
