#!/usr/bin/env python3
"""Reduce a finished gmpm run to the lines an application test compares.

An application test (tests/applications/NAME.prm) states what it prints in
comment lines of its .prm that start with '#@'; the statistics of the run
(and its grain statistics, if written) are read back by column name:

  #@ precision 8            significant digits of the numbers printed after it
                            (default 6)
  #@ exit 1                 the exit code gmpm must return (default 0)
  #@ let NAME = EXPR        a named value for the expressions below
  #@ print "LABEL": EXPR    one line 'LABEL: value'; a tuple prints its values
                            separated by spaces, True/False print yes/NO
  #@ rows [TABLE] [if COND]: EXPR
                            one line per row of TABLE (default stats) for
                            which COND holds; r is the row (printed alone,
                            all its values), i its index, n the number of
                            rows
  #@ label slow debug       the test's tiers (tests/CMakeLists.txt)

Expressions are Python expressions over these names:

  stats           the statistics table (Output/Statistics file)
  grains          the grain statistics (grain_statistics.csv), if written
  first, last     the first and the last row of stats
  T.COLUMN        the list of a table's values of COLUMN; T[i] a row,
                  T.first, T.last, len(T), T.where(grain=2) the rows with
                  that value; r.COLUMN (or r['COLUMN']) a row's value
  stdout, stderr  what gmpm printed
  line(TEXT)      the first line of stdout + stderr that contains TEXT,
                  without leading and trailing blanks ('' if none)
  exists(PATH)    whether the run left a file or directory PATH
  prm(PATH)       an entry of the .prm as a string, e.g.
                  prm('Materials/Material 1/Density'); prmf(PATH) as a float
  abs min max sum len all any sorted range zip enumerate round int float
  sqrt exp log sin cos tan atan atan2 hypot pi isfinite, maxabs(values), rel(a, b)
  = |a - b| / |b|

The same script reduces a run by hand: python3 tests/reduce.py NAME.prm
[RUN_DIRECTORY] prints the lines (RUN_DIRECTORY is where gmpm ran, default
the current directory; stdout and stderr are read from files of those names
there, if present). It needs only the standard library.
"""

import csv
import math
import os
import re
import sys


class Row:
    """A row of a table, its values by column name."""

    def __init__(self, names, values):
        self._values = dict(zip(names, values))

    def __getattr__(self, name):
        try:
            return self._values[name]
        except KeyError:
            raise ReduceError("no column named '%s'" % name) from None

    def __getitem__(self, name):
        return self.__getattr__(name)


class Table:
    """A CSV table with a header row of column names."""

    def __init__(self, names, rows, source):
        self._names = names
        self._rows = rows
        self._source = source

    @classmethod
    def read(cls, path):
        if not os.path.isfile(path):
            raise ReduceError("the run wrote no table <%s>" % path)
        with open(path, newline="") as f:
            lines = [l for l in csv.reader(f) if l]
        if len(lines) < 2:
            raise ReduceError("<%s> has no data row" % path)
        names = [n.strip() for n in lines[0]]
        rows = []
        for k, values in enumerate(lines[1:]):
            if len(values) != len(names):
                raise ReduceError("<%s>: row %d has %d values, the header %d"
                                  % (path, k + 1, len(values), len(names)))
            rows.append(Row(names, [float(v) for v in values]))
        return cls(names, rows, path)

    def __len__(self):
        return len(self._rows)

    def __getitem__(self, i):
        if not -len(self._rows) <= i < len(self._rows):
            raise ReduceError("row %d of <%s> requested, it has %d"
                              % (i, self._source, len(self._rows)))
        return self._rows[i]

    def __iter__(self):
        return iter(self._rows)

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        if name not in self._names:
            raise ReduceError("<%s> has no column named '%s'"
                              % (self._source, name))
        return [r[name] for r in self._rows]

    @property
    def first(self):
        return self[0]

    @property
    def last(self):
        return self[-1]

    def where(self, **values):
        rows = [r for r in self._rows
                if all(r[k] == v for k, v in values.items())]
        if not rows:
            raise ReduceError("<%s> has no row with %s" % (self._source, values))
        return Table(self._names, rows, self._source)


class ReduceError(Exception):
    pass


def read_prm(path):
    """The 'set' entries of a .prm file by subsection path ('A/B/entry')."""
    entries, section = {}, []
    with open(path) as f:
        for text in f:
            code = text.split("#", 1)[0].strip()
            words = code.split()
            if not words:
                continue
            if words[0] == "subsection":
                section.append(" ".join(words[1:]))
            elif words[0] == "end":
                section.pop()
            elif words[0] == "set" and "=" in code:
                key, value = code[3:].split("=", 1)
                name = " ".join(key.split())
                entries["/".join(section + [name])] = value.strip()
    return entries


def directives(path):
    """The '#@' lines of a .prm: (line number, keyword, rest)."""
    result = []
    with open(path) as f:
        for number, text in enumerate(f, 1):
            stripped = text.strip()
            if stripped.startswith("#@"):
                match = re.match(r"(\w*)(.*)$", stripped[2:].strip())
                result.append((number, match.group(1), match.group(2).strip()))
    return result


