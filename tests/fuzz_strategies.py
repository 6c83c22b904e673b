"""Hypothesis strategies for fuzzing the command line, and the runner that checks one case.

Shared by ``tests/test_fuzz.py`` (a short deterministic run in CI) and ``bench/fuzz.py`` (a long
run with counts).  A :class:`Case` is a scenario document (text, YAML or JSON), an argument
vector for ``plan``, ``verify`` or ``route`` and, for ``verify``, how the plan file is made.
:func:`run_case` writes the files into a fresh folder, calls :func:`petriplan.cli.main`
in-process under a watchdog and returns an :class:`Outcome` whose ``problems`` name every broken
property:

* the exit code is one of 0, 2, 3, 4 (never 1, a bug; never 130, the watchdog);
* no "Traceback" and no "internal error" on stdout or stderr;
* no file whose name starts with "." (an atomic writer's temporary or a probe) is left behind,
  every JSON file written parses, and ``--out -`` writes JSON;
* the case ends within its time bound.

The watchdog is :func:`signal.setitimer` (``ITIMER_REAL``): at the bound its handler, in the
main thread, raises :class:`Watchdog` (a ``KeyboardInterrupt``, so a HiGHS solve is cancelled
through its interrupt callback and the command unwinds the way Ctrl-C does) and re-fires every
second until the command returns.  Only code that never returns to the interpreter (a long C
call) can outlive it; ``bench/fuzz.py`` runs its cases in a child process that it replaces when
that happens.
"""

from __future__ import annotations

import contextlib
import copy
import io
import json
import math
import os
import shutil
import signal
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
#: the exit codes a fuzzed case may end with
ALLOWED_CODES = frozenset({0, 2, 3, 4})
#: every case gets a solver time limit this short
TIME_LIMIT = "2"

# --------------------------------------------------------------------------------------------
# scenario documents


def _load_examples() -> dict[str, dict]:
    out = {}
    for p in sorted(EXAMPLES.glob("*.yaml")):
        with open(p, encoding="utf-8") as f:
            out[p.stem] = yaml.safe_load(f)
    return out


EXAMPLE_DOCS = _load_examples()
#: examples small enough for a case: the 3D lab's prisms and RMTool's 10-robot grid are kept,
#: the solver's time limit bounds them
BASE_NAMES = tuple(EXAMPLE_DOCS)

JUNK_NAMES = ("Z9", "final", "true", "G", "F", "U", "X", "_", "y1", "Y1", "é", "A B", "1a", "")
EXTREME_NUMBERS = (
    0,
    -1,
    1,
    0.5,
    1e-12,
    1e-300,
    1e9,
    1.5e9,
    1e308,
    -1e308,
    2**64,
    10**40,
    "nan",
    "NaN",
    ".nan",
    "inf",
    "-inf",
    True,
    None,
    "1",
    "",
)


@st.composite
def random_scenario(draw) -> dict:
    """A small, mostly valid 2D or 3D scenario: boxes and triangles in a box workspace."""
    dim = draw(st.sampled_from((2, 2, 2, 3)))
    w = draw(st.sampled_from((1.0, 4.0, 10.0, 20.0) if dim == 2 else (2.0, 4.0)))
    h = draw(st.sampled_from((1.0, 4.0, 10.0) if dim == 2 else (2.0, 4.0)))
    coord = st.floats(0, 1, allow_nan=False).map(lambda t: round(t, 3))

    # starts off the 1e-3 lattice of the shapes' corners, so rarely on an edge
    start = st.floats(0.01, 0.99, allow_nan=False).map(lambda t: round(t, 3) + 0.00037)

    def point2():
        return [round(draw(coord) * w, 3), round(draw(coord) * h, 3)]

    def start2():
        return [round(draw(start) * w, 5), round(draw(start) * h, 5)]

    def box2():
        x0, x1 = sorted([draw(coord) * w, draw(coord) * w])
        y0, y1 = sorted([draw(coord) * h, draw(coord) * h])
        x0, y0 = min(x0, 0.99 * w), min(y0, 0.99 * h)
        x1, y1 = max(x1, x0 + 0.01 * w), max(y1, y0 + 0.01 * h)
        return [round(x0, 3), round(y0, 3), round(x1, 3), round(y1, 3)]

    def shape2():
        if draw(st.booleans()):
            return {"box": box2()}
        pts = [point2() for _ in range(draw(st.integers(3, 5)))]
        cx, cy = sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts)
        return sorted(pts, key=lambda p: math.atan2(p[1] - cy, p[0] - cx))  # star-shaped

    doc: dict[str, Any] = {"name": "random"}
    if dim == 2:
        doc["workspace"] = [0, 0, w, h]
        doc["obstacles"] = [shape2() for _ in range(draw(st.integers(0, 2)))]
        names = draw(
            st.lists(
                st.sampled_from(("A", "B", "C", "D", "y1")), min_size=1, max_size=4, unique=True
            )
        )
        doc["regions"] = {n: shape2() for n in names}
        doc["robots"] = [start2() for _ in range(draw(st.integers(1, 3)))]
    else:
        d = draw(st.sampled_from((1.0, 2.0)))
        # drones keep their radius and a margin from the walls: starts well inside
        inner = st.floats(0.2, 0.8).map(lambda t: round(t, 3) + 0.00037)

        def box3():
            b = box2()
            z0, z1 = sorted([draw(coord) * d, draw(coord) * d])
            z0 = min(z0, 0.99 * d)
            z1 = max(z1, z0 + 0.01 * d)
            return {"box": [b[0], b[1], round(z0, 3), b[2], b[3], round(z1, 3)]}

        doc["workspace"] = [0, 0, 0, w, h, d]
        doc["obstacles"] = [box3() for _ in range(draw(st.integers(0, 1)))]
        names = draw(
            st.lists(st.sampled_from(("A", "B", "C")), min_size=1, max_size=3, unique=True)
        )
        doc["regions"] = {n: box3() for n in names}
        doc["robots"] = [
            [round(draw(inner) * w, 5), round(draw(inner) * h, 5), round(draw(inner) * d, 5)]
            for _ in range(draw(st.integers(1, 3)))
        ]
    if dim == 2 and doc["obstacles"]:  # starts in free space (a mutation may move them)
        from shapely.geometry import Point, Polygon, box

        polys = [box(*o["box"]) if isinstance(o, dict) else Polygon(o) for o in doc["obstacles"]]
        free = [r for r in doc["robots"] if not any(p.buffer(1e-6).covers(Point(r)) for p in polys)]
        doc["robots"] = free or [[0.0, 0.0]]
        if not free:
            doc["obstacles"] = []
    if doc["regions"] and draw(st.booleans()):
        doc["spec"] = " & ".join(f"final({n})" for n in list(doc["regions"])[:2])
    if draw(st.integers(0, 3)) == 0:
        method = draw(st.sampled_from(("rectangular", "grid", "trapezoidal", "polytopal")))
        if dim == 3 and method != "rectangular":
            method = "triangular"
        doc["decomposition"] = {"method": method}
        if method in ("rectangular", "grid"):
            doc["decomposition"]["cell_size"] = draw(st.sampled_from((w / 4, w / 2, 1.0)))
    if draw(st.integers(0, 4)) == 0:
        doc["robot_radius"] = draw(st.sampled_from((0.0, 0.05, 0.2)))
    return doc


