"""RMTool environments (the MATLAB toolbox RMTool, Mahulea & Kloetzer): ``.env`` and ``.rmt``.

Both are MATLAB MAT files (version 5/7, read with :func:`scipy.io.loadmat`).  An ``.env`` file
holds one struct ``data``; an ``.rmt`` file is the toolbox's saved figure, whose ``UserData`` is
the same struct and whose radio buttons say which mission type and decomposition were chosen.
Fields read: ``frame_limits`` (the workspace), ``obstacles`` (the regions ``y1 .. yn``: RMTool
calls every region an obstacle and marks none as a real one), ``initial`` (the starts),
``formula`` (LTL, as ltl2ba reads it), ``Bool_formula`` (CNF over ``Yi``: region i on the
trajectory, ``yi``: in the final state) and ``T.Vert`` (the cells).  docs/rmtool.md has the
details.

:func:`read_rmtool` returns plain data (:class:`RMToolEnvironment`); :func:`translate_ltl` and
:func:`translate_boolean` turn the formulas into Spot's LTL and petriplan's Boolean syntax;
:func:`scenario_document` builds the scenario document and :func:`scenario_yaml` its text.
Every problem with the file raises :class:`InputError` naming the file and the field.
"""

from __future__ import annotations

import json
import math
import os
import re
import shlex
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np

from petriplan.errors import InputError

__all__ = [
    "MAX_RMTOOL_BYTES",
    "MISSION_CHOICES",
    "ImportedScenario",
    "RMToolEnvironment",
    "UntranslatableMission",
    "read_rmtool",
    "scenario_document",
    "scenario_yaml",
    "translate_boolean",
    "translate_ltl",
]

#: the largest RMTool file read (the toolbox's examples are below 300 kB)
MAX_RMTOOL_BYTES = 64 * 1024 * 1024
#: which of the file's missions a scenario gets (``auto``: the one the figure had selected, both
#: for an ``.env`` file, which does not say)
MISSION_CHOICES = ("auto", "boolean", "ltl", "none")
MissionChoice = Literal["auto", "boolean", "ltl", "none"]
MissionType = Literal["reachability", "boolean", "ltl"]

#: RMTool's cell radio buttons (figure tags) -> petriplan's decomposition methods
_GUI_DECOMPOSITIONS = {
    "triang": "triangular",
    "poly": "polytopal",
    "rect": "rectangular",
    "trapez": "trapezoidal",
}
_GUI_MISSIONS: dict[str, MissionType] = {
    "reach": "reachability",
    "boolean": "boolean",
    "ltl": "ltl",
}
_REQUIRED = ("frame_limits", "obstacles", "initial")


class UntranslatableMission(InputError):
    """An RMTool formula that has no faithful petriplan form (the scenario is imported
    without it)."""


@dataclass(frozen=True)
class RMToolEnvironment:
    """What an RMTool file describes, as plain data.

    ``regions`` are ``(k, 2)`` vertex arrays in the file's order (RMTool's ``y1 .. yn``);
    ``cells`` the decomposition's cells when the file has them.  ``mission_type`` and
    ``decomposition`` are the figure's choices (``None`` for an ``.env`` file)."""

    source: str
    kind: Literal["env", "rmt"]
    version: str
    workspace: tuple[float, float, float, float]  # xmin, ymin, xmax, ymax
    regions: tuple[np.ndarray, ...]
    robots: tuple[tuple[float, float], ...]
    formula: str | None = None
    bool_formula: str | None = None
    mission_type: MissionType | None = None
    decomposition: str | None = None
    cells: tuple[np.ndarray, ...] = ()


@dataclass
class ImportedScenario:
    """A scenario document built from an RMTool file: ``document`` (the scenario's keys),
    ``ltl`` (the LTL mission in Spot's syntax, for ``plan --ltl``: scenarios hold Boolean
    missions only), ``boolean`` (the ``spec``), and ``notes``: why a mission was left out."""

    document: dict[str, Any]
    ltl: str | None = None
    boolean: str | None = None
    notes: list[str] = field(default_factory=list)
    source: str = ""


# --------------------------------------------------------------------------------------------
# reading the MAT file


