"""The MITL planner's time model: robots, their classes, the half-moves on the grid, the
start legs, the time-expanded network and the fastest arrivals.

A robot moves centroid -> shared-edge midpoint -> next centroid (face centroid in 3D).  On the
grid of step ``dt`` each half-move takes ``ceil(length / v / dt)`` steps (at least one), so the
robot never moves faster than its speed ``v``; it may wait at a centroid any number of steps.
Its start leg goes from its start point to the centroid of its start cell in
``ceil(|p - centroid| / v / dt)`` steps (none when it starts at the centroid).  During every
unit interval of the grid every robot is on one segment inside one closed cell.

The network of a robot class (the robots of one speed, one set of allowed cells and, when the
formula names them, one name or type) has a column per wait ``(c, t) -> (c, t + 1)`` and per
move started at step ``s`` that ends by the horizon ``T``; after ``T`` everyone waits forever.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from petriplan.errors import InputError
from petriplan.scenario.team import ZONE_PREFIX

__all__ = [
    "Arcs",
    "ClassNetwork",
    "RobotClass",
    "TimedTeam",
    "arrival_times",
    "class_network",
    "occupancy",
    "start_steps",
    "directed_arcs",
    "grid_steps",
    "robot_classes",
    "timed_team",
]

#: relative tolerance of the rounding of durations to steps
ROUND_TOL = 1e-9


@dataclass(frozen=True, eq=False)
class TimedTeam:
    """The robots as the planner reads them: starts (N, d), start cells, names, types,
    speeds and the cells each may enter (N, cells)."""

    starts: np.ndarray
    start_cells: np.ndarray
    names: tuple[str, ...]
    types: tuple[str, ...]
    speeds: tuple[float, ...]
    allowed: np.ndarray

    @property
    def n_robots(self) -> int:
        return len(self.names)

    def selected(self, selector: str | None) -> tuple[int, ...]:
        """The robots named ``selector`` or of its type (all for None)."""
        if selector is None:
            return tuple(range(self.n_robots))
        return tuple(r for r in range(self.n_robots) if selector in (self.names[r], self.types[r]))


def timed_team(scenario: Any, decomposition: Any, speed: float = 1.0) -> TimedTeam:
    """The team of ``scenario`` on ``decomposition``: each robot at its type's speed (else
    ``speed``), kept out of its type's zones (hidden regions ``~zone:<type>``).

    Raises
    ------
    InputError
        For a start outside every cell or inside the robot's zone.
    """
    d = decomposition
    starts = np.asarray(scenario.robots, dtype=float)
    cells = d.locate(starts)
    names, types = tuple(scenario.robot_names), tuple(scenario.robot_types)
    allowed = np.ones((len(names), d.n_cells), dtype=bool)
    for r, t in enumerate(types):
        mine = ZONE_PREFIX + t
        cols = [g for g, n in enumerate(d.region_names) if n == mine or n.startswith(mine + ":")]
        if cols:
            allowed[r] = ~np.asarray(d.labels)[:, cols].any(axis=1)
    for r, c in enumerate(cells):
        if c < 0 or not allowed[r, c]:
            where = "outside the free space" if c < 0 else f"in a zone of its type {types[r]}"
            raise InputError(f"robot {names[r]} starts {where}", field=f"robots[{r}]")
    speeds = tuple(float(v) for v in scenario.robot_speeds(speed))
    return TimedTeam(starts, cells, names, types, speeds, allowed)


@dataclass(frozen=True, eq=False)
class RobotClass:
    """Robots the model does not tell apart: one speed, one set of allowed cells."""

    robots: tuple[int, ...]
    speed: float
    allowed: np.ndarray


def robot_classes(team: TimedTeam, selectors: set[str]) -> tuple[RobotClass, ...]:
    """The team's classes: robots of one speed and one set of allowed cells, a robot the
    formula names (``Y1@NAME``) alone, the robots of a type it names apart from the others."""
    groups: dict[tuple[Any, ...], list[int]] = {}
    for r in range(team.n_robots):
        key = (
            team.speeds[r],
            team.allowed[r].tobytes(),
            team.names[r] if team.names[r] in selectors else None,
            team.types[r] if team.types[r] in selectors else None,
        )
        groups.setdefault(key, []).append(r)
    return tuple(
        RobotClass(tuple(rs), team.speeds[rs[0]], team.allowed[rs[0]]) for rs in groups.values()
    )


@dataclass(frozen=True, eq=False)
class Arcs:
    """The directed moves between adjacent cells: source, target, shared edge, and the
    lengths centroid -> midpoint (``d1``) and midpoint -> centroid (``d2``)."""

    src: np.ndarray
    dst: np.ndarray
    edge: np.ndarray
    d1: np.ndarray
    d2: np.ndarray


def directed_arcs(decomposition: Any) -> Arcs:
    """Both directions of every shared edge (face) of ``decomposition``."""
    d = decomposition
    e = np.asarray(d.edges, dtype=np.int64).reshape(-1, 2)
    m = np.asarray(d.edge_midpoints, dtype=float)
    c = np.asarray(d.centroids, dtype=float)
    src = np.r_[e[:, 0], e[:, 1]]
    dst = np.r_[e[:, 1], e[:, 0]]
    edge = np.r_[np.arange(len(e)), np.arange(len(e))]
    d1 = np.linalg.norm(c[src] - m[edge], axis=1)
    d2 = np.linalg.norm(m[edge] - c[dst], axis=1)
    return Arcs(src, dst, edge, d1, d2)


def grid_steps(seconds: np.ndarray, dt: float) -> np.ndarray:
    """Durations rounded up to whole steps, at least one."""
    s = np.ceil(np.asarray(seconds, dtype=float) / dt - ROUND_TOL)
    return np.maximum(s, 1).astype(np.int64)


def start_steps(team: TimedTeam, centroids: np.ndarray, dt: float, scale: float) -> np.ndarray:
    """Per robot, the steps of its start leg (0 when it starts at its cell's centroid)."""
    dist = np.linalg.norm(team.starts - centroids[team.start_cells], axis=1)
    speeds = np.asarray(team.speeds)
    out = grid_steps(dist / speeds, dt)
    out[dist <= ROUND_TOL * scale] = 0
    return out


def arrival_times(
    decomposition: Any, arcs: Arcs, team: TimedTeam, r: int, dt: float | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """``(at_centroid, entered)`` for robot ``r``, per cell: when it can first be at the
    cell's centroid and when it can first be in the cell (the instant it reaches the shared
    edge's midpoint; 0 for its start cell), ``inf`` where it cannot go.  Seconds without
    ``dt``; with ``dt``, steps on the grid (half-moves and the start leg rounded up)."""
    d = decomposition
    v = team.speeds[r]
    ok = team.allowed[r][arcs.src] & team.allowed[r][arcs.dst]
    if dt is None:
        w1, w2 = arcs.d1[ok] / v, arcs.d2[ok] / v
        c0 = team.starts[r] - np.asarray(d.centroids)[team.start_cells[r]]
        offset = float(np.linalg.norm(c0)) / v
    else:
        w1 = grid_steps(arcs.d1[ok] / v, dt).astype(float)
        w2 = grid_steps(arcs.d2[ok] / v, dt).astype(float)
        offset = float(start_steps(team, np.asarray(d.centroids), dt, d.scale)[r])
    src, dst = arcs.src[ok], arcs.dst[ok]
    n = d.n_cells
    g = sp.csr_matrix((w1 + w2, (src, dst)), shape=(n, n))
    g.sum_duplicates()
    at = dijkstra(g, directed=True, indices=int(team.start_cells[r])) + offset
    entered = np.full(n, math.inf)
    np.minimum.at(entered, dst, at[src] + w1)
    entered[team.start_cells[r]] = 0.0
    return at, entered


@dataclass(frozen=True, eq=False)
class ClassNetwork:
    """The time-expanded network of one robot class over ``steps`` steps.

    Columns (relative to the class's first column): ``src``, ``dst``, ``edge`` (the shared
    edge crossed), ``start``, ``n1``, ``n2`` and ``length`` per column; a wait has
    ``src == dst``, ``edge = -1``, ``n1 = 1``, ``n2 = 0``.
    ``supply`` lists the start nodes ``(cell, step)`` of the class's robots (one per robot).
    """

    cls: RobotClass
    steps: int
    src: np.ndarray
    dst: np.ndarray
    edge: np.ndarray
    start: np.ndarray
    n1: np.ndarray
    n2: np.ndarray
    length: np.ndarray
    supply: tuple[tuple[int, int], ...]

    @property
    def n_columns(self) -> int:
        return len(self.src)

    @property
    def end(self) -> np.ndarray:
        return self.start + self.n1 + self.n2

    @property
    def is_move(self) -> np.ndarray:
        return self.src != self.dst


def class_network(
    cls: RobotClass,
    arcs: Arcs,
    dt: float,
    steps: int,
    supply: tuple[tuple[int, int], ...],
    earliest: np.ndarray,
) -> ClassNetwork:
    """The waits and the moves of ``cls`` on a grid of ``steps`` steps of ``dt``, from no
    earlier than ``earliest`` (per cell, the first step a robot of the class can be at its
    centroid; ``inf`` where none can go)."""
    cells = np.flatnonzero(cls.allowed)
    w_src = np.repeat(cells, steps)
    w_start = np.tile(np.arange(steps), len(cells))
    ok = cls.allowed[arcs.src] & cls.allowed[arcs.dst]
    a_src, a_dst = arcs.src[ok], arcs.dst[ok]
    n1 = grid_steps(arcs.d1[ok] / cls.speed, dt)
    n2 = grid_steps(arcs.d2[ok] / cls.speed, dt)
    count = np.maximum(steps - (n1 + n2) + 1, 0)
    idx = np.repeat(np.arange(len(a_src)), count)
    first = np.cumsum(count) - count
    m_start = np.arange(len(idx)) - np.repeat(first, count)
    length = arcs.d1[ok] + arcs.d2[ok]
    nw = len(w_src)
    src = np.r_[w_src, a_src[idx]].astype(np.int64)
    start = np.r_[w_start, m_start].astype(np.int64)
    keep = start >= earliest[src] - ROUND_TOL
    return ClassNetwork(
        cls,
        steps,
        src[keep],
        np.r_[w_src, a_dst[idx]].astype(np.int64)[keep],
        np.r_[np.full(nw, -1), arcs.edge[ok][idx]].astype(np.int64)[keep],
        start[keep],
        np.r_[np.ones(nw, dtype=np.int64), n1[idx]][keep],
        np.r_[np.zeros(nw, dtype=np.int64), n2[idx]][keep],
        np.r_[np.zeros(nw), length[idx]][keep],
        supply,
    )


@dataclass(frozen=True, eq=False)
class Occupancy:
    """Where the columns of a network put their robot in every unit interval: entry ``i``
    says column ``col[i]`` is in closed cell ``cell[i]`` during unit interval ``tau[i]``,
    surely (``sure[i]``, the segment's cell) or possibly (at a midpoint instant, the cell
    across the edge)."""

    col: np.ndarray
    tau: np.ndarray
    cell: np.ndarray
    sure: np.ndarray


def occupancy(net: ClassNetwork) -> Occupancy:
    """The occupancy entries of ``net``'s columns (the last unit interval ``steps`` is the
    time from the horizon on: the columns that end there)."""
    T = net.steps
    cols = np.arange(net.n_columns)
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []

    def spans(first: np.ndarray, count: np.ndarray, cell: np.ndarray, c: np.ndarray) -> None:
        rep = np.repeat(np.arange(len(c)), count)
        off = np.arange(len(rep)) - np.repeat(np.cumsum(count) - count, count)
        parts.append((c[rep], first[rep] + off, cell[rep], np.ones(len(rep), dtype=bool)))

    spans(net.start, net.n1, net.src, cols)
    spans(net.start + net.n1, net.n2, net.dst, cols)
    final = net.end == T
    n_final = int(final.sum())
    parts.append((cols[final], np.full(n_final, T), net.dst[final], np.ones(n_final, dtype=bool)))
    mv = net.is_move
    mid = net.start[mv] + net.n1[mv]
    parts.append((cols[mv], mid - 1, net.dst[mv], np.zeros(int(mv.sum()), dtype=bool)))
    parts.append((cols[mv], mid, net.src[mv], np.zeros(int(mv.sum()), dtype=bool)))
    return Occupancy(*(np.concatenate([p[i] for p in parts]) for i in range(4)))