def _paths(doc: Any, prefix: tuple = ()) -> list[tuple]:
    """Every path (tuple of keys/indices) into a nested document, the root excluded."""
    out = []
    if isinstance(doc, dict):
        for k, v in doc.items():
            out.append(prefix + (k,))
            out.extend(_paths(v, prefix + (k,)))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out.append(prefix + (i,))
            out.extend(_paths(v, prefix + (i,)))
    return out


def _get(doc, path):
    for k in path:
        doc = doc[k]
    return doc


def _set(doc, path, value) -> None:
    _get(doc, path[:-1])[path[-1]] = value


def _leaf_numbers(doc) -> list[tuple]:
    return [p for p in _paths(doc) if isinstance(_get(doc, p), (int, float))]


#: how a document is mutated (the labels the long run counts by)
MUTATIONS = (
    "none",
    "drop-key",
    "duplicate-item",
    "rename-key",
    "swap-type",
    "extreme-number",
    "degenerate-polygon",
    "outside",
    "robot-in-obstacle",
    "empty-list",
    "deep-nesting",
    "unicode",
    "many-robots",
    "unknown-key",
)


@st.composite
def mutated_document(draw, doc: dict, kind: str) -> dict:
    """``doc`` changed in one way, ``kind`` (one of :data:`MUTATIONS`)."""
    doc = copy.deepcopy(doc)
    paths = _paths(doc)
    if kind == "none" or not paths:
        return doc
    if kind == "drop-key":
        p = draw(st.sampled_from(paths))
        del _get(doc, p[:-1])[p[-1]]
    elif kind == "duplicate-item":
        lists = [p for p in paths if isinstance(_get(doc, p), list) and _get(doc, p)]
        if lists:
            seq = _get(doc, draw(st.sampled_from(lists)))
            seq.append(copy.deepcopy(seq[draw(st.integers(0, len(seq) - 1))]))
    elif kind == "rename-key":
        keyed = [p for p in paths if isinstance(p[-1], str)]
        if keyed:
            p = draw(st.sampled_from(keyed))
            parent = _get(doc, p[:-1])
            new = draw(st.sampled_from(JUNK_NAMES + ("robot", "region", "Workspace", "spec ")))
            parent[new] = parent.pop(p[-1])
    elif kind == "swap-type":
        p = draw(st.sampled_from(paths))
        _set(
            doc,
            p,
            draw(st.sampled_from(({}, [], "text", 3, 2.5, None, True, [[1, 2]], {"box": 1}))),
        )
    elif kind == "extreme-number":
        nums = _leaf_numbers(doc)
        for p in draw(st.lists(st.sampled_from(nums), min_size=1, max_size=3)) if nums else []:
            _set(doc, p, draw(st.sampled_from(EXTREME_NUMBERS)))
    elif kind == "degenerate-polygon":
        shapes = _shape_paths(doc)
        if shapes:
            p = draw(st.sampled_from(shapes))
            _set(doc, p, draw(_degenerate_shape(_get(doc, p))))
    elif kind == "outside":
        shapes = _shape_paths(doc)
        if shapes:
            p = draw(st.sampled_from(shapes))
            _set(doc, p, _shifted(_get(doc, p), draw(st.sampled_from((1e3, -50.0, 1e6)))))
    elif kind == "robot-in-obstacle":
        obstacles = doc.get("obstacles") or []
        robots = doc.get("robots")
        if obstacles and isinstance(robots, list) and robots:
            c = _centre(obstacles[draw(st.integers(0, len(obstacles) - 1))])
            if c is not None:
                robots[draw(st.integers(0, len(robots) - 1))] = c
    elif kind == "empty-list":
        p = draw(st.sampled_from(paths))
        _set(doc, p, draw(st.sampled_from(([], {}, "", [[]], [[], []]))))
    elif kind == "deep-nesting":
        p = draw(st.sampled_from(paths))
        depth = draw(st.sampled_from((5, 60, 99, 101, 150)))
        v = _get(doc, p)
        for _ in range(depth):
            v = [v]
        _set(doc, p, v)
    elif kind == "unicode":
        p = draw(st.sampled_from(paths))
        _set(doc, p, draw(st.text(min_size=0, max_size=20)))
    elif kind == "many-robots":
        robots = doc.get("robots")
        if isinstance(robots, list) and robots:
            doc["robots"] = robots * draw(st.sampled_from((5, 20, 60)))
    elif kind == "unknown-key":
        p = draw(st.sampled_from([()] + [q for q in paths if isinstance(_get(doc, q), dict)]))
        _get(doc, p)[draw(st.sampled_from(("colour", "z", "cell-size", "robots_radius")))] = 1
    return doc


