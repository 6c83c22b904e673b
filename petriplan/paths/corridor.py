"""The data of waypoint optimisation: a waypoint's convex set and a run's corridor of them
(built by :func:`petriplan.paths.optimize.waypoint_corridor`, solved by
:mod:`petriplan.paths.optimize` and :mod:`petriplan.paths.cone`)."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

__all__ = ["Corridor", "WaypointSet"]


@dataclass(frozen=True, eq=False)
class WaypointSet:
    """The convex set a waypoint may take: ``origin + basis @ y`` with ``G @ y <= h``.

    ``origin`` is the midpoint path's position (``y = 0``, strictly inside: ``h > 0``);
    ``vertices`` (v, k) are the set's extreme points in ``y``.  ``k = 0`` is a fixed point.
    """

    origin: np.ndarray  # (d,)
    basis: np.ndarray  # (d, k)
    G: np.ndarray  # (m, k)
    h: np.ndarray  # (m,)
    vertices: np.ndarray  # (v, k)
    step: int
    kind: str  # "start" | "end" | "edge" | "face" | "cell" | "fixed"
    index: int = -1  # edge (face) index for crossings, cell index for free waypoints

    @property
    def k(self) -> int:
        return int(self.basis.shape[1])

    def points(self, y: np.ndarray) -> np.ndarray:
        return self.origin + self.basis @ np.asarray(y, dtype=float)

    def corners(self) -> np.ndarray:
        """The extreme points (v, d) in space."""
        if self.k == 0:
            return self.origin[None, :]
        return self.origin + self.vertices @ self.basis.T

    def shrunk(self, factor: float) -> WaypointSet:
        """The set scaled by ``factor`` about its midpoint position."""
        if self.k == 0:
            return self
        return replace(self, h=self.h * factor, vertices=self.vertices * factor)

    def contains(self, point: np.ndarray, tol: float) -> bool:
        """Whether ``point`` lies in the set (within ``tol``)."""
        p = np.asarray(point, dtype=float) - self.origin
        if self.k == 0:
            return bool(np.linalg.norm(p) <= tol)
        y, *_ = np.linalg.lstsq(self.basis, p, rcond=None)
        off_plane = np.linalg.norm(self.basis @ y - p)
        return bool(off_plane <= tol and np.all(self.G @ y <= self.h + tol))


@dataclass(frozen=True, eq=False)
class Corridor:
    """The waypoint sets of one run, in order, and the cell each segment between two
    consecutive waypoints lies in (``cells[j]`` for the segment from set j to set j + 1)."""

    sets: tuple[WaypointSet, ...]
    cells: tuple[int, ...]
    scale: float

    @property
    def dim(self) -> int:
        return int(self.sets[0].origin.shape[0])

    @property
    def reference(self) -> np.ndarray:
        """The midpoint path (n, d)."""
        return np.array([s.origin for s in self.sets])

    @property
    def steps(self) -> np.ndarray:
        return np.array([s.step for s in self.sets], dtype=np.int64)