def _describe(v: Any) -> str:
    if isinstance(v, np.ndarray):
        return f"an array of shape {v.shape} ({v.dtype})"
    return f"{type(v).__name__} {v!r}"[:120]


def _load_mat(path: Path, source: str) -> dict[str, Any]:
    """``loadmat`` with every failure of a bad file turned into an :class:`InputError`."""
    from scipy.io import loadmat
    from scipy.io.matlab import matfile_version

    try:
        size = path.stat().st_size
    except OSError as exc:
        raise InputError(f"cannot read: {exc.strerror or exc}", source=source) from None
    if size > MAX_RMTOOL_BYTES:
        raise InputError(
            f"the file has {size:,} bytes, more than the {MAX_RMTOOL_BYTES:,} read", source=source
        )
    try:
        with open(path, "rb") as fh:
            major, minor = matfile_version(fh)
    except OSError as exc:
        raise InputError(f"cannot read: {exc.strerror or exc}", source=source) from None
    except Exception as exc:  # scipy's MatReadError, ValueError...: not a MAT file at all
        raise InputError(
            f"not an RMTool file: not a MATLAB MAT file ({exc or type(exc).__name__})",
            source=source,
        ) from None
    if major != 1:
        what = "MATLAB v4" if major == 0 else "MATLAB v7.3 (HDF5)" if major == 2 else f"{major}"
        raise InputError(
            f"unsupported RMTool file version: a {what} MAT file (RMTool saves MAT 5/7; "
            "save it again with MATLAB's -v7)",
            source=source,
        )
    try:
        return loadmat(path, squeeze_me=True, struct_as_record=False)
    except MemoryError:
        raise InputError("the MAT file claims arrays too large to read", source=source) from None
    except Exception as exc:  # truncated or corrupt: scipy raises many kinds
        raise InputError(
            f"cannot read the MAT file, truncated or corrupt ({type(exc).__name__}: {exc})"[:300],
            source=source,
        ) from None


def _gui_choice(figure: Any, tags: dict[str, Any]) -> Any:
    """The selected one among the figure's radio buttons ``tags`` (tag -> value), or None."""
    found = None
    for child in np.atleast_1d(getattr(figure, "children", np.empty(0))):
        props = getattr(child, "properties", None)
        tag = getattr(props, "Tag", None)
        value = getattr(props, "Value", 0)
        selected = isinstance(value, (int, float, np.number)) and value == 1
        if isinstance(tag, str) and tag in tags and selected:
            found = tags[tag]
    return found


def _find_struct(mat: dict[str, Any], source: str) -> tuple[Any, Literal["env", "rmt"], str, Any]:
    """The environment struct, the file's kind, its version text and the figure (or None)."""
    from scipy.io.matlab import mat_struct

    header = mat.get("__header__", b"")
    header_text = header.decode("latin-1", "replace") if isinstance(header, bytes) else ""
    mat_version = header_text.split(",")[0].strip() or "MAT 5"
    names = sorted(k for k in mat if not k.startswith("__"))
    if "data" in mat:
        if not isinstance(mat["data"], mat_struct):
            raise InputError(
                f"expected RMTool's environment struct, found {_describe(mat['data'])}",
                source=source,
                field="data",
            )
        return mat["data"], "env", mat_version, None
    figures = [k for k in names if k.startswith("hgS_")]
    if not names:
        raise InputError("the MAT file holds no variables (empty or truncated)", source=source)
    if not figures:
        raise InputError(
            "unsupported RMTool file version: neither an environment struct 'data' (.env) nor "
            f"a saved figure 'hgS_070000' (.rmt); variables found: {', '.join(names) or 'none'}",
            source=source,
        )
    key = figures[0]
    figure = mat[key]
    data = getattr(getattr(figure, "properties", None), "UserData", None)
    if not isinstance(figure, mat_struct) or not isinstance(data, mat_struct):
        raise InputError(
            f"unsupported RMTool file version: a figure '{key}' without RMTool's environment "
            "in its UserData",
            source=source,
        )
    return data, "rmt", f"{mat_version}, figure {key}", figure


def _number_array(v: Any, source: str, fld: str, what: str) -> np.ndarray:
    try:
        a = np.asarray(v, dtype=float)
    except (TypeError, ValueError):
        raise InputError(
            f"expected {what}, found {_describe(v)}", source=source, field=fld
        ) from None
    if not np.all(np.isfinite(a)):
        raise InputError(f"expected finite numbers in {what}", source=source, field=fld)
    return a