def expected_exit_code(prm_file):
    codes = [rest for _, keyword, rest in directives(prm_file)
             if keyword == "exit"]
    return int(codes[-1]) if codes else 0


def format_value(value, digits):
    if isinstance(value, Row):
        return format_value(list(value._values.values()), digits)
    if isinstance(value, bool):
        return "yes" if value else "NO"
    if isinstance(value, (tuple, list)):
        return " ".join(format_value(v, digits) for v in value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value.is_integer() and abs(value) < 1e15:
            return str(int(value))
        return "%.*g" % (digits, value)
    return str(value)


def reduce_run(prm_file, run_directory="."):
    """The lines the test prints, from the run of prm_file in run_directory."""
    entries = read_prm(prm_file)
    output_dir = entries.get("Output/Directory", "")
    if not output_dir:
        output_dir = os.path.join(
            "output", os.path.splitext(os.path.basename(prm_file))[0])
    output_dir = os.path.join(run_directory, output_dir)

    def text_of(name):
        path = os.path.join(run_directory, name)
        if os.path.isfile(path):
            with open(path, errors="replace") as f:
                return f.read()
        return ""

    stdout, stderr = text_of("stdout"), text_of("stderr")

    def line(text):
        for l in (stdout + "\n" + stderr).splitlines():
            if text in l:
                return " ".join(l.split())
        return ""

    def prm(path):
        if path not in entries:
            raise ReduceError("the .prm sets no entry '%s'" % path)
        return entries[path]

    tables = {}

    def table(name):
        if name not in tables:
            if name == "stats":
                file = entries.get("Output/Statistics file", "statistics.csv")
            elif name == "grains":
                file = "grain_statistics.csv"
            else:
                raise ReduceError("no table named '%s'" % name)
            tables[name] = Table.read(os.path.join(output_dir, file))
        return tables[name]

    class Names(dict):
        def __missing__(self, key):
            if key in ("stats", "grains"):
                return table(key)
            if key == "first":
                return table("stats").first
            if key == "last":
                return table("stats").last
            raise KeyError(key)  # eval goes on to the builtins

    builtins = {f.__name__: f for f in (
        abs, min, max, sum, len, all, any, sorted, range, zip, enumerate,
        round, int, float, str, bool, tuple, list)}
    names = Names(
        __builtins__=builtins, sqrt=math.sqrt, exp=math.exp, log=math.log,
        sin=math.sin, cos=math.cos, tan=math.tan, atan=math.atan,
        atan2=math.atan2, hypot=math.hypot,
        pi=math.pi, isfinite=math.isfinite, stdout=stdout, stderr=stderr,
        line=line, prm=prm,
        exists=lambda path: os.path.exists(os.path.join(run_directory, path)), prmf=lambda path: float(prm(path)),
        maxabs=lambda values: max(abs(v) for v in values),
        rel=lambda a, b: abs(a - b) / abs(b))

    digits, lines = 6, []
    for number, keyword, rest in directives(prm_file):
        where = "%s:%d: " % (prm_file, number)
        try:
            if keyword == "precision":
                digits = int(rest)
            elif keyword in ("exit", "label"):
                pass
            elif keyword == "let":
                name, _, expression = rest.partition("=")
                names[name.strip()] = eval(expression, names)
            elif keyword == "print":
                match = re.match(r'"([^"]*)"\s*:\s*(.+)$', rest)
                if not match:
                    raise ReduceError('expected print "LABEL": EXPRESSION')
                value = eval(match.group(2), names)
                lines.append("%s: %s" % (match.group(1),
                                         format_value(value, digits)))
            elif keyword == "rows":
                head, _, expression = rest.partition(":")
                head = head.split()
                name = "stats"
                if head and head[0] != "if":
                    name = head.pop(0)
                condition = "True"
                if head:
                    if head[0] != "if":
                        raise ReduceError("expected rows [TABLE] [if COND]: ...")
                    condition = " ".join(head[1:])
                rows = table(name)
                for i, r in enumerate(rows):
                    names.update(r=r, i=i, n=len(rows))
                    if eval(condition, names):
                        lines.append(format_value(eval(expression, names),
                                                  digits))
            else:
                raise ReduceError("unknown directive '#@ %s'" % keyword)
        except ReduceError as e:
            raise ReduceError(where + str(e)) from None
        except Exception as e:
            raise ReduceError(where + "%s: %s" % (type(e).__name__, e)) from None
    if not lines:
        raise ReduceError("%s has no '#@ print' or '#@ rows' line" % prm_file)
    return lines


def main(argv):
    if len(argv) not in (2, 3) or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) == 2 else 2
    try:
        lines = reduce_run(argv[1], argv[2] if len(argv) == 3 else ".")
    except ReduceError as e:
        print("reduce.py: " + str(e), file=sys.stderr)
        return 1
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
