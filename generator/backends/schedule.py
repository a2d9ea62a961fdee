"""The order of generated straight-line C++ statements: by dependency level.

gcc emits a function's statements in about the order they are written (on x86 it schedules only
after register allocation, within a small window), and a core runs out of order only within what
it has fetched: on Zen 3 about a hundred vector operations wait at a time. The single set's lane
form, written band by band, fills that window with one band's five dependent stages, and the
bands run almost one after another. Written level by level (every band's first stage, then every
band's second, ...), the waiting operations come from independent bands and run side by side:
the lane form is then faster at 6..8 bands (docs/generator-experiments.md, "Smaller choices").
The point, scalar and Rgb forms were no faster this way and the 8-band RGB form slower (more live
vectors than registers), so they keep the order they are written in.
"""

from __future__ import annotations

import re

_DEFINED = re.compile(r"(?:^(?:const )?(?:V|T) |, )([A-Za-z_]\w*) = ")
_DECLARED = re.compile(r"^V (\w+);$")
_NAME = re.compile(r"[A-Za-z_]\w*")


def _statements(lines: list) -> list:
    """[(lines, names defined)]; `V w;` and the `lanes_load(w, ...)` after it are one statement."""
    out, i = [], 0
    while i < len(lines):
        m = _DECLARED.match(lines[i])
        if m and i + 1 < len(lines) and lines[i + 1].startswith(f"lanes_load({m.group(1)},"):
            out.append((lines[i : i + 2], {m.group(1)}))
            i += 2
            continue
        out.append(([lines[i]], set(_DEFINED.findall(lines[i]))))
        i += 1
    return out


def by_level(lines: list) -> list:
    """The statements sorted by level, 1 + the highest level of the names they use (stable, so a
    statement stays after everything it reads). Each name must be defined once (ValueError)."""
    level, keyed = {}, []
    for k, (stmt, defs) in enumerate(_statements(lines)):
        if defs & level.keys():
            raise ValueError(
                f"redefined {sorted(defs & level.keys())}: statements must define each name once"
            )
        used = set(_NAME.findall(" ".join(stmt))) - defs
        lv = 1 + max((level[u] for u in used if u in level), default=0)
        level.update(dict.fromkeys(defs, lv))
        keyed.append((lv, k, stmt))
    keyed.sort(key=lambda x: x[:2])
    return [line for _, _, stmt in keyed for line in stmt]
