"""The MILP's flows split into every robot's timed moves, and their rows ``[t, x, y(, z)]``.

A robot's rows are its start, the centroid of its start cell at the end of its start leg,
and for every move the centroid it leaves (when it waited there), the shared edge's midpoint
and the next centroid, at the grid's instants; after its last row it stays where it is.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from petriplan.errors import InternalError
from petriplan.planners.timed.model import ClassNetwork, TimedTeam
from petriplan.planners.timed.options import TimedMove

__all__ = ["Motion", "motion_of", "robot_motion", "walk_flows"]


@dataclass(frozen=True, eq=False)
class Motion:
    """Per robot: its moves, its cell in every unit interval (``runs``, N x (steps + 1)),
    its timed rows, its waypoints and their grid steps; the team's distance and the last step
    any robot moves in."""

    moves: tuple[tuple[TimedMove, ...], ...]
    runs: np.ndarray
    timed: tuple[np.ndarray, ...]
    waypoints: tuple[np.ndarray, ...]
    waypoint_steps: tuple[np.ndarray, ...]
    distance: float
    makespan: int


def walk_flows(net: ClassNetwork, flow: np.ndarray) -> list[list[int]]:
    """The columns every robot of ``net``'s class takes, in order: the integral ``flow``
    followed from each robot's start node to the horizon."""
    T = net.steps
    left = np.rint(flow).astype(np.int64)
    out: dict[tuple[int, int], list[int]] = {}
    for jj in np.flatnonzero(left > 0):
        out.setdefault((int(net.src[jj]), int(net.start[jj])), []).append(int(jj))
    walks: list[list[int]] = []
    for cell, step in net.supply:
        node, walk = (cell, step), list[int]()
        while node[1] < T:
            cols = out.get(node, [])
            while cols and left[cols[-1]] == 0:
                cols.pop()
            if not cols:
                raise InternalError(
                    f"the flow of a robot class stops at cell {node[0]}, step "
                    f"{node[1]} before the horizon"
                )
            j = cols[-1]
            left[j] -= 1
            walk.append(j)
            node = (int(net.dst[j]), int(net.end[j]))
        walks.append(walk)
    return walks


def robot_motion(
    d: Any,
    team: TimedTeam,
    dt: float,
    steps: int,
    start_steps: np.ndarray,
    built: Any,
    x: np.ndarray,
) -> Motion:
    """Every robot's moves and timed rows from the MILP's solution ``x`` (``built``: the
    networks and their first columns)."""
    n = team.n_robots
    moves: list[tuple[TimedMove, ...]] = [()] * n
    runs = np.zeros((n, steps + 1), dtype=np.int64)
    for net, off in zip(built.networks, built.offsets, strict=True):
        walks = walk_flows(net, x[off : off + net.n_columns])
        for r, walk in zip(net.cls.robots, walks, strict=True):
            s_r = int(start_steps[r])
            runs[r, : s_r + 1] = team.start_cells[r]
            mine = []
            for j in walk:
                s, n1, end = int(net.start[j]), int(net.n1[j]), int(net.end[j])
                runs[r, s : s + n1] = net.src[j]
                runs[r, s + n1 : end + 1] = net.dst[j]
                if net.src[j] != net.dst[j]:
                    mine.append(TimedMove(s, int(net.src[j]), int(net.dst[j]), n1, int(net.n2[j])))
            moves[r] = tuple(mine)
    return motion_of(d, team, dt, steps, start_steps, tuple(moves), runs)


def motion_of(
    d: Any,
    team: TimedTeam,
    dt: float,
    steps: int,
    start_steps: np.ndarray,
    moves: tuple[tuple[TimedMove, ...], ...],
    runs: np.ndarray | None = None,
) -> Motion:
    """Every robot's timed rows, waypoints and cells from its ``moves`` (``runs``, the cell of
    every robot in every unit interval, derived from them when not given)."""
    n = team.n_robots
    if runs is None:
        runs = np.repeat(np.asarray(team.start_cells, dtype=np.int64)[:, None], steps + 1, axis=1)
        for r in range(n):
            for mv in moves[r]:
                runs[r, mv.start + mv.n1 :] = mv.dst
    timed, points, point_steps = [], [], []
    for r in range(n):
        rows, st = _rows(d, team, r, dt, int(start_steps[r]), moves[r])
        timed.append(rows)
        pts, keep = _waypoints(rows)
        points.append(pts)
        point_steps.append(st[keep])
    distance = float(sum(np.linalg.norm(np.diff(p, axis=0), axis=1).sum() for p in points))
    makespan = max((m[-1].end for m in moves if m), default=0)
    return Motion(
        tuple(moves), runs, tuple(timed), tuple(points), tuple(point_steps), distance, makespan
    )


def _rows(
    d: Any, team: TimedTeam, r: int, dt: float, s_r: int, moves: tuple[TimedMove, ...]
) -> tuple[np.ndarray, np.ndarray]:
    """Robot ``r``'s rows ``[t, x, y(, z)]`` and the grid step of each."""
    c = np.asarray(d.centroids, dtype=float)
    mids = np.asarray(d.edge_midpoints, dtype=float)
    rows = [(0, team.starts[r])]
    if not moves:  # a robot that never moves stays at its start (it is in its cell all along)
        return np.array([[0.0, *team.starts[r]]]), np.zeros(1, dtype=np.int64)
    if s_r > 0:
        rows.append((s_r, c[team.start_cells[r]]))
    for mv in moves:
        if mv.start > rows[-1][0]:
            rows.append((mv.start, c[mv.src]))
        rows.append((mv.start + mv.n1, mids[d.edge_index(mv.src, mv.dst)]))
        rows.append((mv.end, c[mv.dst]))
    st = np.array([s for s, _ in rows], dtype=np.int64)
    out = np.array([[s * dt, *p] for s, p in rows], dtype=float)
    return out, st


def _waypoints(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The points of ``rows`` where the robot's position changes (waits dropped), and which."""
    pts = rows[:, 1:]
    keep = np.r_[True, np.any(pts[1:] != pts[:-1], axis=1)]
    return pts[keep], keep