def _items(v: Any) -> list[Any]:
    """A MATLAB cell array (squeezed: an object array, or its one element) as a list."""
    if isinstance(v, np.ndarray) and v.dtype == object:
        return list(v.ravel())
    if isinstance(v, np.ndarray) and v.size == 0:
        return []
    return [v]


def _regions(v: Any, source: str) -> tuple[np.ndarray, ...]:
    out = []
    for i, item in enumerate(_items(v)):
        fld = f"data.obstacles{{{i + 1}}}"
        a = _number_array(item, source, fld, "a 2 x k matrix of vertices")
        if a.ndim != 2 or a.shape[0] != 2 or a.shape[1] < 3:
            raise InputError(
                f"expected a 2 x k matrix of vertices (k >= 3), found {_describe(item)}",
                source=source,
                field=fld,
            )
        pts = a.T
        if len(pts) > 3 and np.allclose(pts[0], pts[-1]):
            pts = pts[:-1]  # a closed outline
        out.append(pts)
    return tuple(out)


def _robots(v: Any, source: str) -> tuple[tuple[float, float], ...]:
    if isinstance(v, np.ndarray) and v.dtype != object and v.ndim == 2 and v.shape[0] == 2:
        items: list[Any] = list(v.T)  # a 2 x N matrix
    elif isinstance(v, np.ndarray) and v.dtype != object and v.shape == (2,):
        items = [v]  # one robot
    else:
        items = _items(v)
    out = []
    for i, item in enumerate(items):
        fld = f"data.initial{{{i + 1}}}"
        a = _number_array(item, source, fld, "a point [x y]")
        if a.size != 2:
            raise InputError(
                f"expected a point [x y], found {_describe(item)}", source=source, field=fld
            )
        out.append((float(a.ravel()[0]), float(a.ravel()[1])))
    if not out:
        raise InputError("the file has no robots", source=source, field="data.initial")
    return tuple(out)


def _workspace(v: Any, source: str) -> tuple[float, float, float, float]:
    a = _number_array(v, source, "data.frame_limits", "[xmin xmax ymin ymax]").ravel()
    if a.size != 4 or not (a[0] < a[1] and a[2] < a[3]):
        raise InputError(
            f"expected [xmin xmax ymin ymax] with xmin < xmax and ymin < ymax, found {a.tolist()}",
            source=source,
            field="data.frame_limits",
        )
    return (float(a[0]), float(a[2]), float(a[1]), float(a[3]))


def _text(data: Any, name: str, source: str) -> str | None:
    v = getattr(data, name, None)
    if v is None or (isinstance(v, np.ndarray) and v.size == 0):
        return None
    if not isinstance(v, str):
        raise InputError(
            f"expected a formula as text, found {_describe(v)}", source=source, field=f"data.{name}"
        )
    return v.strip() or None


def _cells(data: Any) -> tuple[np.ndarray, ...]:
    """RMTool's decomposition cells (``T.Vert``), or none when missing or not understood (they
    only hint at the decomposition)."""
    vert = getattr(getattr(data, "T", None), "Vert", None)
    if vert is None:
        return ()
    cells = []
    for item in _items(vert):
        try:
            a = np.asarray(item, dtype=float)
        except (TypeError, ValueError):
            return ()
        if a.ndim != 2 or a.shape[0] != 2 or a.shape[1] < 3 or not np.all(np.isfinite(a)):
            return ()
        cells.append(a.T)
    return tuple(cells)


