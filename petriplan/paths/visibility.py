"""The exact Euclidean shortest path in a polygonal free space, by a visibility graph.

A shortest path between two points of a polygonal domain is a polyline whose inner vertices are
reflex vertices of the domain (convex corners of obstacles, reflex corners of the workspace).
The visibility graph joins every pair of such vertices (and the two end points) that see each
other: the segment between them lies in the closed free space.  Dijkstra on it gives the
shortest path.  This is independent of every decomposition, which is the point: the benchmark
and the tests measure the decompositions' paths against it.

Cost: O(v^2) visibility tests (vectorised with shapely), fine for the few hundred vertices of
the benchmark's environments.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from shapely.geometry.polygon import orient

from petriplan.errors import InputError

__all__ = ["ShortestPath", "reflex_vertices", "shortest_path"]


@dataclass(frozen=True, eq=False)
class ShortestPath:
    """The shortest path (``points`` (n, 2), ``None`` when the goal cannot be reached)."""

    points: np.ndarray | None
    length: float
    nodes: int

    @property
    def found(self) -> bool:
        return self.points is not None


def reflex_vertices(free_space, tol: float = 1e-12) -> np.ndarray:
    """Vertices (v, 2) of ``free_space`` (Polygon or MultiPolygon) where its interior angle
    exceeds 180 degrees."""
    out = []
    for poly in shapely.get_parts(free_space):
        if poly.geom_type != "Polygon" or poly.is_empty:
            continue
        poly = orient(poly, sign=1.0)  # interior on the left of every ring
        for ring in (poly.exterior, *poly.interiors):
            xy = np.asarray(ring.coords)[:-1]
            a = xy - np.roll(xy, 1, axis=0)
            b = np.roll(xy, -1, axis=0) - xy
            cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
            size = np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1)
            out.append(xy[cross < -tol * np.maximum(size, 1e-300)])
    return np.concatenate(out) if out else np.zeros((0, 2))


def shortest_path(free_space, start, goal, *, tol: float | None = None) -> ShortestPath:
    """The Euclidean shortest path from ``start`` to ``goal`` in the closed ``free_space``
    (a segment may touch or slide along obstacle boundaries).  ``tol`` (default 1e-9 times the
    free space's diameter) is how far outside a segment may stray through round-off."""
    start = np.asarray(start, dtype=float).reshape(2)
    goal = np.asarray(goal, dtype=float).reshape(2)
    x0, y0, x1, y1 = free_space.bounds
    scale = float(np.hypot(x1 - x0, y1 - y0))
    if tol is None:
        tol = 1e-9 * scale
    grown = free_space.buffer(tol, join_style="mitre")
    shapely.prepare(grown)
    if not (grown.covers(shapely.Point(start)) and grown.covers(shapely.Point(goal))):
        raise InputError("the start or the goal is not in the free space")
    if grown.covers(shapely.LineString([start, goal])):
        return ShortestPath(np.stack([start, goal]), float(np.linalg.norm(goal - start)), 2)
    nodes = np.concatenate([start[None], goal[None], reflex_vertices(free_space)])
    n = len(nodes)
    i, j = np.triu_indices(n, k=1)
    segs = shapely.linestrings(np.stack([nodes[i], nodes[j]], axis=1))
    visible = shapely.covers(grown, segs)
    i, j = i[visible], j[visible]
    w = np.linalg.norm(nodes[i] - nodes[j], axis=1)
    graph = csr_matrix((np.r_[w, w], (np.r_[i, j], np.r_[j, i])), shape=(n, n))
    dist, pred = dijkstra(graph, directed=True, indices=0, return_predecessors=True)
    if not np.isfinite(dist[1]):
        return ShortestPath(None, float("inf"), n)
    path = [1]
    while path[-1] != 0:
        path.append(int(pred[path[-1]]))
    return ShortestPath(nodes[path[::-1]], float(dist[1]), n)
