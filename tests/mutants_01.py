#!/usr/bin/env python3
"""Corpus test of bad input (issue 14): mutate the scenes in prm/ and check
that gmpm either refuses every mutant with a message or runs it, and never
crashes, hangs, exits without a message or writes non-finite numbers.

usage: mutants_01.py GMPM PRM_DIR [--per-scene N] [--jobs J]

Each mutant changes one thing of one scene: a value replaced by a wrong type,
an out-of-range or non-finite number, a huge or tiny size, a wrong vector
length or a bogus selection; an entry deleted or set twice; an 'end' removed;
a subsection name misspelt; or the file replaced by garbage. The mutants are
the same on every run (fixed seed). Runs are capped at a few steps ('Maximum
number of steps') and a timeout, so the whole corpus takes a few minutes; a
mutant that finishes no step within the timeout counts as a hang, one that
reports finished steps when the timeout stops it as a slow run.

Outcomes:
  refused  non-zero exit with a 'gmpm: error:' message, no signal
  ran      exit 0 and only finite numbers in the statistics file
  FAILED   anything else: a signal (crash), a timeout (hang), exit 1 without
           gmpm's message, or exit 0 with nan or inf in the statistics
The test fails if any mutant FAILED; every failure is printed.
"""
import concurrent.futures
import os
import random
import re
import subprocess
import sys
import tempfile

TIMEOUT = 60  # seconds per mutant
MAX_STEPS = 20

BAD_NUMBERS = ["0", "-1", "1e308", "-1e308", "nan", "inf", "-inf", "1e-300",
               "abc", "", "1e", "0x10", "3.5.2"]
BAD_INTEGERS = ["0", "-1", "4294967296", "65537", "1e8", "2.5", "x"]
BAD_VECTORS = ["1", "1, 2, 3, 4", "nan, 0", "1e308, 1e308", ",", "a, b"]
BAD_FUNCTIONS = ["1/0", "sqrt(-1)", "log(t)", "x +", "t^1e308", "nan"]


def entries(lines):
    """(line index, name, value) of every 'set' line."""
    found = []
    for i, line in enumerate(lines):
        m = re.match(r"\s*set\s+([^=]+?)\s*=\s*(.*?)\s*(#.*)?$", line)
        if m:
            found.append((i, m.group(1), m.group(2)))
    return found


def bad_values(value, rng):
    """Wrong values for an entry whose current value is @p value."""
    if ";" in value or re.search(r"[a-z]\(|\bt\b", value):
        return rng.sample(BAD_FUNCTIONS, 2)
    if "," in value:
        return rng.sample(BAD_VECTORS, 2)
    if re.fullmatch(r"-?\d+", value):
        return rng.sample(BAD_INTEGERS, 2)
    if re.fullmatch(r"[-+0-9.eE]+", value):
        return rng.sample(BAD_NUMBERS, 3)
    return ["bogus selection", ""]


def mutants(name, text, per_scene, rng):
    """Up to @p per_scene (description, text) mutants of one scene."""
    lines = text.splitlines()
    sets = [e for e in entries(lines)
            if e[1] not in ("Directory", "Maximum number of steps",
                            "Progress interval")]
    found = []
    for i, key, value in rng.sample(sets, min(len(sets), per_scene)):
        for bad in bad_values(value, rng):
            m = list(lines)
            m[i] = "  set %s = %s" % (key, bad)
            found.append(("%s: %s = '%s'" % (name, key, bad), m))
    i, key, _ = rng.choice(sets)
    found.append(("%s: '%s' deleted" % (name, key), lines[:i] + lines[i + 1:]))
    i, key, _ = rng.choice(sets)
    found.append(("%s: '%s' set twice" % (name, key),
                  lines[:i + 1] + [lines[i]] + lines[i + 1:]))
    ends = [j for j, line in enumerate(lines) if line.strip() == "end"]
    j = rng.choice(ends)
    found.append(("%s: 'end' of line %d removed" % (name, j + 1),
                  lines[:j] + lines[j + 1:]))
    subs = [j for j, line in enumerate(lines)
            if line.strip().startswith("subsection")]
    j = rng.choice(subs)
    m = list(lines)
    m[j] = m[j] + "x"
    found.append(("%s: '%s' misspelt" % (name, lines[j].strip()), m))
    return [(d, "\n".join(m) + "\n") for d, m in found]