def read_rmtool(path: str | os.PathLike[str]) -> RMToolEnvironment:
    """Read an RMTool ``.env`` file or ``.rmt`` saved figure.

    Parameters
    ----------
    path
        The file (its kind is found from its content, not its extension).

    Returns
    -------
    RMToolEnvironment
        The workspace, regions, robots, formulas and, for a figure, the chosen mission type and
        decomposition.

    Raises
    ------
    InputError
        For a file that is not a MAT file, is truncated or corrupt, of a version not understood
        ("unsupported RMTool file version ..."), or with a field of the wrong type.
    """
    source = str(path)
    mat = _load_mat(Path(path), source)
    data, kind, version, figure = _find_struct(mat, source)
    missing = [f for f in _REQUIRED if f not in data._fieldnames]
    if missing:
        raise InputError(
            f"unsupported RMTool file version: its environment has no field "
            f"{', '.join(repr(m) for m in missing)} (fields found: {', '.join(data._fieldnames)})",
            source=source,
            field="data",
        )
    return RMToolEnvironment(
        source=source,
        kind=kind,
        version=version,
        workspace=_workspace(data.frame_limits, source),
        regions=_regions(data.obstacles, source),
        robots=_robots(data.initial, source),
        formula=_text(data, "formula", source),
        bool_formula=_text(data, "Bool_formula", source),
        mission_type=_gui_choice(figure, _GUI_MISSIONS) if figure is not None else None,
        decomposition=_gui_choice(figure, _GUI_DECOMPOSITIONS) if figure is not None else None,
        cells=_cells(data),
    )


# --------------------------------------------------------------------------------------------
# formulas

_LTL_TOKEN = re.compile(
    r"\s*(?:(?P<atom>y\d+)|(?P<const>true|false)|(?P<op><->|->|&&|\|\||\[\]|<>|[!&|()UVRFGX]))"
)
_BINARY_BOOL = {"&": "&", "&&": "&", "|": "|", "||": "|", "->": "->", "<->": "<->"}
_BINARY_TEMPORAL = {"U": "U", "R": "R", "V": "R"}
_UNARY = {"!": "!", "F": "F", "<>": "F", "G": "G", "[]": "G", "X": "X"}


def _ltl_tokens(text: str) -> list[tuple[str, str, int]]:
    """(kind, text, column) of each token of RMTool's LTL syntax."""
    out, pos = [], 0
    while pos < len(text):
        if text[pos:].strip() == "":
            break
        m = _LTL_TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            col = pos + len(text[pos:]) - len(text[pos:].lstrip()) + 1
            bad = text[col - 1 : col + 5].split()[0] if text[col - 1 :].strip() else text[col - 1]
            hint = " (RMTool's LTL propositions are y1, y2, ...)" if bad[:1] == "Y" else ""
            raise UntranslatableMission(f"unexpected '{bad}' at column {col}{hint}")
        kind = m.lastgroup or "op"
        out.append((kind, m.group(kind), m.start(kind) + 1))
        pos = m.end()
    return out


def _has(n: int, letter: str) -> str:
    if n == 0:
        return "the file has no regions"
    return f"the file has {letter}1" if n == 1 else f"the file has {letter}1 .. {letter}{n}"


class _LtlParser:
    """ltl2ba's grammar: formula = level0 {(& | -> <->) level0}; level0 = factor {(U R) factor};
    factor = ( formula ) | unary factor | atom.  Nodes are tuples ``(op, *children)``."""

    def __init__(self, text: str, names: Sequence[str | None]):
        self.tokens = _ltl_tokens(text)
        self.i = 0
        self.names = names

    def peek(self) -> tuple[str, str, int] | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self) -> tuple[str, str, int]:
        tok = self.peek()
        if tok is None:
            raise UntranslatableMission("the formula ends too early")
        self.i += 1
        return tok

    def formula(self) -> tuple:
        node = self.level0()
        while (tok := self.peek()) is not None and tok[1] in _BINARY_BOOL:
            self.take()
            node = (_BINARY_BOOL[tok[1]], node, self.level0())
        return node

    def level0(self) -> tuple:
        node = self.factor()
        while (tok := self.peek()) is not None and tok[1] in _BINARY_TEMPORAL:
            self.take()
            node = (_BINARY_TEMPORAL[tok[1]], node, self.factor())
        return node

    def factor(self) -> tuple:
        kind, text, col = self.take()
        if text == "(":
            node = self.formula()
            if self.take()[1] != ")":
                raise UntranslatableMission(f"the '(' at column {col} is not closed")
            return node
        if text in _UNARY:
            return (_UNARY[text], self.factor())
        if kind == "const":
            return ("const", text)
        if kind == "atom":
            index = int(text[1:])
            if not 1 <= index <= len(self.names):
                raise UntranslatableMission(
                    f"'{text}' at column {col} names no region ({_has(len(self.names), 'y')})"
                )
            name = self.names[index - 1]
            return ("const", "false") if name is None else ("atom", name)
        raise UntranslatableMission(f"unexpected '{text}' at column {col}")


