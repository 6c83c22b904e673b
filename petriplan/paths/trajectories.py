"""Continuous trajectories through the cells of a run.

A robot's path is its start point, the midpoint of every shared edge (the centroid of every
shared face, in 3D) it crosses, and its end point: the centroid of its final cell, or the point
given (:func:`petriplan.paths.ends.end_points` spreads the robots that end in one cell).  A
robot whose run never changes cell stays at its start: its path is the start alone.
Consecutive points lie in one convex cell, so each segment stays in that cell.  When two
consecutive points lie on the same side of the cell (a cell entered and left through two
collinear edges, or a start on the cell's boundary) the cell's centroid is put between them,
so the path runs through the cell's interior rather than along its boundary: a visit of the
cell is then a visit of its regions also on the geometry.

Every waypoint remembers the step of the plan it belongs to (:class:`Trajectory`): 0 for the
start, i for the points reached while the plan's step i fires, k + 1 for the end point.
The time law (:mod:`petriplan.paths.timing`) synchronises the robots on these steps.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from petriplan.geometry import CellComplex

__all__ = ["Trajectory", "midpoint_trajectories", "midpoint_paths", "path_length"]


@dataclass(frozen=True, eq=False)
class Trajectory:
    """One robot's polyline: its waypoints ``points`` (n, d) and the plan step of each
    ``steps`` (n,), non-decreasing (see the module)."""

    points: np.ndarray  # (n, d)
    steps: np.ndarray  # (n,) plan step of each point, non-decreasing

    @property
    def length(self) -> float:
        """The Euclidean length."""
        return path_length(self.points)


def midpoint_trajectories(
    decomposition: CellComplex,
    runs: np.ndarray,
    starts: np.ndarray,
    ends: np.ndarray | None = None,
) -> tuple[Trajectory, ...]:
    """The midpoint path of every robot (see the module), 2D or 3D.

    Parameters
    ----------
    decomposition
        The cells the runs go through.
    runs
        ``(N, k + 1)``: every robot's cell at every step.
    starts
        ``(N, d)``: the robots' start points.
    ends
        ``(N, d)``: where the robots end (default: their final cells' centroids).

    Returns
    -------
    tuple of Trajectory
        One per robot.
    """
    d = decomposition
    tol = 1e-7 * d.scale
    out = []
    k = runs.shape[1] - 1
    for r in range(runs.shape[0]):
        run = runs[r]
        pts = [np.asarray(starts[r], dtype=float)]
        steps = [0]
        cell = int(run[0])
        for i, nxt in enumerate(run[1:], start=1):
            nxt = int(nxt)
            if nxt == cell:
                continue
            mid = d.edge_midpoints[d.edge_index(cell, nxt)]
            if d.boundary_distance(cell, (pts[-1] + mid) / 2.0) <= tol:
                pts.append(d.centroids[cell])
                steps.append(i)
            pts.append(mid)
            steps.append(i)
            cell = nxt
        if len(pts) == 1 and (ends is None or np.linalg.norm(ends[r] - pts[0]) <= 0):
            arr, st = np.array(pts), np.zeros(1, dtype=np.int64)  # the robot stays put
            arr.setflags(write=False)
            st.setflags(write=False)
            out.append(Trajectory(arr, st))
            continue
        end = d.centroids[cell] if ends is None else np.asarray(ends[r], dtype=float)
        if ends is not None and d.boundary_distance(cell, (pts[-1] + end) / 2.0) <= tol:
            pts.append(d.centroids[cell])
            steps.append(k + 1)
        pts.append(end)
        steps.append(k + 1)
        arr = np.array(pts)
        st = np.array(steps, dtype=np.int64)
        keep = np.r_[True, np.linalg.norm(np.diff(arr, axis=0), axis=1) > 1e-12 * d.scale]
        arr, st = arr[keep], st[keep]
        arr.setflags(write=False)
        st.setflags(write=False)
        out.append(Trajectory(arr, st))
    return tuple(out)


def midpoint_paths(
    decomposition: CellComplex,
    runs: np.ndarray,
    starts: np.ndarray,
    ends: np.ndarray | None = None,
) -> tuple[np.ndarray, ...]:
    """The waypoints of the midpoint paths, without their steps.

    Parameters
    ----------
    decomposition, runs, starts, ends
        As in :func:`midpoint_trajectories`.

    Returns
    -------
    tuple of numpy.ndarray
        One ``(n_i, d)`` array per robot (the points of :func:`midpoint_trajectories`).
    """
    return tuple(t.points for t in midpoint_trajectories(decomposition, runs, starts, ends))


def path_length(path: Sequence[Sequence[float]] | np.ndarray) -> float:
    """The Euclidean length of a polyline ``(n, d)``."""
    p = np.asarray(path, dtype=float)
    if len(p) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