def _is_shape(v) -> bool:
    if isinstance(v, dict):
        return any(k in v for k in ("box", "polygon"))
    return isinstance(v, list) and len(v) >= 3 and all(isinstance(p, list) for p in v)


def _shape_paths(doc) -> list[tuple]:
    out = []
    if isinstance(doc, dict):
        for key in ("obstacles", "regions"):
            group = doc.get(key)
            if isinstance(group, list):
                out += [(key, i) for i, v in enumerate(group) if _is_shape(v)]
            elif isinstance(group, dict):
                out += [(key, k) for k, v in group.items() if _is_shape(v)]
    return out


def _coords(shape) -> list | None:
    if isinstance(shape, dict):
        if isinstance(shape.get("box"), list):
            return None
        shape = shape.get("polygon")
    return shape if isinstance(shape, list) else None


def _centre(shape) -> list | None:
    if isinstance(shape, dict) and isinstance(shape.get("box"), list):
        b = shape["box"]
        if len(b) == 4 and all(isinstance(x, (int, float)) for x in b):
            return [(b[0] + b[2]) / 2, (b[1] + b[3]) / 2]
        if len(b) == 6 and all(isinstance(x, (int, float)) for x in b):
            return [(b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2]
        return None
    pts = _coords(shape)
    try:
        n = len(pts)
        return [sum(p[0] for p in pts) / n, sum(p[1] for p in pts) / n]
    except (TypeError, IndexError, ZeroDivisionError):
        return None


def _shifted(shape, dx: float):
    shape = copy.deepcopy(shape)
    if isinstance(shape, dict) and isinstance(shape.get("box"), list):
        b = shape["box"]
        half = len(b) // 2
        shape["box"] = [x + dx if i % half == 0 else x for i, x in enumerate(b)]
        return shape
    pts = _coords(shape)
    if pts:
        for p in pts:
            if isinstance(p, list) and p and isinstance(p[0], (int, float)):
                p[0] = p[0] + dx
    return shape


@st.composite
def _degenerate_shape(draw, shape):
    """A shape that is a point, a segment, a bow tie, repeated points or an inverted box."""
    c = _centre(shape) or [1.0, 1.0]
    x, y = c[0], c[1]
    kind = draw(st.sampled_from(("point", "segment", "bowtie", "repeat", "inverted", "two")))
    if isinstance(shape, dict) and "box" in shape and kind == "inverted":
        b = list(shape["box"])
        half = len(b) // 2
        return {**shape, "box": b[half:] + b[:half]}
    if kind == "point":
        pts = [[x, y]] * 3
    elif kind == "segment":
        pts = [[x, y], [x + 1, y + 1], [x + 2, y + 2]]
    elif kind == "bowtie":
        pts = [[x - 1, y - 1], [x + 1, y + 1], [x + 1, y - 1], [x - 1, y + 1]]
    elif kind == "repeat":
        pts = [[x, y], [x, y], [x + 1, y], [x + 1, y], [x, y + 1]]
    elif kind == "two":
        pts = [[x, y], [x + 1, y]]
    else:
        pts = [[x + 1, y + 1], [x, y], [x + 1, y]]
    if isinstance(shape, dict) and "polygon" in shape:
        return {**shape, "polygon": pts}
    return pts


#: how the text of a document is changed after it is written
TEXT_MUTATIONS = (
    "none",
    "truncate",
    "insert-char",
    "python-tag",
    "anchor-merge",
    "alias-many",
    "bom",
    "tabs",
    "nan-literal",
    "binary",
)


def to_text(doc: Any, fmt: str) -> str:
    if fmt == "json":
        return json.dumps(doc, indent=1, allow_nan=True)
    return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True)