def _spot_text(node: tuple, parent: str | None = None) -> str:
    """Spot's syntax of a parsed node: binary operands in parentheses (RMTool's precedence is
    not Spot's), chains of one ``&`` or ``|`` flat."""
    from petriplan.spec.ltl import needs_quotes

    op = node[0]
    if op == "atom":
        return f'"{node[1]}"' if needs_quotes(node[1]) else node[1]
    if op == "const":
        return node[1]
    if len(node) == 2:
        inner = _spot_text(node[1], op)
        sep = "" if op == "!" else " "
        return f"{op}{sep}{inner}"
    left = _spot_text(node[1], op if op in "&|" else "binary")
    right = _spot_text(node[2], "binary")
    text = f"{left} {op} {right}"
    if parent is None or (parent == op and op in "&|"):
        return text
    return f"({text})"


def translate_ltl(text: str, names: Sequence[str], false_names: Iterable[str] = ()) -> str:
    """RMTool's LTL formula in Spot's syntax over region ``names`` (``y{i}`` -> ``names[i-1]``).

    ``false_names`` are regions made obstacles: their propositions become ``false``.  Raises
    :class:`UntranslatableMission` saying what is wrong (a syntax error, a region that does not
    exist)."""
    gone = set(false_names)
    parser = _LtlParser(text, [None if n in gone else n for n in names])
    if not parser.tokens:
        raise UntranslatableMission("the formula is empty")
    node = parser.formula()
    if (tok := parser.peek()) is not None:
        raise UntranslatableMission(f"unexpected '{tok[1]}' at column {tok[2]}")
    return _spot_text(_fold(node))


def _fold(node: tuple) -> tuple:
    """``node`` with the constants (of obstacles) folded under ``!``, ``&``, ``|``, F, G, X."""
    if node[0] in ("atom", "const"):
        return node
    kids = [_fold(k) for k in node[1:]]
    consts = [k[1] if k[0] == "const" else None for k in kids]
    if node[0] == "!" and consts[0] is not None:
        return ("const", "false" if consts[0] == "true" else "true")
    if node[0] in ("F", "G", "X") and consts[0] is not None:
        return kids[0]  # on infinite words F c = G c = X c = c
    if node[0] in ("&", "|"):
        absorbing, neutral = ("false", "true") if node[0] == "&" else ("true", "false")
        if absorbing in consts:
            return ("const", absorbing)
        if consts[0] == neutral:
            return kids[1]
        if consts[1] == neutral:
            return kids[0]
    return (node[0], *kids)


_BOOL_LITERAL = re.compile(r"(!?)([yY])(\d+)")


def translate_boolean(text: str, names: Sequence[str], false_names: Iterable[str] = ()) -> str:
    """RMTool's Boolean formula (CNF; ``Yi``: region i on the trajectory, ``yi``: in the final
    state) in petriplan's syntax (``R`` and ``final(R)``).

    ``false_names`` are regions made obstacles (never occupied): their literals are false.
    Raises :class:`UntranslatableMission` for a formula RMTool itself would not read as CNF, a
    region that does not exist, or a clause left empty (always false) by the obstacles."""
    gone = set(false_names)
    flat = text.replace(" ", "").replace("'", "")
    bad = sorted(set(flat) - set("!&|()Yy0123456789"))
    if bad:
        raise UntranslatableMission(
            f"unexpected '{bad[0]}': RMTool's Boolean formulas use y1, Y1, ..., !, &, |, ( and )"
        )
    clauses = []
    for piece in flat.split("&"):
        if piece.count("(") != piece.count(")") or "!(" in piece:
            raise UntranslatableMission(
                f"'{piece}' is not a clause: RMTool reads Boolean formulas in conjunctive normal "
                "form, a conjunction of disjunctions of literals"
            )
        literals, satisfied = [], False
        for lit in piece.replace("(", "").replace(")", "").split("|"):
            m = _BOOL_LITERAL.fullmatch(lit)
            if m is None:
                raise UntranslatableMission(f"'{lit}' is not a literal such as y1, !Y2")
            neg, letter, index = m.group(1), m.group(2), int(m.group(3))
            if not 1 <= index <= len(names):
                raise UntranslatableMission(
                    f"'{letter}{index}' names no region ({_has(len(names), letter)})"
                )
            name = names[index - 1]
            if name in gone:  # never occupied: the literal is false, its negation true
                satisfied = satisfied or bool(neg)
                continue
            atom = name if letter == "Y" else f"final({name})"
            literals.append(f"{neg}{atom}")
        if satisfied:
            continue
        if not literals:
            raise UntranslatableMission(f"the clause '{piece}' only names obstacles: it is false")
        clauses.append(literals[0] if len(literals) == 1 else f"({' | '.join(literals)})")
    return " & ".join(clauses) if clauses else "true"


