"""An independent checker of synchronised multi-robot plans under hard collision avoidance.

A plan is one run per robot: the cell it occupies at every synchronised step, all runs of the
same length.  :func:`check_runs` judges runs on any cell graph, :func:`check_grid_paths` judges
coordinate paths on a grid of unit cells (as written by ``petriplan movingai``).  Each returns a
:class:`ConflictVerdict` listing every problem found (up to a cap), of these kinds:

``shape``   runs of unequal length, no steps, a wrong number of robots
``cell``    a cell number that is not a cell of the graph / a point that is not a cell centre,
            outside the grid or on a blocked cell
``move``    two consecutive cells of a run that are neither equal nor neighbours
``vertex``  two robots in the same cell at the same step
``swap``    two robots exchanging cells across an edge in one step
``start``   a run that does not begin at its robot's start
``goal``    final cells that are not the goals (as a set when goals are anonymous, robot by
            robot when ordered), or a goal clause no robot ends in

Following (a robot entering a cell in the step its occupant leaves it) and rotations along
cycles of three or more cells are allowed, as in the usual MAPF semantics.  Only numpy is used:
the checker shares no code with the planners it judges.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

__all__ = ["Conflict", "ConflictVerdict", "check_runs", "check_grid_paths"]

IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]
#: how a cell is named in messages
Describe = Callable[[Any], str]
#: which moves ``a[i] -> b[i]`` join neighbours
MoveOk = Callable[[IntArray, IntArray], BoolArray]
#: the details of one problem: (message, step[, robots[, cells]])
Problem = tuple[Any, ...]


@dataclass(frozen=True)
class Conflict:
    kind: str
    message: str
    step: int | None = None
    robots: tuple[int, ...] = ()
    cells: tuple[int, ...] = ()


@dataclass(frozen=True)
class ConflictVerdict:
    ok: bool
    problems: tuple[Conflict, ...]
    n_robots: int
    n_steps: int
    #: problem counts by kind (complete even when ``problems`` was capped)
    counts: dict[str, int]

    def summary(self, limit: int = 5) -> str:
        if self.ok:
            return (
                f"no conflict: {self.n_robots} robots, {self.n_steps} steps, every move "
                "between neighbours, starts and goals as given"
            )
        shown = "; ".join(p.message for p in self.problems[:limit])
        total = sum(self.counts.values())
        more = f" (and {total - limit} more)" if total > limit else ""
        return f"{total} problem(s): {shown}{more}"


class _Collector:
    def __init__(self, cap: int):
        self.cap = cap
        self.items: list[Conflict] = []
        self.counts: dict[str, int] = {}

    def add(
        self,
        kind: str,
        message: str,
        step: Any = None,
        robots: Sequence[Any] = (),
        cells: Sequence[Any] = (),
    ) -> None:
        self.counts[kind] = self.counts.get(kind, 0) + 1
        if len(self.items) < self.cap:
            step = None if step is None else int(step)
            self.items.append(
                Conflict(
                    kind, message, step, tuple(int(r) for r in robots), tuple(int(c) for c in cells)
                )
            )

    def room(self) -> int:
        return max(0, self.cap - len(self.items))

    def count(self, kind: str, extra: int) -> None:
        """Count ``extra`` problems of ``kind`` whose details are not stored."""
        if extra > 0:
            self.counts[kind] = self.counts.get(kind, 0) + extra

    def bulk(self, kind: str, indices: npt.NDArray[Any], make: Callable[[Any], Problem]) -> None:
        """Record the problems at ``indices``: details for as many as the cap allows."""
        shown = indices[: self.room()]
        for i in shown:
            self.add(kind, *make(i))
        self.count(kind, len(indices) - len(shown))

    def verdict(self, n: int, k: int) -> ConflictVerdict:
        return ConflictVerdict(not self.counts, tuple(self.items), n, k, dict(self.counts))


def _neighbour_keys(n_cells: int, src: npt.ArrayLike, dst: npt.ArrayLike) -> IntArray:
    keys = np.asarray(src, dtype=np.int64) * n_cells + np.asarray(dst, dtype=np.int64)
    return np.unique(keys)


def _check_vertices(runs: IntArray, out: _Collector, describe: Describe) -> None:
    """Vertex conflicts: two robots in one cell at one step (the cells of every step sorted)."""
    order = np.argsort(runs, axis=0, kind="stable")
    srt = np.take_along_axis(runs, order, axis=0)
    dup_r, dup_t = np.nonzero(srt[1:] == srt[:-1])

    def vertex(i: int) -> Problem:
        r, t = dup_r[i], dup_t[i]
        a, b, c = order[r, t], order[r + 1, t], srt[r, t]
        return f"step {t}: robots {a} and {b} are both in {describe(c)}", t, (a, b), (c,)

    out.bulk("vertex", np.arange(len(dup_r)), vertex)


def _check_moves(
    runs: IntArray, out: _Collector, n_cells: int, is_move_ok: MoveOk, describe: Describe
) -> None:
    """Moves between cells that are not neighbours, and swaps: a move (t, a -> b) whose reverse
    (t, b -> a) is also made."""
    prev, nxt = runs[:, :-1], runs[:, 1:]
    moved_r, moved_t = np.nonzero(prev != nxt)
    a, b = prev[moved_r, moved_t], nxt[moved_r, moved_t]
    ok = is_move_ok(a, b) if len(a) else np.zeros(0, dtype=bool)

    def jump(i: int) -> Problem:
        r, t = moved_r[i], moved_t[i] + 1
        return (
            f"step {t}: robot {r} jumps from {describe(a[i])} to {describe(b[i])}, "
            "which are not neighbours",
            t,
            (r,),
            (a[i], b[i]),
        )

    out.bulk("move", np.flatnonzero(~ok), jump)
    step = moved_t.astype(np.int64)
    key = (step * n_cells + a) * n_cells + b
    rkey = (step * n_cells + b) * n_cells + a
    korder = np.argsort(key, kind="stable")
    ks = key[korder]
    pos = np.minimum(np.searchsorted(ks, rkey), max(len(ks) - 1, 0))
    hit = ks[pos] == rkey if len(ks) else np.zeros(0, dtype=bool)

    def swap(i: int) -> Problem:
        j = korder[pos[i]]
        t = moved_t[i] + 1
        return (
            f"step {t}: robots {moved_r[i]} and {moved_r[j]} swap {describe(a[i])} "
            f"and {describe(b[i])}",
            t,
            (moved_r[i], moved_r[j]),
            (a[i], b[i]),
        )

    out.bulk("swap", np.flatnonzero(hit & (a < b)), swap)


def _check_starts(
    runs: IntArray, out: _Collector, starts: npt.ArrayLike, describe: Describe
) -> None:
    """Every run begins at its robot's start."""
    n = runs.shape[0]
    first = np.asarray(starts, dtype=np.int64)
    if first.shape != (n,):
        out.add("shape", f"{len(first)} starts for {n} robots")
        return
    out.bulk(
        "start",
        np.flatnonzero(runs[:, 0] != first),
        lambda r: (
            f"robot {r} starts in {describe(runs[r, 0])}, not at its start {describe(first[r])}",
            0,
            (r,),
            (runs[r, 0],),
        ),
    )