@st.composite
def mutated_text(draw, text: str, kind: str, fmt: str) -> str:
    if kind == "none":
        return text
    if kind == "truncate":
        return text[: draw(st.integers(0, max(len(text) - 1, 0)))]
    if kind == "insert-char":
        i = draw(st.integers(0, len(text)))
        junk = draw(
            st.sampled_from(
                ("{", "[", "]", ":", "-", "\x00", "\ufeff", "'", '"', "&", "*", "!", "%", "\n  ")
            )
        )
        return text[:i] + junk + text[i:]
    if kind == "python-tag":
        return text + "\nexploit: !!python/object/apply:os.system ['echo pwned']\n"
    if kind == "anchor-merge":
        return "base: &b {method: grid, cell_size: 2}\n" + text + "\nextra:\n  <<: *b\n"
    if kind == "alias-many":
        n = draw(st.sampled_from((10, 200, 2000)))
        items = ", ".join(["*a"] * n)
        return text + f"\nanchor: &a [1, 2, 3]\nmany: [{items}]\n"
    if kind == "bom":
        return "\ufeff" + text
    if kind == "tabs":
        return text.replace("  ", "\t")
    if kind == "nan-literal":
        return text.replace("0", "NaN", 1) if fmt == "json" else text.replace(": 0", ": .nan", 1)
    if kind == "binary":
        return text + "\x00\x01\x7f\ud800"[: draw(st.integers(1, 3))]
    return text


# --------------------------------------------------------------------------------------------
# missions


def _names_for(doc: Any) -> list[str]:
    regions = doc.get("regions") if isinstance(doc, dict) else None
    names = [k for k in regions if isinstance(k, str)] if isinstance(regions, dict) else []
    return names or ["A"]


def _junk_or(draw, names: list[str], junk: bool) -> str:
    if junk and draw(st.integers(0, 5)) == 0:
        return draw(st.sampled_from(JUNK_NAMES))
    return draw(st.sampled_from(names))


def _spaced(draw, *parts: str) -> str:
    sep = draw(st.sampled_from((" ", "", "  ")))
    return sep.join(parts)


@st.composite
def boolean_formula(draw, names: list[str], depth: int = 3, junk: bool = True) -> str:
    """A Boolean mission: ``! & | -> <->``, ``final(...)``, constants, parentheses."""
    if depth <= 0 or draw(st.integers(0, 2)) == 0:
        kind = draw(st.sampled_from(("name", "name", "final", "const")))
        if kind == "const":
            return draw(st.sampled_from(("true", "false")))
        n = _junk_or(draw, names, junk)
        return f"final({n})" if kind == "final" else n
    op = draw(st.sampled_from(("!", "&", "|", "->", "<->", "()")))
    if op == "!":
        return "!" + draw(boolean_formula(names, depth - 1, junk))
    if op == "()":
        return "(" + draw(boolean_formula(names, depth - 1, junk)) + ")"
    left = draw(boolean_formula(names, depth - 1, junk))
    right = draw(boolean_formula(names, depth - 1, junk))
    return _spaced(draw, left, op, right)


@st.composite
def ltl_formula(draw, names: list[str], depth: int = 3, junk: bool = True) -> str:
    """An LTL mission in Spot's syntax; region names sometimes quoted."""
    if depth <= 0 or draw(st.integers(0, 2)) == 0:
        if draw(st.integers(0, 6)) == 0:
            return draw(st.sampled_from(("true", "false", "1", "0")))
        n = _junk_or(draw, names, junk)
        return f'"{n}"' if draw(st.integers(0, 3)) == 0 else n
    op = draw(
        st.sampled_from(("!", "G", "F", "X", "()", "&", "|", "->", "<->", "U", "R", "W", "M"))
    )
    if op in ("!", "G", "F", "X"):
        return f"{op} " + draw(ltl_formula(names, depth - 1, junk))
    if op == "()":
        return "(" + draw(ltl_formula(names, depth - 1, junk)) + ")"
    left = draw(ltl_formula(names, depth - 1, junk))
    right = draw(ltl_formula(names, depth - 1, junk))
    return f"({left}) {op} ({right})" if draw(st.booleans()) else _spaced(draw, left, op, right)


@st.composite
def regex_formula(draw, names: list[str], depth: int = 3, junk: bool = True) -> str:
    """A regular mission: ``;`` ``|`` postfix ``* + ? {n} {n,} {n,m}``, ``[pred]``, ``.``."""
    if depth <= 0 or draw(st.integers(0, 2)) == 0:
        kind = draw(st.sampled_from(("name", "not", "pred", "dot", "const")))
        if kind == "name":
            return _junk_or(draw, names, junk)
        if kind == "not":
            return "!" + _junk_or(draw, names, junk)
        if kind == "pred":
            return "[" + draw(boolean_formula(names, 1, junk)).replace("final(", "(") + "]"
        if kind == "dot":
            return "."
        return draw(st.sampled_from(("true", "false")))
    op = draw(st.sampled_from((";", ";", "|", "post", "()")))
    if op == "post":
        inner = draw(regex_formula(names, depth - 1, junk))
        n = draw(st.sampled_from((0, 1, 2, 3, 10, 6000) if junk else (0, 1, 2, 3)))
        m = draw(st.sampled_from((1, 2, 5, 4)))
        post = draw(st.sampled_from(("*", "+", "?", f"{{{n}}}", f"{{{n},}}", f"{{{n},{m}}}")))
        return f"({inner}){post}"
    if op == "()":
        return "(" + draw(regex_formula(names, depth - 1, junk)) + ")"
    left = draw(regex_formula(names, depth - 1, junk))
    right = draw(regex_formula(names, depth - 1, junk))
    return _spaced(draw, left, op, right)


