"""Parameter-file text for the benchmark scripts.

gmpm refuses a .prm file that sets an entry twice. The scripts build their
runs as a scene file followed by overrides; last_settings_only() keeps the
last 'set' line of every entry (by its subsection path), which is what
ParameterHandler would have used, and drops the earlier ones.
"""
import re

_SET = re.compile(r"^\s*set\s+(.+?)\s*=")
_SUBSECTION = re.compile(r"^\s*subsection\s+(.+?)\s*$")
_END = re.compile(r"^\s*end\s*(#.*)?$")


def last_settings_only(text):
    """@p text without the 'set' lines that a later line overrides."""
    lines = text.split("\n")
    keys = []
    path = []
    for line in lines:
        code = line.split("#", 1)[0]
        key = None
        if _SUBSECTION.match(code):
            path.append(" ".join(_SUBSECTION.match(code).group(1).split()))
        elif _END.match(code):
            if not path:
                raise ValueError("'end' without 'subsection' in the scene text")
            path.pop()
        elif _SET.match(code):
            key = tuple(path) + (" ".join(_SET.match(code).group(1).split()),)
        keys.append(key)
    last = {key: i for i, key in enumerate(keys) if key is not None}
    return "\n".join(line for i, (line, key) in enumerate(zip(lines, keys))
                     if key is None or last[key] == i)


if __name__ == "__main__":
    scene = ("subsection Output\n  set Directory = a\n  set Progress interval = 10\n"
             "end\nsubsection Output\n  set Progress interval = 0 # later\nend\n")
    merged = last_settings_only(scene)
    assert "interval = 10" not in merged and "interval = 0" in merged and "Directory = a" in merged
    print(merged)