def _check_goals(
    runs: IntArray,
    out: _Collector,
    n_cells: int,
    goals: npt.ArrayLike,
    ordered_goals: bool,
    describe: Describe,
) -> None:
    """The final cells are the goals: robot by robot when ordered, else as a multiset."""
    n, k1 = runs.shape
    last = runs[:, -1]
    want_cells = np.asarray(goals, dtype=np.int64)
    if want_cells.shape != (n,):
        out.add("shape", f"{len(want_cells)} goals for {n} robots")
        return
    if ordered_goals:
        out.bulk(
            "goal",
            np.flatnonzero(last != want_cells),
            lambda r: (
                f"robot {r} ends in {describe(last[r])}, not at its goal {describe(want_cells[r])}",
                k1 - 1,
                (r,),
                (last[r],),
            ),
        )
        return
    ends = np.bincount(last, minlength=n_cells)
    want = np.bincount(want_cells, minlength=n_cells)
    out.bulk(
        "goal",
        np.flatnonzero(want > ends),
        lambda c: (f"no robot ends on the goal {describe(c)}", k1 - 1, (), (c,)),
    )
    out.bulk(
        "goal",
        np.flatnonzero(ends > want),
        lambda c: (
            f"robot {np.flatnonzero(last == c)[0]} ends in {describe(c)}, which is not a goal",
            k1 - 1,
            tuple(np.flatnonzero(last == c)[:1]),
            (c,),
        ),
    )