def capped(text, directory):
    """@p text writing to @p directory and stopping after MAX_STEPS."""
    lines = text.splitlines()
    out = []
    for line in lines:
        if re.match(r"\s*set\s+Directory\s*=", line):
            continue
        out.append(line)
    out += ["subsection Output", "  set Directory = " + directory,
            "end", ""]
    text = "\n".join(out)
    if not re.search(r"set\s+Maximum number of steps", text):
        text += ("subsection Time integration\n"
                 "  set Maximum number of steps = %d\nend\n" % MAX_STEPS)
    return text


def finite_statistics(directory):
    """False if a statistics file of the run holds nan or inf."""
    for root, _, files in os.walk(directory):
        for f in files:
            # The statistics tables (the histograms' overflow bin ends at inf).
            if f.startswith(("statistics", "grain_statistics")) and f.endswith(".csv"):
                with open(os.path.join(root, f), errors="replace") as s:
                    for line in s:
                        if re.search(r"\b(nan|inf)\b", line, re.I):
                            return False
    return True


def run(gmpm, description, text, work):
    directory = os.path.join(work, "out")
    prm = os.path.join(work, "mutant.prm")
    with open(prm, "w") as f:
        f.write(capped(text, directory))
    try:
        p = subprocess.run([gmpm, prm], cwd=work, capture_output=True,
                           text=True, errors="replace", timeout=TIMEOUT)
    except subprocess.TimeoutExpired as e:
        # A valid but expensive mutant (e.g. huge time steps, each halved
        # several times) still reports finished steps: slow, not hung.
        output = e.stdout or ""
        if isinstance(output, bytes):
            output = output.decode("utf-8", "replace")
        steps = re.findall(r"^step (\d+) .*elapsed", output, re.M)
        if steps and finite_statistics(directory):
            return description, "ran", "slow: stopped at the timeout after step %s" % steps[-1]
        return description, "FAILED", "hang (no step finished within %d s)" % TIMEOUT
    if p.returncode < 0:
        return description, "FAILED", "signal %d" % -p.returncode
    if p.returncode != 0:
        if "gmpm: error:" in p.stderr:
            return description, "refused", ""
        return description, "FAILED", "exit %d without a message: %s" % (
            p.returncode, p.stderr.strip()[-300:])
    if not finite_statistics(directory):
        return description, "FAILED", "exit 0 with nan or inf in the statistics"
    return description, "ran", ""


def main():
    gmpm, prm_dir = sys.argv[1], sys.argv[2]
    per_scene = int(sys.argv[sys.argv.index("--per-scene") + 1]) \
        if "--per-scene" in sys.argv else 4
    jobs = int(sys.argv[sys.argv.index("--jobs") + 1]) \
        if "--jobs" in sys.argv else 2
    # One generator per scene, seeded by its name: adding a scene does not
    # change the mutants of the others.
    corpus = []
    for name in sorted(os.listdir(prm_dir)):
        if name.endswith(".prm"):
            with open(os.path.join(prm_dir, name)) as f:
                corpus += mutants(name, f.read(), per_scene, random.Random("14 " + name))
    rng = random.Random(14)
    garbage = bytes(rng.randrange(256) for _ in range(2000))
    corpus.append(("garbage bytes", garbage.decode("latin-1")))
    corpus.append(("an empty file", ""))

    results = []
    with tempfile.TemporaryDirectory() as top:
        with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
            futures = []
            for n, (description, text) in enumerate(corpus):
                work = os.path.join(top, "%04d" % n)
                os.makedirs(work)
                # Scenes name their packing files relative to the top
                # directory (prm/...).
                os.symlink(os.path.abspath(prm_dir), os.path.join(work, "prm"))
                futures.append(pool.submit(run, gmpm, description, text, work))
            for future in futures:
                results.append(future.result())
                if len(results) % 25 == 0:
                    print("%d of %d mutants" % (len(results), len(corpus)),
                          flush=True)

    counts = {k: sum(1 for r in results if r[1] == k)
              for k in ("refused", "ran", "FAILED")}
    print("mutants: %d, refused with a message: %d, ran: %d, failed: %d" % (
        len(results), counts["refused"], counts["ran"], counts["FAILED"]))
    for description, outcome, why in results:
        if outcome == "FAILED":
            print("FAILED  %s: %s" % (description, why))
    return 1 if counts["FAILED"] else 0


if __name__ == "__main__":
    sys.exit(main())
