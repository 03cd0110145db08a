#!/usr/bin/env python3
"""The study driver (scripts/study.py) on an analytic case.

A 0.2 m x 0.2 m elastic box (rho = 1000 kg/m^3, M = 40 kg/m) launched at
v = (2, 0) m/s under gravity g = (0, -10) m/s^2 in open space, explicit,
to T = 0.01 s. Its momentum is exact in the scheme: p_x = M v_x = 80,
p_y(t) = M g t, p_y(T) = -4 kg/s. The study runs a CFL ladder 0.25, 0.5,
a case with g = -11 m/s^2 and a reference at CFL 0.1 and must report:

- three runs and the reference in study.csv, with the step counts of the
  ladder in the ratio of the CFL numbers (within the end-time clip);
- final:momentum_y against the analytic -4 and final:momentum_x against
  80: errors below 1e-14 (round-off of 30 steps; measured 2e-16);
- history:momentum_y against the reference run: below 1e-14 (p_y is
  linear in t, so the interpolated reference is exact; the statistics
  are written with 16 digits; measured 1e-15);
- mean:momentum_y against the analytic time average M g T / 2 = -2: below
  1e-14 (the trapezoidal rule is exact for the linear p_y);
- for the case g = -11: p_y(T) = -4.4, so the final, history and mean
  errors are 0.4 / 4 = 0.1 (to 1e-13);
- energy_numerical: the explicit scheme loses M g^2 T dt / 2 against the
  work of gravity (the points move with v^1; tests/explicit_ledger_01), so
  with E0 = M |v|^2 / 2 = 80 J/m the error is g^2 T dt / |v|^2 = 0.25 dt
  (1/s): dt = T / steps within the end-time clip, to 3 %;
- the wall time, peak memory (> 10 MB: gmpm with deal.II loaded) and
  mean dt = T / steps of each run;
- the front and convergence PNGs.

    python3 tests/study_01.py GMPM
"""
import csv
import os
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

SCENE = """set Dimension = 2
subsection Geometry
  set Lower corner    = 0, 0
  set Upper corner    = 1, 1
  set Number of cells = 20, 20
end
subsection Materials
  subsection Material 1
    set Name              = box
    set Density           = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus   = 1e6
    set Poisson's ratio   = 0.3
  end
end
subsection Grains
  set Number of grains = 1
  set Points per cell  = 2
  subsection Grain 1
    set Shape        = box
    set Lower corner = 0.4, 0.4
    set Upper corner = 0.6, 0.6
    set Material     = box
    set Velocity     = 2, 0
  end
end
subsection Time integration
  set End time          = 0.01
  set Time step control = CFL
  set CFL number        = 0.25
  set Gravity           = 0, -10
end
subsection Output
  set Output interval      = 0
  set Statistics interval  = 1
  set Statistics precision = 16
end
"""


def main():
    gmpm = sys.argv[1]
    failures = []

    def check(label, condition):
        print("%s: %s" % (label, "yes" if condition else "NO"))
        if not condition:
            failures.append(label)

    with tempfile.TemporaryDirectory() as work:
        scene = os.path.join(work, "box.prm")
        open(scene, "w").write(SCENE)
        out = os.path.join(work, "study")
        result = subprocess.run(
            [sys.executable, os.path.join(TOP, "scripts", "study.py"), scene, "--gmpm", gmpm,
             "--vary", "Time integration/CFL number=0.25,0.5",
             "--case", "g=11: Time integration/Gravity=0, -11",
             "--reference", "Time integration/CFL number=0.1",
             "--qoi", "final:momentum_y", "--qoi", "final:momentum_x",
             "--qoi", "history:momentum_y", "--qoi", "energy_numerical",
             "--qoi", "mean:momentum_y",
             "--analytic", "final:momentum_y=-4", "--analytic", "final:momentum_x=80",
             "--analytic", "mean:momentum_y=-2",
             "--jobs", "2", "--output", out], capture_output=True, text=True)
        print(result.stdout)
        if result.returncode != 0:
            print(result.stderr)
        check("study.py exits with 0", result.returncode == 0)
        table = os.path.join(out, "study.csv")
        rows = list(csv.DictReader(open(table))) if os.path.exists(table) else []
        check("four rows (three runs, the reference)", len(rows) == 4)
        runs = {r["label"]: r for r in rows}
        check("labels CFL number=0.25, CFL number=0.5, g=11, reference",
              sorted(runs) == ["CFL number=0.25", "CFL number=0.5", "g=11", "reference"])
        if len(rows) == 4 and "g=11" in runs:
            g11 = runs["g=11"]
            errors = (float(g11["final:momentum_y"]), float(g11["history:momentum_y"]),
                      float(g11["mean:momentum_y"]))
            print("g=11: final, history and mean errors of p_y %.15f %.15f %.15f" % errors)
            check("g=11: errors 0.1", max(abs(e - 0.1) for e in errors) < 1e-13)
            fine, coarse = runs["CFL number=0.25"], runs["CFL number=0.5"]
            steps = (int(fine["steps"]), int(coarse["steps"]))
            print("steps at CFL 0.25, 0.5: %d, %d" % steps)
            check("steps in the ratio 2 within one", abs(steps[0] - 2 * steps[1]) <= 2)
            for r in (fine, coarse):
                errors = [float(r[q]) for q in
                          ("final:momentum_y", "final:momentum_x", "history:momentum_y",
                           "mean:momentum_y")]
                print("%s: errors %s" % (r["label"], " ".join("%.1e" % e for e in errors)))
                check("%s: momentum errors below 1e-14" % r["label"], max(errors) < 1e-14)
                numerical, expected = float(r["energy_numerical"]), 0.25 * float(r["mean_dt"])
                print("%s: energy_numerical %.4e, g^2 T dt / |v|^2 = %.4e"
                      % (r["label"], numerical, expected))
                check("%s: energy_numerical = g^2 T dt / |v|^2 to 3 %%" % r["label"],
                      abs(numerical / expected - 1) < 0.03)
                check("%s: mean dt = T / steps" % r["label"],
                      abs(float(r["mean_dt"]) * int(r["steps"]) - 0.01) < 1e-13)
                check("%s: wall time and memory measured" % r["label"],
                      float(r["loop_seconds"]) > 0 and float(r["wall_seconds"]) >=
                      float(r["loop_seconds"]) and float(r["peak_memory_MB"]) > 10)
        for name in ("front_final_momentum_y.png", "convergence_final_momentum_y.png"):
            check(name + " written", os.path.getsize(os.path.join(out, name)) > 1000
                  if os.path.exists(os.path.join(out, name)) else False)
    if failures:
        sys.exit("failed: " + "; ".join(failures))


if __name__ == "__main__":
    main()