@st.composite
def formula_text_mutation(draw, text: str) -> str:
    """Sometimes a formula truncated, unbalanced, or with a stray character."""
    kind = draw(st.sampled_from(("none",) * 6 + ("truncate", "open", "close", "junk", "deep")))
    if kind == "truncate" and text:
        return text[: draw(st.integers(0, len(text) - 1))]
    if kind == "open":
        return "(" + text
    if kind == "close":
        return text + ")"
    if kind == "junk":
        i = draw(st.integers(0, len(text)))
        return (
            text[:i]
            + draw(st.sampled_from(("#", "~", "&&", "é", "\x00", "(", "$", "'")))
            + text[i:]
        )
    if kind == "deep":
        n = draw(st.sampled_from((99, 101, 3000)))
        return "(" * n + text + ")" * n
    return text


@st.composite
def hoa_text(draw, names: list[str], hostile: bool = True) -> str:
    """A Büchi automaton in HOA, from Spot's translation of a random LTL mission, sometimes
    damaged; without Spot a small hand-written automaton."""
    try:
        import spot
    except ImportError:  # pragma: no cover - Spot is an optional extra
        spot = None
    text = None
    if spot is not None:
        f = draw(ltl_formula([n for n in names if n.isidentifier()] or ["A"], 2, hostile))
        with contextlib.suppress(Exception):
            text = spot.translate(f, "BA", "sbacc").to_str("hoa")
    if text is None:
        a = names[0]
        text = (
            'HOA: v1\nStates: 2\nStart: 0\nAP: 1 "' + a + '"\nacc-name: Buchi\n'
            "Acceptance: 1 Inf(0)\n--BODY--\nState: 0\n[!0] 0\n[0] 1\n"
            "State: 1 {0}\n[t] 1\n--END--\n"
        )
    kind = "none"
    if hostile:
        kind = draw(st.sampled_from(("none", "truncate", "junk-ap", "states")))
    if kind == "truncate":
        return text[: draw(st.integers(0, len(text)))]
    if kind == "junk-ap":
        return text.replace('"', '"Z', 1)
    if kind == "states":
        return text.replace("States: ", "States: 9", 1)
    return text


# --------------------------------------------------------------------------------------------
# argument vectors

OUT = "@OUT"  # stands for the case's output folder
HOA = "@HOA"  # stands for the case's automaton file
PLAN = "@PLAN"  # verify: the plan file (written by the case's plan step, perhaps damaged)

#: option values: (values a careful user gives, hostile ones)
_SIZES = (("0.5", "1", "2", "3.7"), ("0", "-1", "1e-9", "nan", "inf", "1e308", "abc"))
_MAX_CELLS = (("3000", "20000"), ("1", "50", "600", "0", "-5", "1e12"))
_RADII = (("0", "0.05", "0.2"), ("5", "1e9", "nan", "-1"))
_SMOOTH = (("midpoint", "l1", "l2sq", "linf", "euclid"), ("L1", ""))


class _Options:
    """Draws options for one case: in a clean case only values and combinations the command
    accepts (so that most reach the planner), in a hostile one anything."""

    def __init__(self, draw, hostile: bool):
        self.draw, self.hostile = draw, hostile
        #: hostile values left to give: one or two a case, so that the others still matter
        self.budget = draw(st.integers(1, 2)) if hostile else 0

    def value(self, values: tuple[tuple, tuple]) -> str:
        good, bad = values
        if self.budget and bad and self.draw(st.integers(0, 3)) == 0:
            self.budget -= 1
            return str(self.draw(st.sampled_from(bad)))
        return str(self.draw(st.sampled_from(good)))

    def maybe(self, flag: str, values: tuple[tuple, tuple], p: int = 4, allowed=True) -> list[str]:
        """``[flag, value]`` once in ``p`` draws (in a clean case only where ``allowed``)."""
        if not allowed:  # a combination the command refuses: hostile cases only
            if not (self.budget and self.draw(st.integers(0, 3)) == 0):
                return []
            self.budget -= 1
        elif self.draw(st.integers(0, p - 1)) != 0:
            return []
        return [flag, self.value(values)]

    def decomposition(self, doc: Any = None) -> list[str]:
        """``--decomposition``, ``--cell-size``, ``--max-cells``; in a clean case only what the
        document allows (3D: triangular or rectangular; a document's cell size: gridded)."""
        good = ("triangular", "rectangular", "trapezoidal", "polytopal", "grid")
        if _dim(doc) == 3:
            good = ("triangular", "rectangular")
        if _has_cell_size(doc):
            good = tuple(m for m in good if m in ("rectangular", "grid"))
        args = self.maybe("--decomposition", (good, ("hex", "grid", "polytopal")), 2)
        gridded = len(args) == 2 and args[1] in ("rectangular", "grid")
        args += self.maybe("--cell-size", _SIZES, 2, allowed=gridded)
        # a small cell bound keeps fine grids quick; now and then the default (200,000)
        args += self.maybe("--max-cells", _MAX_CELLS, 1 if self.draw(st.integers(0, 9)) else 100)
        return args


