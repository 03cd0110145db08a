"""Running gmpm from the benchmark scripts: build it, run a scene text with
overrides, read the totals it prints and the tables it writes."""
import os
import re
import subprocess
import sys

import numpy as np

from prm_text import last_settings_only

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def build_gmpm():
    """Build with scripts/build.sh into $GMPM_BUILD_DIR (default build/);
    the path of the gmpm executable."""
    subprocess.run(["bash", os.path.join(TOP, "scripts", "build.sh")], check=True,
                   stdout=subprocess.DEVNULL)
    return os.path.join(os.environ.get("GMPM_BUILD_DIR", os.path.join(TOP, "build")), "gmpm")


def run(gmpm, work, name, text, output="", ranks=1):
    """Run the scene @p text in @p work on @p ranks MPI ranks, output to
    @p work/name, with the extra 'Output' entries @p output (later settings
    override earlier ones).
    Returns the totals gmpm prints: steps, seconds of the time loop (from its
    particle-steps/s), max_energy_change and, for implicit runs, newton,
    linear, evaluations, builds, halvings (zero for explicit runs); the
    output directory; or {"failed": last line} if gmpm failed."""
    text += ("\nsubsection Output\n  set Directory = %s\n  set Progress interval = 0\n%s"
             "end\n" % (name, output))
    path = os.path.join(work, name + ".prm")
    open(path, "w").write(last_settings_only(text))
    command = [gmpm, path] if ranks == 1 else ["mpirun", "-np", str(ranks), gmpm, path]
    result = subprocess.run(command, cwd=work, capture_output=True, text=True)
    if result.returncode != 0:
        return {"failed": (result.stdout + result.stderr).strip().splitlines()[-1]}
    finished = re.search(r"Finished: (\d+) steps .*max \|E - E0\|/E_s = ([0-9.e+-]+|nan|inf); "
                         r"([0-9.e+]+) particle-steps/s", result.stdout)
    totals = re.search(r"Newton iterations (\d+), linear iterations (\d+), .*residual evaluations "
                       r"(\d+), preconditioner builds (\d+), dt halvings (\d+)", result.stdout)
    n_points = int(re.search(r"(\d+) material points", result.stdout).group(1))
    steps, rate = int(finished.group(1)), float(finished.group(3))
    r = {"steps": steps, "seconds": n_points * steps / rate,
         "max_energy_change": float(finished.group(2)),
         "directory": os.path.join(work, name),
         "newton": 0, "linear": 0, "evaluations": 0, "builds": 0, "halvings": 0}
    if totals:
        r.update({"newton": int(totals.group(1)), "linear": int(totals.group(2)),
                  "evaluations": int(totals.group(3)), "builds": int(totals.group(4)),
                  "halvings": int(totals.group(5))})
    return r


def table(path):
    """A statistics or grain statistics file (CSV) as a dict of columns by name."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[0] == 0 or data.shape[1] != len(names):
        sys.exit("%s: no rows, or %d columns for %d names" % (path, data.shape[1], len(names)))
    return {name: data[:, k] for k, name in enumerate(names)}


def grain_table(directory):
    """The per-grain table of a run (Output/Write grain statistics)."""
    return table(os.path.join(directory, "grain_statistics.csv"))
