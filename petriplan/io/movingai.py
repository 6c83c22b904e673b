"""MovingAI grid benchmarks (N. Sturtevant, movingai.com): ``.map`` grids and ``.scen`` agents.

A ``.map`` file is four header lines and the grid::

    type octile
    height H
    width W
    map
    <H lines of W characters>

``.``, ``G`` (passable terrain) and ``S`` (swamp, passable) are free cells; ``@``, ``O`` (out
of bounds), ``T`` (trees) and ``W`` (water, which MovingAI lets only water cells enter) are
blocked.  Every free cell is one unit cell; two free cells sharing a side are neighbours (a
4-neighbour grid: diagonal moves of the octile type are not used).  Cells are numbered row by row
from the map's first line; the centre of the cell in column ``x`` and row ``y`` is
``(x + 0.5, y + 0.5)`` (rows counted from the first line, so y grows downwards).

A ``.scen`` file is an optional ``version`` line and one agent a line, tab- or space-separated::

    bucket  map  width  height  start_x  start_y  goal_x  goal_y  optimal_length

with ``x`` the column and ``y`` the row, 0-based from the top-left corner.

Readers raise :class:`~petriplan.errors.ScenarioError` naming the file, the line and what is
wrong.  They return plain data (:class:`GridMap`: the free-cell mask; :class:`MovingAIScenario`:
the agents' positions); :class:`petriplan.petri.grid.Grid` numbers the free cells and turns a grid
and a team into the Petri net of the seed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from petriplan.errors import InputError, ScenarioError
from petriplan.files.documents import read_document
from petriplan.files.text import read_text
from petriplan.petri.grid import Grid

__all__ = [
    "FREE_CHARS",
    "BLOCKED_CHARS",
    "GridMap",
    "MovingAIScenario",
    "parse_map",
    "read_map",
    "parse_scen",
    "read_scen",
    "check_scen",
    "read_clauses",
    "select_agents",
]

FREE_CHARS = frozenset(".GS")
BLOCKED_CHARS = frozenset("@OTW")
_FREE_BYTES = np.frombuffer("".join(sorted(FREE_CHARS)).encode("ascii"), dtype=np.uint8)


@dataclass(frozen=True, eq=False)
class GridMap:
    """The grid of a ``.map`` file.

    Parameters
    ----------
    name
        The map's name (its file name by default).
    free
        (H, W) bool, ``free[row, column]``, row 0 = the map's first line.
    source
        The file it was read from, if any.
    """

    name: str
    free: NDArray[np.bool_]
    source: str | None = None

    @property
    def height(self) -> int:
        return int(self.free.shape[0])

    @property
    def width(self) -> int:
        return int(self.free.shape[1])

    @property
    def n_cells(self) -> int:
        """The number of free cells."""
        return int(self.free.sum())


@dataclass(frozen=True, eq=False)
class MovingAIScenario:
    """The agents of a ``.scen`` file (arrays in file order)."""

    source: str | None
    map_name: np.ndarray  # (n,) str
    width: np.ndarray  # (n,) int
    height: np.ndarray  # (n,) int
    start_xy: np.ndarray  # (n, 2) int: column, row
    goal_xy: np.ndarray  # (n, 2) int
    optimal_length: np.ndarray  # (n,) float
    lines: np.ndarray  # (n,) 1-based line numbers
    buckets: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))

    @property
    def n_agents(self) -> int:
        return int(len(self.lines))


def _int(text: str, source: str | None, line: int, what: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise ScenarioError(
            f"{what} must be a whole number, found {text!r}", source=source, line=line
        ) from None


def parse_map(text: str, source: str | None = None, name: str | None = None) -> GridMap:
    """Parse the text of a ``.map`` file."""
    lines = text.splitlines()
    header = {}
    i = 0
    expect = ("type", "height", "width")
    while i < len(lines) and lines[i].strip().lower() != "map":
        raw = lines[i].strip()
        i += 1
        if not raw:
            continue
        parts = raw.split()
        key = parts[0].lower()
        if key not in expect or len(parts) != 2:
            raise ScenarioError(
                f"expected a header line 'type T', 'height H', 'width W' or 'map', found {raw!r}",
                source=source,
                line=i,
            )
        header[key] = (parts[1], i)
    if i == len(lines):
        raise ScenarioError("no 'map' line: not a MovingAI .map file", source=source)
    for key in ("height", "width"):
        if key not in header:
            raise ScenarioError(f"the header has no '{key}' line", source=source)
    h = _int(header["height"][0], source, header["height"][1], "height")
    w = _int(header["width"][0], source, header["width"][1], "width")
    if h < 1 or w < 1:
        raise ScenarioError(f"the grid must be at least 1 x 1, not {h} x {w}", source=source)
    first = i + 1  # 0-based index of the first grid line
    grid_lines = lines[first:]
    while grid_lines and not grid_lines[-1].strip():
        grid_lines.pop()
    if len(grid_lines) != h:
        raise ScenarioError(
            f"the header says height {h}, but {len(grid_lines)} grid lines follow",
            source=source,
            line=first + min(len(grid_lines), h) + 1,
        )
    free = np.zeros((h, w), dtype=bool)
    allowed = FREE_CHARS | BLOCKED_CHARS
    for r, row in enumerate(grid_lines):
        row = row.rstrip("\r")
        lineno = first + r + 1
        if len(row) != w:
            raise ScenarioError(
                f"row {r} has {len(row)} characters, the header says width {w}",
                source=source,
                line=lineno,
            )
        bad = set(row) - allowed
        if bad:
            ch = min(bad)
            raise ScenarioError(
                f"unknown map character {ch!r} at column {row.index(ch)} of row {r} "
                f"(free: {''.join(sorted(FREE_CHARS))}; blocked: {''.join(sorted(BLOCKED_CHARS))})",
                source=source,
                line=lineno,
            )
        free[r] = np.isin(np.frombuffer(row.encode("ascii"), dtype=np.uint8), _FREE_BYTES)
    if not free.any():
        raise ScenarioError("the map has no free cell", source=source)
    free.setflags(write=False)
    if name is None:
        name = Path(source).name if source else "map"
    return GridMap(name, free, source)


def read_map(path: str | Path) -> GridMap:
    """Read a ``.map`` file; raises :class:`ScenarioError` naming the file and the line."""
    return parse_map(read_text(path, ScenarioError, encoding="ascii"), str(path))


def parse_scen(
    text: str, source: str | None = None, grid: GridMap | None = None
) -> MovingAIScenario:
    """Parse the text of a ``.scen`` file; with ``grid``, check every agent against it (size,
    starts and goals inside the grid and on free cells)."""
    rows: list[tuple[int, list[int | str], float]] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if line.lower().startswith("version"):
            if rows:
                raise ScenarioError("a 'version' line after the agents", source=source, line=lineno)
            continue
        parts = line.split("\t") if "\t" in line else line.split()
        parts = [p.strip() for p in parts if p.strip() != ""]
        if len(parts) != 9:
            raise ScenarioError(
                f"expected 9 fields (bucket map width height start_x start_y goal_x goal_y "
                f"optimal_length), found {len(parts)}",
                source=source,
                line=lineno,
            )
        names = ("bucket", None, "width", "height", "start_x", "start_y", "goal_x", "goal_y")
        vals: list[int | str] = []
        for j, what in enumerate(names):
            vals.append(parts[j] if what is None else _int(parts[j], source, lineno, what))
        try:
            opt = float(parts[8])
        except ValueError:
            raise ScenarioError(
                f"optimal_length must be a number, found {parts[8]!r}", source=source, line=lineno
            ) from None
        rows.append((lineno, vals, opt))
    if not rows:
        raise ScenarioError("no agents in the scenario file", source=source)
    lines = np.array([r[0] for r in rows], dtype=np.int64)
    buckets = np.array([r[1][0] for r in rows], dtype=np.int64)
    map_name = np.array([r[1][1] for r in rows])
    width = np.array([r[1][2] for r in rows], dtype=np.int64)
    height = np.array([r[1][3] for r in rows], dtype=np.int64)
    start = np.array([[r[1][4], r[1][5]] for r in rows], dtype=np.int64)
    goal = np.array([[r[1][6], r[1][7]] for r in rows], dtype=np.int64)
    optimal = np.array([r[2] for r in rows], dtype=float)
    scen = MovingAIScenario(source, map_name, width, height, start, goal, optimal, lines, buckets)
    if grid is not None:
        check_scen(scen, grid)
    return scen


def check_scen(scen: MovingAIScenario, grid: GridMap) -> None:
    """Raise :class:`ScenarioError` at the first agent that does not fit ``grid``."""
    src = scen.source
    bad = np.flatnonzero((scen.width != grid.width) | (scen.height != grid.height))
    if len(bad):
        i = int(bad[0])
        raise ScenarioError(
            f"the agent's map is {scen.width[i]} x {scen.height[i]} (width x height), but "
            f"{grid.name} is {grid.width} x {grid.height}",
            source=src,
            line=int(scen.lines[i]),
        )
    for what, xy in (("start", scen.start_xy), ("goal", scen.goal_xy)):
        for i in np.flatnonzero(~_free_at(grid, xy))[:1]:
            x, y = (int(v) for v in xy[i])
            inside = 0 <= x < grid.width and 0 <= y < grid.height
            why = "is a blocked cell" if inside else "is outside the map"
            raise ScenarioError(
                f"the {what} (x={x}, y={y}) {why} of {grid.name}",
                source=src,
                line=int(scen.lines[i]),
            )


def _free_at(grid: GridMap, xy: np.ndarray) -> NDArray[np.bool_]:
    """Whether every integer position ``[x, y]`` (column, row) is a free cell of ``grid``."""
    x, y = xy[:, 0], xy[:, 1]
    inside = (x >= 0) & (x < grid.width) & (y >= 0) & (y < grid.height)
    free = np.zeros(len(xy), dtype=bool)
    free[inside] = grid.free[y[inside], x[inside]]
    return free


def read_scen(path: str | Path, grid: GridMap | None = None) -> MovingAIScenario:
    """Read a ``.scen`` file (see :func:`parse_scen`)."""
    return parse_scen(read_text(path, ScenarioError), str(path), grid)


def read_clauses(path: str | Path, grid: GridMap | None = None) -> list[NDArray[np.int64]]:
    """Goal clauses from a JSON file ``[[[x, y], ...], ...]``: one (n, 2) array of positions
    ``[x, y]`` (column, row) a clause.

    Parameters
    ----------
    path
        The JSON file: a non-empty list of clauses, each a non-empty list of ``[x, y]`` whole
        numbers.
    grid
        When given, every position must be a free cell of it.

    Raises
    ------
    InputError
        Naming the file and the field (``[j][i]``) of the first bad entry.
    """
    source = str(path)
    data, _ = read_document(path, kind="json")
    if not isinstance(data, list) or not data:
        raise InputError("expected a non-empty list of clauses", source=source)
    clauses = []
    for j, clause in enumerate(data):
        if not isinstance(clause, list) or not clause:
            raise InputError(
                "expected a non-empty list of [x, y] cells", source=source, field=f"[{j}]"
            )
        for i, xy in enumerate(clause):
            ok = (
                isinstance(xy, list)
                and len(xy) == 2
                and all(isinstance(v, int) and not isinstance(v, bool) for v in xy)
            )
            if not ok:
                raise InputError(
                    f"expected [x, y] whole numbers, found {xy!r}",
                    source=source,
                    field=f"[{j}][{i}]",
                )
            x, y = xy
            if grid is not None and not (
                0 <= x < grid.width and 0 <= y < grid.height and grid.free[y, x]
            ):
                raise InputError(
                    f"(x={x}, y={y}) is not a free cell of {grid.name}",
                    source=source,
                    field=f"[{j}][{i}]",
                )
        clauses.append(np.array(clause, dtype=np.int64).reshape(-1, 2))
    return clauses


def _first_duplicate(cells: np.ndarray) -> tuple[int, int] | None:
    order = np.argsort(cells, kind="stable")
    s = cells[order]
    dup = np.flatnonzero(s[1:] == s[:-1])
    if not len(dup):
        return None
    a, b = order[dup[0]], order[dup[0] + 1]
    return int(min(a, b)), int(max(a, b))


def select_agents(
    scen: MovingAIScenario,
    grid: GridMap,
    n: int,
    *,
    seed: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``(start_cells, goal_cells)`` of ``n`` agents, numbered as the cells of
    ``Grid(grid.free)`` (:class:`petriplan.petri.grid.Grid`: row by row).

    Without ``seed``: the first ``n`` agents of the file; their starts must be distinct cells and
    so must their goals (one robot a cell), else :class:`ScenarioError` names both lines.  With
    ``seed`` (the protocol of arXiv 2506.04881): ``n`` distinct starts drawn from the file's
    distinct starts and, independently, ``n`` distinct goals from its distinct goals, by a
    ``numpy.random.default_rng(seed)``; when the file has fewer than ``n``, the draw continues
    among the map's other free cells of the same connected part.  Goals are anonymous: any
    robot may take any goal.
    """
    if n < 1:
        raise InputError(f"the number of agents must be >= 1, not {n}", field="agents")
    check_scen(scen, grid)
    cells = Grid(grid.free)
    starts = cells.cells_at(scen.start_xy)
    goals = cells.cells_at(scen.goal_xy)
    if seed is None:
        if n > scen.n_agents:
            raise ScenarioError(
                f"{n} agents requested, but the file has {scen.n_agents} "
                "(use `seed` to draw more among the free cells)",
                source=scen.source,
            )
        starts, goals = starts[:n], goals[:n]
        for what, chosen in (("start", starts), ("goal", goals)):
            d = _first_duplicate(chosen)
            if d is not None:
                a, b = d
                raise ScenarioError(
                    f"agents on lines {scen.lines[a]} and {scen.lines[b]} have the same {what} "
                    f"cell (x={scen.start_xy[a][0] if what == 'start' else scen.goal_xy[a][0]}, "
                    f"y={scen.start_xy[a][1] if what == 'start' else scen.goal_xy[a][1]}); "
                    "with unit-capacity cells every robot needs its own",
                    source=scen.source,
                    line=int(scen.lines[b]),
                )
        return starts.copy(), goals.copy()
    rng = np.random.default_rng(seed)
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    p = cells.pairs
    g = coo_matrix((np.ones(len(p)), (p[:, 0], p[:, 1])), shape=(cells.n_cells,) * 2)
    _, comp = connected_components(g, directed=False)
    # the connected part holding most of the file's agents
    part = int(np.bincount(comp[starts]).argmax())
    in_part = comp == part

    def draw(pool: np.ndarray) -> np.ndarray:
        pool = np.unique(pool[in_part[pool]])
        if n <= len(pool):
            return rng.choice(pool, n, replace=False)
        rest = np.setdiff1d(np.flatnonzero(in_part), pool)
        if n > len(pool) + len(rest):
            raise InputError(
                f"{n} agents do not fit in the {len(pool) + len(rest)} free cells of the map's "
                "connected part",
                field="agents",
            )
        return np.concatenate(
            [rng.permutation(pool), rng.choice(rest, n - len(pool), replace=False)]
        )

    return draw(starts), draw(goals)