# --------------------------------------------------------------------------------------------
# the scenario document


def _num(v: float) -> int | float:
    """A coordinate as the document writes it: whole numbers as integers, else 6 decimals."""
    r = round(float(v), 6)
    if r == 0:
        return 0
    return int(r) if r.is_integer() and abs(r) < 2**53 else r


def _region_entry(pts: np.ndarray) -> Any:
    """``{box: [xmin, ymin, xmax, ymax]}`` for an axis-aligned rectangle, else the polygon."""
    xs, ys = np.unique(pts[:, 0]), np.unique(pts[:, 1])
    corners = {(float(x), float(y)) for x, y in pts}
    if len(pts) == 4 and len(xs) == 2 and len(ys) == 2 and len(corners) == 4:
        return {"box": [_num(xs[0]), _num(ys[0]), _num(xs[1]), _num(ys[1])]}
    return [[_num(x), _num(y)] for x, y in pts]


def _square_side(cells: Sequence[np.ndarray]) -> float | None:
    """The side of the cells when they are all equal axis-aligned squares, else None."""
    sides = set()
    for c in cells:
        box = _region_entry(c)
        if not isinstance(box, dict):
            return None
        x0, y0, x1, y1 = box["box"]
        if not math.isclose(x1 - x0, y1 - y0, rel_tol=1e-9):
            return None
        sides.add(round(x1 - x0, 9))
    return sides.pop() if len(sides) == 1 else None


def _decomposition(env: RMToolEnvironment) -> dict[str, Any] | None:
    side = _square_side(env.cells) if env.cells else None
    if side is not None:
        return {"method": "rectangular", "cell_size": _num(side)}
    if env.decomposition is not None:
        return {"method": env.decomposition}
    if env.cells and all(len(c) == 3 for c in env.cells):
        return {"method": "triangular"}
    return None


def _wanted(env: RMToolEnvironment, mission: MissionChoice, notes: list[str]) -> set[str]:
    """Which formulas to translate: 'ltl', 'boolean'."""
    if mission == "none":
        return set()
    if mission != "auto":
        return {mission}
    if env.mission_type == "reachability":
        notes.append(
            "the figure's mission is reachability (each robot to a point): petriplan missions "
            "name regions, so the scenario has no mission"
        )
        return set()
    if env.mission_type is not None:
        return {env.mission_type}
    return {"ltl", "boolean"}


def _translate(
    env: RMToolEnvironment,
    wanted: set[str],
    names: Sequence[str],
    obstacles: Sequence[str],
    notes: list[str],
) -> tuple[str | None, str | None]:
    ltl = boolean = None
    for kind, text, fn in (
        ("ltl", env.formula, translate_ltl),
        ("boolean", env.bool_formula, translate_boolean),
    ):
        label = "LTL formula" if kind == "ltl" else "Boolean formula"
        if kind not in wanted:
            continue
        if text is None:
            if len(wanted) == 1:
                notes.append(f"the file has no {label}")
            continue
        try:
            out = fn(text, names, obstacles)
        except UntranslatableMission as exc:
            notes.append(f"RMTool's {label} {text!r} is not imported: {exc.message}")
            continue
        if kind == "ltl":
            ltl = out
        else:
            boolean = out
    return ltl, boolean


