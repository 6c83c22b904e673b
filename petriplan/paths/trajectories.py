"""Continuous trajectories through the cells of a run.

A robot's path is its start point, the midpoint of every shared edge (the centroid of every
shared face, in 3D) it crosses, and the centroid of its final cell.  Consecutive points lie in
one convex cell, so each segment stays in that cell.  When two consecutive points lie on the
same side of the cell (a cell entered and left through two collinear edges, or a start on the
cell's boundary) the cell's centroid is put between them, so the path runs through the cell's
interior rather than along its boundary: a visit of the cell is then a visit of its regions also
on the geometry.

Every waypoint remembers the step of the plan it belongs to (:class:`Trajectory`): 0 for the
start, i for the points reached while the plan's step i fires, k + 1 for the final centroid.
The time law (:mod:`petriplan.paths.timing`) synchronises the robots on these steps.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["Trajectory", "midpoint_trajectories", "midpoint_paths", "path_length"]


@dataclass(frozen=True, eq=False)
class Trajectory:
    points: np.ndarray  # (n, d)
    steps: np.ndarray  # (n,) plan step of each point, non-decreasing

    @property
    def length(self) -> float:
        return path_length(self.points)


def midpoint_trajectories(
    decomposition, runs: np.ndarray, starts: np.ndarray
) -> tuple[Trajectory, ...]:
    """One :class:`Trajectory` per robot from its run of cells (N, k+1)."""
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
        pts.append(d.centroids[cell])
        steps.append(k + 1)
        arr = np.array(pts)
        st = np.array(steps, dtype=np.int64)
        keep = np.r_[True, np.linalg.norm(np.diff(arr, axis=0), axis=1) > 1e-12 * d.scale]
        arr, st = arr[keep], st[keep]
        arr.setflags(write=False)
        st.setflags(write=False)
        out.append(Trajectory(arr, st))
    return tuple(out)


def midpoint_paths(decomposition, runs: np.ndarray, starts: np.ndarray) -> tuple[np.ndarray, ...]:
    """One (n_i, d) array of waypoints per robot (the points of :func:`midpoint_trajectories`)."""
    return tuple(t.points for t in midpoint_trajectories(decomposition, runs, starts))


def path_length(path: Sequence[Sequence[float]]) -> float:
    p = np.asarray(path, dtype=float)
    if len(p) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