@st.composite
def plan_args(
    draw, doc: Any, hostile: bool, bad_formula: bool = False
) -> tuple[list[str], str | None]:
    """Options of ``plan`` (the mission first) and the automaton text of ``--buchi``;
    ``hostile``: one or two bad options, ``bad_formula``: junk names and damaged text."""
    o = _Options(draw, hostile)
    names = _names_for(doc)
    has_spec = isinstance(doc, dict) and "spec" in doc
    args: list[str] = []
    hoa = None
    mission = draw(st.sampled_from(("scenario", "spec", "spec", "ltl", "regex", "buchi")))
    if mission == "scenario" and not (has_spec or hostile):
        mission = "spec"
    damage = formula_text_mutation if bad_formula else st.just
    if mission == "spec":
        args += ["--spec", draw(boolean_formula(names, junk=bad_formula).flatmap(damage))]
    elif mission == "ltl":
        args += ["--ltl", draw(ltl_formula(names, junk=bad_formula).flatmap(damage))]
    elif mission == "regex":
        args += ["--regex", draw(regex_formula(names, junk=bad_formula).flatmap(damage))]
    elif mission == "buchi":
        hoa = draw(hoa_text(names, bad_formula))
        args += ["--buchi", HOA]
    temporal = mission in ("ltl", "regex", "buchi")
    args += o.maybe("--planner", (("petri", "product"), ()), 3, allowed=temporal)
    product = "product" in args
    hard = not temporal and draw(st.integers(0, 3)) == 0
    if hard or hostile:
        args += o.maybe("--collisions", (("hard",), ("soft",)), 1 if hard else 6)
    args += o.decomposition(doc)
    args += o.maybe("--smooth", _SMOOTH, 3, allowed=not temporal)
    args += o.maybe("--radius", _RADII, 6)
    args += o.maybe("--speed", (("1", "0.5"), ("0", "-1", "1e308", "nan")), 8)
    soft = not temporal and not hard
    petri = soft or (temporal and not product)
    args += o.maybe("--k", (("1", "2", "5", "40"), ("0", "1.5")), 5, allowed=petri)
    args += o.maybe("--k-max", (("1", "3", "10"), ("0",)), 6, allowed=petri)
    args += ["--time-limit", o.value(((TIME_LIMIT,), ("0.5", "0", "nan", "-2")))]
    milp = not product
    args += o.maybe("--mip-gap", (("0", "0.1", "0.5"), ("1", "5", "nan")), 8, allowed=milp)
    args += o.maybe("--lambda", (("0", "1", "1e3"), ("-1", "1e9")), 8, allowed=milp and not hard)
    args += o.maybe("--mu", (("0", "1000"), ("1e12",)), 8, allowed=milp and not hard)
    args += o.maybe("--formulation", (("crossings", "entries", "seed"), ()), 6, allowed=soft)
    solver = o.maybe("--solver", (("highs", "scipy"), ()), 6, allowed=milp)
    args += solver
    args += o.maybe("--threads", (("1",), ("0", "64")), 8, allowed=milp and "scipy" not in solver)
    args += o.maybe("--stages", (("1", "2", "3"), ("0",)), 4, allowed=hard)
    outs = (("plan.json",) * 6 + ("-", "none"), ("plan.txt", "sub/plan.json", ""))
    out = o.value(outs)
    if out != "none":
        args += ["--out", out if out in ("-", "") else f"{OUT}/{out}"]
    if draw(st.integers(0, 14)) == 0:
        args += ["--plot", o.value(((f"{OUT}/p.svg",), (f"{OUT}/p.gif", "-")))]
    if draw(st.integers(0, 3)):
        args.append("-q")
    return args, hoa


def _dim(doc: Any) -> int:
    ws = doc.get("workspace") if isinstance(doc, dict) else None
    return 3 if isinstance(ws, list) and len(ws) == 6 else 2


def _has_cell_size(doc: Any) -> bool:
    dec = doc.get("decomposition") if isinstance(doc, dict) else None
    return isinstance(dec, dict) and "cell_size" in dec


def _extent(doc: Any) -> tuple[float, float]:
    """A 2D workspace's width and height (10 x 10 when the document does not say)."""
    ws = doc.get("workspace") if isinstance(doc, dict) else None
    try:
        w, h = float(ws[2]) - float(ws[0]), float(ws[3]) - float(ws[1])
    except (TypeError, ValueError, IndexError, KeyError):
        return 10.0, 10.0
    if not (math.isfinite(w) and math.isfinite(h)) or not (0 < w < 1e9 and 0 < h < 1e9):
        return 10.0, 10.0
    return w, h


@st.composite
def route_args(draw, doc: Any, hostile: bool) -> list[str]:
    """Options of ``route``: points inside (or, hostile, outside, at a corner, not numbers)."""
    o = _Options(draw, hostile)
    w, h = _extent(doc)

    def point() -> list[str]:
        kind = draw(
            st.sampled_from(("in", "in", "in", "out", "nan", "edge") if hostile else ("in",))
        )
        if kind == "out":
            return [str(w * 3), str(-h)]
        if kind == "nan":
            return ["nan", draw(st.sampled_from(("1", "inf", "x")))]
        if kind == "edge":
            return ["0", "0"]
        fx, fy = draw(st.floats(0.02, 0.98)), draw(st.floats(0.02, 0.98))
        return [f"{fx * w:.3f}", f"{fy * h:.3f}"]

    args: list[str] = []
    if draw(st.integers(0, 2)):
        args += ["--from", *point()]
    args += ["--to", *point()]
    args += o.decomposition(doc)
    args += o.maybe("--cost", (("hops", "centroid", "edge-midpoint", "portals"), ()), 2)
    args += o.maybe("--smooth", _SMOOTH, 3)
    args += o.maybe("--radius", _RADII, 5)
    if draw(st.integers(0, 4)) == 0:
        args += ["--robot", o.value((("unicycle", "car"), ("bike",)))]
        args += o.maybe("--speed", (("1", "0.3"), ("0", "1e9")), 3)
    out = o.value((("route.json", "route.json", "-", "none"), ("route.yaml",)))
    if out != "none":
        args += ["--out", out if out == "-" else f"{OUT}/{out}"]
    if draw(st.integers(0, 3)):
        args.append("-q")
    return args


