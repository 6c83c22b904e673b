"""Continuous trajectories through the cells of a run.

A robot's path is its start point, the midpoint of every shared edge it crosses, and the
centroid of its final cell.  Consecutive points lie in one convex cell, so each segment stays in
that cell.  When two consecutive points lie on the same side of the cell (a cell entered and left
through two collinear edges, or a start on the cell's boundary) the cell's centroid is put
between them, so the path runs through the cell's interior rather than along its boundary: a
visit of the cell is then a visit of its regions also on the geometry.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from petriplan.geometry.cells import Decomposition

__all__ = ["midpoint_paths", "path_length"]


def midpoint_paths(
    decomposition: Decomposition,
    runs: np.ndarray,
    starts: np.ndarray,
) -> tuple[np.ndarray, ...]:
    """One (n_i, 2) array of waypoints per robot from its run of cells (N, k+1)."""
    d = decomposition
    tol = 1e-7 * d.scale
    paths = []
    for r in range(runs.shape[0]):
        run = runs[r]
        pts = [np.asarray(starts[r], dtype=float)]
        cell = int(run[0])
        for nxt in run[1:]:
            nxt = int(nxt)
            if nxt == cell:
                continue
            mid = d.edge_midpoints[d.edge_index(cell, nxt)]
            if d.boundary_distance(cell, (pts[-1] + mid) / 2.0) <= tol:
                pts.append(d.centroids[cell])
            pts.append(mid)
            cell = nxt
        pts.append(d.centroids[cell])
        arr = np.array(pts)
        keep = np.r_[True, np.linalg.norm(np.diff(arr, axis=0), axis=1) > 1e-12 * d.scale]
        arr = arr[keep]
        arr.setflags(write=False)
        paths.append(arr)
    return tuple(paths)


def path_length(path: Sequence[Sequence[float]]) -> float:
    p = np.asarray(path, dtype=float)
    if len(p) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