def scenario_document(
    env: RMToolEnvironment,
    *,
    name: str,
    mission: MissionChoice = "auto",
    prefix: str = "y",
    obstacles: Sequence[str] = (),
) -> ImportedScenario:
    """The petriplan scenario of an RMTool environment.

    Parameters
    ----------
    env
        What :func:`read_rmtool` read.
    name
        The scenario's name.
    mission
        Which formulas to import (:data:`MISSION_CHOICES`): ``auto`` takes the figure's mission
        type (both formulas for an ``.env`` file, which does not say).
    prefix
        Region ``i`` is called ``{prefix}{i}`` (RMTool's ``y1 .. yn`` by default).
    obstacles
        Regions made real obstacles (removed from the regions; in the formulas they are never
        occupied).

    Returns
    -------
    ImportedScenario
        The document (workspace, obstacles, regions, robots, spec, decomposition), the LTL
        mission and the notes on missions left out.

    Raises
    ------
    InputError
        For a prefix that makes no region names or an obstacle that is not a region.
    """
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", prefix):
        raise InputError(
            f"expected a prefix of letters, digits and _, found {prefix!r}", field="--prefix"
        )
    names = [f"{prefix}{i + 1}" for i in range(len(env.regions))]
    for ob in obstacles:
        if ob not in names:
            raise InputError(
                f"{ob!r} is not a region of the file ({', '.join(names) or 'it has none'})",
                field="--obstacle",
            )
    notes: list[str] = []
    ltl, boolean = _translate(env, _wanted(env, mission, notes), names, obstacles, notes)
    xmin, ymin, xmax, ymax = env.workspace
    doc: dict[str, Any] = {"name": name, "workspace": [_num(v) for v in (xmin, ymin, xmax, ymax)]}
    dec = _decomposition(env)
    if dec is not None:
        doc["decomposition"] = dec
    by_name = dict(zip(names, env.regions, strict=True))
    if obstacles:
        doc["obstacles"] = [_region_entry(by_name[ob]) for ob in obstacles]
    doc["regions"] = {n: _region_entry(p) for n, p in by_name.items() if n not in obstacles}
    doc["robots"] = [[_num(x), _num(y)] for x, y in env.robots]
    if boolean is not None:
        doc["spec"] = boolean
    return ImportedScenario(doc, ltl=ltl, boolean=boolean, notes=notes, source=env.source)


_PLAIN = re.compile(r"[A-Za-z_][A-Za-z0-9_.-]*")
_YAML_WORDS = {"true", "false", "yes", "no", "on", "off", "null", "y", "n", "nan", "inf"}


def _flow(v: Any) -> str:
    """A value in YAML's flow style (numbers, lists, ``{box: ...}``, text as JSON strings)."""
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_flow(x) for x in v) + "]"
    if isinstance(v, str):
        plain = _PLAIN.fullmatch(v) and v.lower() not in _YAML_WORDS
        return v if plain else json.dumps(v)
    return repr(v)


def scenario_yaml(imported: ImportedScenario, scenario_path: str = "scenario.yaml") -> str:
    """The scenario's YAML text: a header comment saying where it came from (and the LTL
    mission as a ``petriplan plan ... --ltl`` line), then the document."""
    doc = imported.document
    lines = [f"# Imported from RMTool's {Path(imported.source).name} by petriplan import-rmtool."]
    if imported.ltl is not None:
        lines += [
            "# RMTool's LTL mission (a scenario's spec is Boolean; plan the LTL one with):",
            "#",
            f"#   petriplan plan {shlex.quote(scenario_path)} --ltl {shlex.quote(imported.ltl)}",
        ]
    for note in imported.notes:
        lines.append(f"# Note: {note}")
    for key in ("name", "workspace", "decomposition"):
        if key in doc:
            lines.append(f"{key}: {_flow(doc[key])}")
    if "obstacles" in doc:
        lines.append("obstacles:")
        lines += [f"  - {_flow(o)}" for o in doc["obstacles"]]
    lines.append("regions:" if doc["regions"] else "regions: {}")
    lines += [f"  {n}: {_flow(r)}" for n, r in doc["regions"].items()]
    lines.append("robots:")
    lines += [f"  - {_flow(r)}" for r in doc["robots"]]
    if "spec" in doc:
        lines.append(f"spec: {_flow(doc['spec'])}")
    return "\n".join(lines) + "\n"
