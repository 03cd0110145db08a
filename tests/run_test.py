#!/usr/bin/env python3
"""Run one test of gmpm's suite and compare its file 'output' by numdiff
with NAME.output (or NAME.mpirun=N.output), with deal.II's tolerances
(absolute 1e-6, relative 1e-8) and separators.

A compiled test (tests/NAME.cc) writes 'output' itself (deal.II's
normalize.pl is applied to it, as deal.II's run_test.sh does):

  run_test.py --program EXE --numdiff NUMDIFF --expected NAME.output
              --directory DIR [--ranks N --mpiexec MPIEXEC]

An application test (tests/applications/NAME.prm) is a gmpm run, reduced
by tests/reduce.py to 'output':

  run_test.py --gmpm GMPM --prm NAME.prm --numdiff NUMDIFF
              --expected NAME.output --directory DIR [--ranks N ...]

The program runs in DIR (an application test's gmpm in DIR/run, with the
.prm copied there), which is emptied first; its stdout and stderr go to
files of those names there. The test fails if the exit code is not the
expected one (0; an application test's '#@ exit'), if the output or a table
the reduction reads is missing, or if numdiff finds a difference. Only the
standard library is used.
"""

import argparse
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reduce  # noqa: E402


def tail(path, n=30):
    if not os.path.isfile(path):
        return ""
    with open(path, errors="replace") as f:
        return "".join(f.readlines()[-n:])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--program")
    parser.add_argument("--gmpm")
    parser.add_argument("--prm")
    parser.add_argument("--numdiff", required=True)
    parser.add_argument("--normalize", help="deal.II's normalize.pl")
    parser.add_argument("--expected", required=True)
    parser.add_argument("--directory", required=True)
    parser.add_argument("--ranks", type=int, default=0)
    parser.add_argument("--mpiexec", default="mpiexec")
    args = parser.parse_args()

    if (args.program is None) == (args.prm is None or args.gmpm is None):
        parser.error("give either --program or --gmpm and --prm")
    # The program runs in the test's directory: paths given relative to
    # the caller's.
    for key in ("program", "gmpm", "prm", "expected", "directory"):
        value = getattr(args, key)
        if value is not None:
            setattr(args, key, os.path.abspath(value))
    for key in ("program", "gmpm", "prm"):
        value = getattr(args, key)
        if value is not None and not os.path.isfile(value):
            parser.error("--%s: no file <%s>" % (key, value))
    os.environ.update(
        LC_ALL="C", OMPI_MCA_rmaps_base_oversubscribe="1",
        GMPM_SOURCE_DIR=os.path.dirname(os.path.dirname(
            os.path.abspath(__file__))))
    # Open MPI on one machine: a serial run needs no daemon and the ranks
    # talk through shared memory (0.4 s less a run here); a rank that waits
    # yields its core (ctest may run another test beside it).
    for key, value in (("OMPI_MCA_ess_singleton_isolated", "1"),
                       ("OMPI_MCA_pml", "ob1"),
                       ("OMPI_MCA_btl", "self,vader"),
                       ("OMPI_MCA_mpi_yield_when_idle", "1")):
        os.environ.setdefault(key, value)
    shutil.rmtree(args.directory, ignore_errors=True)
    if args.program:
        name = os.path.basename(args.program)
        run = args.directory
        os.makedirs(run)
        command = [args.program]
        expected_code = 0
    else:
        name = os.path.basename(args.prm)
        run = os.path.join(args.directory, "run")
        os.makedirs(run)
        prm = os.path.join(run, name)
        shutil.copyfile(args.prm, prm)
        command = [args.gmpm, name]
        expected_code = reduce.expected_exit_code(prm)
    if args.ranks > 0:
        command = [args.mpiexec, "-np", str(args.ranks)] + command
    with open(os.path.join(run, "stdout"), "w") as out, \
            open(os.path.join(run, "stderr"), "w") as err:
        code = subprocess.call(command, cwd=run, stdout=out, stderr=err,
                               stdin=subprocess.DEVNULL)
    if code != expected_code:
        print("%s: RUN failed: exit code %d, expected %d.\n"
              "--- last lines of stdout:\n%s--- last lines of stderr:\n%s"
              % (name, code, expected_code, tail(os.path.join(run, "stdout")),
                 tail(os.path.join(run, "stderr"))))
        return 1

    output = os.path.join(args.directory, "output")
    if args.program:
        if not os.path.isfile(output):
            print("%s: RUN failed: the test wrote no file 'output'.\n"
                  "--- last lines of stdout:\n%s--- last lines of stderr:\n%s"
                  % (name, tail(os.path.join(run, "stdout")),
                     tail(os.path.join(run, "stderr"))))
            return 1
        if args.normalize:
            subprocess.check_call(["perl", "-pi", args.normalize, output])
    else:
        try:
            lines = reduce.reduce_run(prm, run)
        except reduce.ReduceError as e:
            print("%s: REDUCE failed: %s" % (name, e))
            return 1
        with open(output, "w") as f:
            f.write("\n".join(lines) + "\n")
    with open(output, errors="replace") as f:
        print(f.read(), end="")

    if not os.path.isfile(args.expected):
        print("%s: DIFF failed: no comparison file <%s>"
              % (name, args.expected))
        return 1
    diff = subprocess.run(
        [args.numdiff, "-a", "1e-6", "-r", "1e-8", "-s",
         " \t\r\n=,:;<>[](){}^", args.expected, output],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if diff.returncode != 0:
        print("%s: DIFF failed against %s:\n%s"
              % (name, args.expected,
                 "\n".join(diff.stdout.splitlines()[:40])))
        return 1
    print("%s: PASSED." % name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