def _check_clauses(
    runs: IntArray, out: _Collector, n_cells: int, goal_clauses: Sequence[npt.ArrayLike]
) -> None:
    """Some robot ends in a cell of every goal clause."""
    k1 = runs.shape[1]
    ends = np.zeros(n_cells, dtype=bool)
    ends[runs[:, -1]] = True
    for j, clause in enumerate(goal_clauses):
        cl = np.asarray(clause, dtype=np.int64)
        if not ends[cl].any():
            out.add(
                "goal",
                f"goal clause {j}: no robot ends in any of its {len(cl)} cell(s)",
                step=k1 - 1,
                cells=tuple(cl[:5]),
            )


def _check_core(
    runs: IntArray,
    out: _Collector,
    *,
    n_cells: int,
    is_move_ok: MoveOk,
    starts: npt.ArrayLike | None,
    goals: npt.ArrayLike | None,
    ordered_goals: bool,
    goal_clauses: Sequence[npt.ArrayLike] | None,
    describe: Describe,
) -> None:
    _check_vertices(runs, out, describe)
    if runs.shape[1] > 1:
        _check_moves(runs, out, n_cells, is_move_ok, describe)
    if starts is not None:
        _check_starts(runs, out, starts, describe)
    if goals is not None:
        _check_goals(runs, out, n_cells, goals, ordered_goals, describe)
    if goal_clauses is not None:
        _check_clauses(runs, out, n_cells, goal_clauses)


def check_runs(
    runs: np.ndarray,
    *,
    n_cells: int,
    src: np.ndarray,
    dst: np.ndarray,
    starts: np.ndarray | None = None,
    goals: np.ndarray | None = None,
    ordered_goals: bool = False,
    goal_clauses: Sequence[np.ndarray] | None = None,
    max_problems: int = 100,
) -> ConflictVerdict:
    """Judge synchronised runs ``(N, k+1)`` of cell numbers on the graph whose directed edges
    are ``src[e] -> dst[e]`` (a :class:`~petriplan.petri.team.TeamModel`'s transitions).

    ``starts``: the start cell of every robot (in order).  ``goals``: the goal cells, anonymous
    (any robot may take any goal) unless ``ordered_goals``.  ``goal_clauses``: cell sets, each of
    which some robot must end in.
    """
    out = _Collector(max_problems)
    runs = np.asarray(runs)
    if runs.ndim != 2 or runs.shape[0] == 0 or runs.shape[1] == 0:
        out.add("shape", f"expected runs of shape (robots, steps + 1), found {runs.shape}")
        return out.verdict(0 if runs.ndim < 1 else runs.shape[0], 0)
    if not np.issubdtype(runs.dtype, np.integer):
        out.add("shape", f"runs must hold cell numbers, found dtype {runs.dtype}")
        return out.verdict(runs.shape[0], runs.shape[1] - 1)
    runs = runs.astype(np.int64)
    bad = (runs < 0) | (runs >= n_cells)
    br, bt = np.nonzero(bad)
    out.bulk(
        "cell",
        np.arange(len(br)),
        lambda i: (
            f"step {bt[i]}: robot {br[i]} is in {runs[br[i], bt[i]]}, which is not a cell "
            f"(0..{n_cells - 1})",
            bt[i],
            (br[i],),
        ),
    )
    if bad.any():
        return out.verdict(runs.shape[0], runs.shape[1] - 1)
    keys = _neighbour_keys(n_cells, src, dst)

    def move_ok(a: IntArray, b: IntArray) -> BoolArray:
        q = a * n_cells + b
        pos = np.minimum(np.searchsorted(keys, q), len(keys) - 1)
        return keys[pos] == q if len(keys) else np.zeros(len(q), dtype=bool)

    _check_core(
        runs,
        out,
        n_cells=n_cells,
        is_move_ok=move_ok,
        starts=starts,
        goals=goals,
        ordered_goals=ordered_goals,
        goal_clauses=goal_clauses,
        describe=lambda c: f"cell {int(c)}",
    )
    return out.verdict(runs.shape[0], runs.shape[1] - 1)


