#!/usr/bin/env python3
"""Textbook cases with known answers (issue 11), as convergence studies.

    python3 benchmarks/textbook_cases.py [resting|rebound|rolling ...]

Runs build/gmpm (or $GMPM_BUILD_DIR/gmpm) on scenes written to
output/textbook_cases/ and prints, per case:

resting  an elastic box (0.5 m, E = 1 MPa, nu = 0.3, 20 x 20 cells) released
         on a frictionless floor under gravity for 1 s, explicit with the
         constrained and the transferred stress velocity at alpha = 0.25,
         0.1, 0.04, and implicit theta = 1/2 at 10 dt_exp, and with
         'Wall contact detection = gap' (explicit alpha = 0.25, 0.1 and
         implicit): the largest rise
         and the time mean of the centre of mass in units of the static sag
         d = rho g H^2 / (3 E') (exact: rise 0, mean -1);
rebound  the rebounding grain of Section 8.3 to one wall impact (0.6 us):
         max |E - E0| / E0 for both stress velocities, and the constrained
         one with wall gap detection, at alpha = 0.25, 0.1, 0.04;
rolling  a disk (R = 0.2 m) on a frictional incline (tan = 0.5, mu = 0.8),
         implicit, 8, 16 and 32 cells across the radius, wall contact
         detection 'shared node' and 'gap': a / (2/3 g sin) (exact 1), the
         rolling ratio -omega R / v (exact 1) and the largest rise of the
         centre in cells (exact 0).
"""
import math
import os
import subprocess
import sys

import numpy as np

from prm_text import last_settings_only

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GMPM = os.path.join(os.environ.get("GMPM_BUILD_DIR", os.path.join(TOP, "build")), "gmpm")
OUT = os.path.join(TOP, "output", "textbook_cases")

MATERIAL = """
subsection Materials
  subsection Material 1
    set Name = m
    set Density = {rho}
    set Elastic constants = Young and Poisson
    set Young's modulus = {E}
    set Poisson's ratio = 0.3
  end
end
"""


def run(name, text):
    os.makedirs(OUT, exist_ok=True)
    prm = os.path.join(OUT, name + ".prm")
    with open(prm, "w") as f:
        f.write(last_settings_only(
            text + "\nsubsection Output\n  set Directory = %s\n"
            "  set Write grain statistics = true\n  set Progress interval = 0\nend\n"
            % os.path.join(OUT, name)))
    subprocess.run([GMPM, prm], check=True, stdout=subprocess.DEVNULL)
    return np.loadtxt(os.path.join(OUT, name, "grain_statistics.csv"), delimiter=",",
                      skiprows=1, ndmin=2)


def resting():
    g, rho, E, nu, H = 9.81, 1000., 1e6, 0.3, 0.5
    d = rho * g * H * H / (3 * E / (1 - nu * nu))
    print("resting box: rise / d, mean / d (exact 0, -1)")
    for integrator, velocity, alpha, detection in (
            [("explicit", v, a, "shared node") for v in ("constrained", "transferred")
             for a in (0.25, 0.1, 0.04)] + [("implicit", "constrained", 0.25, "shared node")]
            + [("explicit", "constrained", a, "gap") for a in (0.25, 0.1)]
            + [("implicit", "constrained", 0.25, "gap")]):
        text = """
subsection Geometry
  set Upper corner = 1.0, 0.75
  set Number of cells = 40, 30
end""" + MATERIAL.format(rho=rho, E=E) + """
subsection Grains
  set Points per cell = 2
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.25, 0
    set Upper corner = 0.75, 0.5
    set Material = m
  end
end
subsection Time integration
  set Integrator = %s
  set Explicit stress velocity = %s
  set CFL number = %g
  set End time = 1
  set Gravity = 0, -9.81
end
subsection Implicit solver
  set Characteristic velocity = 0.01
  set Maximum time step factor = 10
  set Maximum Newton iterations = 10
  set Maximum linear iterations = 10
end
subsection Boundary
  set Wall contact detection = %s
end
""" % (integrator, velocity, alpha, detection)
        s = run("resting_%s_%s_%g_%s" % (integrator, velocity, alpha, detection.replace(" ", "_")),
                text)
        t, y = s[:, 1], (s[:, 5] - s[0, 5]) / d
        mean = np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)) / t[-1]
        print("  %-8s %-11s alpha %-5g %-11s rise %8.3f  mean %8.3f"
              % (integrator, velocity, alpha, detection, y.max(), mean), flush=True)