HOSTILE_TARGETS = ("document", "text", "options", "formula")

#: how ``verify`` gets its plan file: written by ``plan`` first (then perhaps damaged)
PLAN_MUTATIONS = ("drop-key", "swap-type", "extreme-number", "truncate", "other-scenario")


@dataclass(frozen=True)
class Case:
    """One fuzzed command: the scenario text and the arguments after the scenario's path
    (``@OUT``, ``@HOA`` are filled in by :func:`run_case`)."""

    command: str
    #: what is hostile: "clean", a document mutation ("extreme-number"), a text mutation
    #: ("truncate"), "options", "formula", or two of these joined by "+"
    kind: str
    fmt: str  # "yaml" or "json"
    document: str
    args: tuple[str, ...]
    hoa: str | None = None
    #: verify: the plan's own ``plan`` arguments and how its file is then damaged
    plan_args: tuple[str, ...] = ()
    plan_mutation: str = "none"
    plan_seed: int = 0

    def argv(self, scenario: str, out: str, hoa: str, plan: str = "") -> list[str]:
        fill = [a.replace(OUT, out).replace(HOA, hoa).replace(PLAN, plan) for a in self.args]
        return [self.command, scenario, *fill]

    def describe(self) -> str:
        plan = f" (plan {' '.join(self.plan_args)}; {self.plan_mutation})" if self.plan_args else ""
        return f"{self.command} [{self.kind}] {' '.join(self.args)}{plan}"


@st.composite
def cases(draw, commands=("plan", "plan", "plan", "route", "verify")) -> Case:
    """A whole case: a base document (an example or a random one), for half of the cases
    mutated (its data, then its text), with options for one command."""
    base = draw(st.sampled_from(BASE_NAMES + ("random",) * 4))
    doc = draw(random_scenario()) if base == "random" else EXAMPLE_DOCS[base]
    # half of the cases are clean; the others hostile in one place (two, now and then)
    target = draw(st.sampled_from(("clean",) * 5 + ("document", "text", "options", "formula")))
    hostile = {target} | (
        {draw(st.sampled_from(HOSTILE_TARGETS))}
        if target != "clean" and draw(st.integers(0, 4)) == 0
        else set()
    )
    kind = "none"
    if "document" in hostile:
        kind = draw(st.sampled_from(MUTATIONS[1:]))
    doc = draw(mutated_document(doc, kind))
    fmt = draw(st.sampled_from(("yaml", "yaml", "json")))
    tkind = draw(st.sampled_from(TEXT_MUTATIONS[1:])) if "text" in hostile else "none"
    if tkind in ("python-tag", "anchor-merge", "alias-many", "tabs") and fmt == "json":
        fmt = "yaml"
    text = draw(mutated_text(to_text(doc, fmt), tkind, fmt))
    names = _names_for(doc)
    command = draw(st.sampled_from(commands))
    if command == "route" and _dim(doc) == 3 and not hostile:
        command = "plan" if "plan" in commands else command  # routes are 2D only
    hoa = None
    plan_argv: tuple[str, ...] = ()
    pmut = "none"
    if command == "plan":
        args, hoa = draw(plan_args(doc, "options" in hostile, "formula" in hostile))
    elif command == "route":
        args = draw(route_args(doc, "options" in hostile))
    else:
        temporal = draw(st.integers(0, 3)) == 0
        has_spec = isinstance(doc, dict) and "spec" in doc
        if temporal:
            plan_argv = ("--ltl", draw(ltl_formula(names, 2, junk=False)))
        elif draw(st.integers(0, 2)) == 0 or not has_spec:
            plan_argv = ("--spec", draw(boolean_formula(names, 2, junk=False)))
        plan_argv += ("--time-limit", TIME_LIMIT, "-q", "--out", f"{OUT}/plan.json")
        if "options" in hostile:
            pmut = draw(st.sampled_from(PLAN_MUTATIONS))
        args = [PLAN]
        bad = "formula" in hostile
        if draw(st.integers(0, 2)) == 0 and (bad or not temporal):
            damage = formula_text_mutation if bad else st.just
            args += ["--spec", draw(boolean_formula(names, 2, bad).flatmap(damage))]
        if draw(st.booleans()):
            args.append("-q")
    labels = [kind if t == "document" else tkind if t == "text" else t for t in sorted(hostile)]
    return Case(
        command=command,
        kind="+".join(labels) or "clean",
        fmt=fmt,
        document=text,
        args=tuple(args),
        hoa=hoa,
        plan_args=plan_argv,
        plan_mutation=pmut,
        plan_seed=draw(st.integers(0, 2**16)),
    )


# --------------------------------------------------------------------------------------------
# running a case


class Watchdog(KeyboardInterrupt):
    """Raised by the per-case timer: a KeyboardInterrupt, so commands unwind as on Ctrl-C."""


@dataclass
class Outcome:
    case: Case
    code: int | None
    seconds: float
    stdout: str = ""
    stderr: str = ""
    problems: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.problems