def check_grid_paths(
    free: np.ndarray,
    paths: Sequence[Sequence[Sequence[float]]] | np.ndarray,
    *,
    starts_xy: np.ndarray | None = None,
    goals_xy: np.ndarray | None = None,
    ordered_goals: bool = False,
    goal_clauses_xy: Sequence[np.ndarray] | None = None,
    max_problems: int = 100,
) -> ConflictVerdict:
    """Judge coordinate paths on a grid of unit cells: ``free`` (H, W) is True on free cells
    (row 0 = the map's first line); every path point must be a cell centre
    ``(column + 0.5, row + 0.5)``; consecutive points must be equal or 4-neighbours.  Starts,
    goals and clause cells are integer ``[column, row]`` positions."""
    out = _Collector(max_problems)
    free = np.asarray(free, dtype=bool)
    h, w = free.shape
    lengths = {len(p) for p in paths}
    if not len(paths):
        out.add("shape", "no robot paths")
        return out.verdict(0, 0)
    if len(lengths) != 1:
        short = min(range(len(paths)), key=lambda i: len(paths[i]))
        out.add(
            "shape",
            f"paths of different lengths {sorted(lengths)[:2]}... (robot {short} "
            f"has {len(paths[short])} points): every robot needs one point per step",
        )
        return out.verdict(len(paths), 0)
    try:
        pts = np.asarray(paths, dtype=float)
    except (TypeError, ValueError):
        out.add("shape", "paths must be lists of [x, y] numbers")
        return out.verdict(len(paths), 0)
    if pts.ndim != 3 or pts.shape[2] != 2 or pts.shape[1] == 0:
        out.add("shape", f"expected paths of shape (robots, steps + 1, 2), found {pts.shape}")
        return out.verdict(len(paths), 0)
    n, k1, _ = pts.shape
    col = pts[..., 0] - 0.5
    row = pts[..., 1] - 0.5
    ci, ri = np.rint(col), np.rint(row)
    centred = (
        (np.abs(col - ci) <= 1e-9)
        & (np.abs(row - ri) <= 1e-9)
        & np.isfinite(col)
        & np.isfinite(row)
    )
    ci = np.where(centred, ci, -1).astype(np.int64)
    ri = np.where(centred, ri, -1).astype(np.int64)
    inside = centred & (ci >= 0) & (ci < w) & (ri >= 0) & (ri < h)
    onfree = np.zeros_like(inside)
    onfree[inside] = free[ri[inside], ci[inside]]
    br, bt = np.nonzero(~onfree)

    def off(i: int) -> Problem:
        r, t = br[i], bt[i]
        why = (
            "is not a cell centre"
            if not centred[r, t]
            else "is outside the map"
            if not inside[r, t]
            else "is on a blocked cell"
        )
        return f"step {t}: robot {r} at ({pts[r, t, 0]:g}, {pts[r, t, 1]:g}) {why}", t, (r,)

    out.bulk("cell", np.arange(len(br)), off)
    if not onfree.all():
        return out.verdict(n, k1 - 1)
    runs = ri * w + ci  # linear position index

    def move_ok(a: IntArray, b: IntArray) -> BoolArray:
        ra, ca = np.divmod(a, w)
        rb, cb = np.divmod(b, w)
        adjacent: BoolArray = np.abs(ra - rb) + np.abs(ca - cb) == 1
        return adjacent

    def lin(xy: npt.ArrayLike) -> IntArray:
        cells = np.asarray(xy, dtype=np.int64).reshape(-1, 2)
        linear: IntArray = cells[:, 1] * w + cells[:, 0]
        return linear

    def describe(c: Any) -> str:
        y, x = divmod(int(c), w)
        return f"cell (x={x}, y={y})"

    _check_core(
        runs,
        out,
        n_cells=h * w,
        is_move_ok=move_ok,
        starts=None if starts_xy is None else lin(starts_xy),
        goals=None if goals_xy is None else lin(goals_xy),
        ordered_goals=ordered_goals,
        goal_clauses=None if goal_clauses_xy is None else [lin(c) for c in goal_clauses_xy],
        describe=describe,
    )
    return out.verdict(n, k1 - 1)