def rebound():
    print("rebounding grain, one impact: max |E - E0| / E0")
    for velocity, detection in (("constrained", "shared node"), ("transferred", "shared node"),
                                ("constrained", "gap")):
        for alpha in (0.25, 0.1, 0.04):
            text = """
subsection Geometry
  set Upper corner = 1.38006e-4, 1.38006e-4
  set Number of cells = 17, 17
end
subsection Materials
  subsection Material 1
    set Name = HMX
    set Density = 1900
    set Bulk modulus = 11.36e9
    set Shear modulus = 7.48e9
  end
end
subsection Grains
  subsection Grain 1
    set Center = 6.0885e-5, 6.9003e-5
    set Radius = 3.6531e-5
    set Material = HMX
    set Velocity = -100, 0
  end
end
subsection Time integration
  set End time = 6e-7
  set CFL number = %g
  set Explicit stress velocity = %s
end
subsection Boundary
  set Wall contact detection = %s
end
""" % (alpha, velocity, detection)
            name = "rebound_%s_%g_%s" % (velocity, alpha, detection.replace(" ", "_"))
            run(name, text)
            st = np.loadtxt(os.path.join(OUT, name, "statistics.csv"), delimiter=",",
                            skiprows=1, ndmin=2)
            E = st[:, 6]
            print("  %-11s %-11s alpha %-5g %.3f"
                  % (velocity, detection, alpha, np.abs(E - E[0]).max() / E[0]), flush=True)


def rolling():
    g, tan_alpha, R = 9.81, 0.5, 0.2
    sa = math.sin(math.atan(tan_alpha))
    print("rolling disk, implicit: a / (2/3 g sin), -omega R / v, rise / dx (exact 1, 1, 0)")
    for detection in ("shared node", "gap"):
        for n in (8, 16, 32):
            text = """
subsection Geometry
  set Upper corner = 1.5, 0.5
  set Number of cells = %d, %d
end""" % (15 * n // 2, 5 * n // 2) + MATERIAL.format(rho=1000, E=1e6) + """
subsection Grains
  subsection Grain 1
    set Center = 0.3, 0.2
    set Radius = 0.2
    set Material = m
  end
end
subsection Time integration
  set Integrator = implicit
  set End time = 0.4
  set Gravity = %g, %g
end
subsection Implicit solver
  set Characteristic velocity = 0.1
  set Maximum time step factor = 10
  set Maximum Newton iterations = 10
  set Maximum linear iterations = 10
end
subsection Boundary
  set Wall friction coefficient = 0.8
  set Wall contact detection = %s
end
""" % (g * sa, -g * math.cos(math.atan(tan_alpha)), detection)
            s = run("rolling_%s_%d" % (detection.replace(" ", "_"), n), text)
            t = s[:, 1]
            a = 2 * (s[-1, 4] - s[0, 4]) / t[-1] ** 2
            rolling = -s[-1, 10] * R / s[-1, 6]
            rise = (s[:, 5] - s[0, 5]).max() / (R / n)
            print("  %-11s %2d cells/R  %.3f  %.3f  %.2f"
                  % (detection, n, a / (2. / 3 * g * sa), rolling, rise), flush=True)


if __name__ == "__main__":
    cases = sys.argv[1:] or ["resting", "rebound", "rolling"]
    for case in cases:
        {"resting": resting, "rebound": rebound, "rolling": rolling}[case]()