@contextlib.contextmanager
def watchdog(bound_s: float):
    """Raise :class:`Watchdog` in the main thread after ``bound_s`` seconds and every second
    after that until the block ends; ``fired[0]`` says whether it did."""
    fired = [False]

    def handler(signum, frame):  # noqa: ARG001 - the signal module's signature
        fired[0] = True
        raise Watchdog()

    previous = signal.signal(signal.SIGALRM, handler)
    signal.setitimer(signal.ITIMER_REAL, bound_s, 1.0)
    try:
        yield fired
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _mutate_plan(path: Path, kind: str, seed: int) -> None:
    """Damage the plan file written by the case's ``plan`` step (deterministic in ``seed``)."""
    import random

    if not path.exists():
        return
    text = path.read_text(encoding="utf-8")
    rnd = random.Random(seed)
    if kind == "truncate":
        path.write_text(text[: rnd.randrange(max(len(text), 1))], encoding="utf-8")
        return
    if kind == "other-scenario":
        return
    doc = json.loads(text)
    paths = _paths(doc)
    if not paths:
        return
    p = paths[rnd.randrange(len(paths))]
    if kind == "drop-key" and isinstance(_get(doc, p[:-1]), dict):
        del _get(doc, p[:-1])[p[-1]]
    elif kind == "swap-type":
        _set(doc, p, rnd.choice(({}, [], "text", 3, None, [[1, 2]])))
    elif kind == "extreme-number":
        nums = _leaf_numbers(doc)
        if nums:
            _set(doc, nums[rnd.randrange(len(nums))], rnd.choice((-1, 0, 1e308, 10**30, 7, 2.5)))
    path.write_text(json.dumps(doc), encoding="utf-8")


def _check_files(folder: Path, out: Path, problems: list[str]) -> None:
    for p in sorted(folder.rglob("*")):
        if p.name.startswith("."):
            problems.append(f"left behind: {p.relative_to(folder)}")
        elif p.is_file() and p.suffix == ".json" and out in p.parents:
            try:
                json.loads(p.read_text(encoding="utf-8"))
            except (ValueError, UnicodeDecodeError) as exc:
                problems.append(f"{p.name} does not parse: {exc}")
        elif p.is_file() and p.suffix == ".svg" and not p.read_bytes().rstrip().endswith(b"</svg>"):
            problems.append(f"{p.name} is not a whole SVG")


def _call(argv: list[str], bound_s: float) -> tuple[int | None, str, str, bool, list[str], float]:
    from petriplan.cli import main

    out, err = io.StringIO(), io.StringIO()
    t0 = time.perf_counter()
    code: int | None = None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with (
            contextlib.redirect_stdout(out),
            contextlib.redirect_stderr(err),
            watchdog(bound_s) as fired,
        ):
            try:
                code = main(argv)
            except Watchdog:
                code = None
            except BaseException as exc:  # noqa: BLE001 - escaping main() is the finding
                err.write(f"\nescaped main(): {type(exc).__name__}: {exc}\n")
                code = -1
    raw = [
        f"{w.category.__name__}: {w.message}"
        for w in caught
        if issubclass(w.category, RuntimeWarning)
    ]
    return code, out.getvalue(), err.getvalue(), fired[0], raw, time.perf_counter() - t0


def run_case(case: Case, folder: Path, bound_s: float = 30.0) -> Outcome:
    """Run ``case`` in the empty folder ``folder`` and judge it (see the module's docstring)."""
    os.environ.setdefault("MPLBACKEND", "Agg")
    inputs, out = folder / "in", folder / "out"
    inputs.mkdir(parents=True, exist_ok=True)
    out.mkdir(exist_ok=True)
    scenario = inputs / f"scenario.{case.fmt}"
    scenario.write_text(case.document, encoding="utf-8", errors="surrogatepass")
    hoa = inputs / "mission.hoa"
    if case.hoa is not None:
        hoa.write_text(case.hoa, encoding="utf-8", errors="surrogatepass")
    problems: list[str] = []
    seconds = 0.0
    raw: list[str] = []
    if case.command == "verify":
        pre = [a.replace(OUT, str(out)) for a in case.plan_args]
        src = scenario
        if case.plan_mutation == "other-scenario":
            src = EXAMPLES / "seed.yaml"
        code, so, se, fired, raw, seconds = _call(["plan", str(src), *pre], bound_s)
        if fired or code not in ALLOWED_CODES:
            problems.append(f"the plan step ended with {code}: {se.strip()[-300:]}")
        written = out / "plan.json"
        if written.exists():  # the damaged copy goes with the inputs
            shutil.move(written, inputs / "plan.json")
        _mutate_plan(inputs / "plan.json", case.plan_mutation, case.plan_seed)
    argv = case.argv(str(scenario), str(out), str(hoa), str(inputs / "plan.json"))
    code, so, se, fired, raw2, sec = _call(argv, bound_s)
    seconds += sec
    raw += raw2
    if fired:
        problems.append(f"over the time bound of {bound_s:g} s")
    elif code not in ALLOWED_CODES:
        problems.append(f"exit code {code}")
    text = so + se
    for bad in ("Traceback", "internal error", "escaped main()"):
        if bad in text:
            problems.append(f"'{bad}' in the output")
    if "--out" in case.args and case.args[case.args.index("--out") + 1] == "-" and so.strip():
        try:
            json.loads(so)
        except ValueError:
            problems.append("--out - wrote something that is not JSON")
    _check_files(folder, out, problems)
    return Outcome(case, code, seconds, so, se, problems, raw)
