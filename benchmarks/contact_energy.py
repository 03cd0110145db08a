#!/usr/bin/env python3
"""Energy lost in a glancing elastic collision (issue 11, item 4).

    python3 benchmarks/contact_energy.py [--shape-functions linear,uGIMP]
        [--volume-weighting-times 0.25] [cells ...]

Two elastic disks (E = 100 kPa, nu = 0.3, rho = 1000 kg/m^3, so c_P is
about 12 m/s) of radii 0.15 m and 0.1 m approach at 1 m/s with an offset
of 0.1 m between their paths (a glancing, frictionless collision) in a
1 m x 1 m box of N x N cells (default N = 40, 80, 160). A collision of
elastic bodies this slow (Mach 0.08) should keep nearly all of its
energy. For every combination of the integrator (explicit alpha = 0.25,
implicit theta = 1/2 at 10 dt_exp), 'Contact/Volume weighting' and
'Contact/Contact detection' (shared node: the paper; gap: contact only
where the grains' material is less than a cell apart) it prints the total
energy after the disks have separated, relative to the start (the last
row with no contact node and no wall node, before any wall contact),
with the ledger's split of the loss: normal contact work, lumped mass,
theta and leapfrog terms (relative to E0), and the wall time; for each of
--shape-functions ('Geometry/Shape functions', default linear) and, with
volume weighting, each of --volume-weighting-times ('Contact/Volume
weighting time', default 0).

Runs build/gmpm (or $GMPM_BUILD_DIR/gmpm) in output/contact_energy/.
"""
import argparse
import os
import subprocess
import sys
import time

import numpy as np

from gmpm_runs import table

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GMPM = os.path.join(os.environ.get("GMPM_BUILD_DIR", os.path.join(TOP, "build")), "gmpm")
OUT = os.path.join(TOP, "output", "contact_energy")

SCENE = """
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = {n}, {n}
  set Shape functions = {shapes}
end
subsection Materials
  subsection Material 1
    set Density = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus = 1e5
    set Poisson's ratio = 0.3
  end
end
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Center = 0.3, 0.55
    set Radius = 0.15
    set Velocity = 0.5, 0
  end
  subsection Grain 2
    set Center = 0.7, 0.45
    set Radius = 0.1
    set Velocity = -0.5, 0
  end
end
subsection Time integration
  set Integrator = {integrator}
  set End time = 0.5
end
subsection Implicit solver
  set Characteristic velocity = 1
  set Maximum time step factor = 10
  set Maximum Newton iterations = 10
  set Maximum linear iterations = 10
end
subsection Contact
  set Volume weighting = {weighting}
  set Volume weighting time = {tau}
  set Contact detection = {detection}
end
subsection Output
  set Directory = {directory}
  set Progress interval = 0
end
"""


def run(n, integrator, weighting, tau, detection, shapes):
    name = "%s_%d_%s_%s_%s" % (integrator, n, "vw%g" % tau if weighting == "true" else "novw",
                               detection.replace(" ", "_"), shapes)
    directory = os.path.join(OUT, name)
    os.makedirs(OUT, exist_ok=True)
    prm = os.path.join(OUT, name + ".prm")
    with open(prm, "w") as f:
        f.write(SCENE.format(n=n, integrator=integrator, weighting=weighting, tau=tau,
                             detection=detection, directory=directory, shapes=shapes))
    start = time.time()
    subprocess.run([GMPM, prm], check=True, stdout=subprocess.DEVNULL)
    seconds = time.time() - start
    s = table(os.path.join(directory, "statistics.csv"))
    touched = np.nonzero(s["contact_nodes"] > 0)[0]
    walls = np.nonzero(s["wall_nodes"] > 0)[0]
    last = len(s["time"]) - 1 if len(walls) == 0 else walls[0] - 1
    if len(touched) == 0 or s["contact_nodes"][last] > 0:
        return name, None
    E0 = s["total_energy"][0]
    terms = [s[c][last] / E0 for c in ("normal_contact_work", "lumped_mass_dissipation",
                                       "theta_dissipation", "leapfrog_dissipation")]
    return name, (s["total_energy"][last] / E0 - 1, s["time"][last], terms, seconds)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--shape-functions", default="linear",
                        help="comma-separated values of Geometry/Shape functions")
    parser.add_argument("--volume-weighting-times", default="0",
                        help="comma-separated values of Contact/Volume weighting time")
    parser.add_argument("cells", type=int, nargs="*", default=[40, 80, 160])
    args = parser.parse_args()
    print("glancing elastic collision: (E - E0)/E0 after separation; ledger terms / E0: "
          "normal work, lumped mass, theta, leapfrog; wall time")
    for shapes in args.shape_functions.split(","):
        for integrator in ("explicit", "implicit"):
            weightings = [("true", float(t)) for t in args.volume_weighting_times.split(",")]
            for weighting, tau in weightings + [("false", 0.)]:
                for detection in ("shared node", "gap"):
                    for n in args.cells:
                        name, result = run(n, integrator, weighting, tau, detection, shapes)
                        if result is None:
                            print("  %-34s did not separate before a wall" % name)
                            continue
                        change, t, terms, seconds = result
                        print("  %-34s %+7.2f %% at t = %.3f s   %+.3f %+.3f %+.3f %+.3f   %6.1f s"
                              % (name, 100 * change, t, *terms, seconds), flush=True)


if __name__ == "__main__":
    main()
