"""Region geometry for the verifiers: obstacles, free space and regions, read with a tolerance.

:class:`RegionGeometry2D` (shapely) and :class:`RegionGeometry3D` (prisms, vectorised) answer the
same questions about a polyline: where it first leaves free space (with the robot's body), which
regions its centre enters and ends in, and which its body touches.  Both the Boolean checker
(:mod:`~petriplan.verify.boolean`) and the temporal one (:mod:`~petriplan.verify.temporal`) use
them; "interior" is taken with ``REL_TOL`` times the workspace diameter.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import shapely
from shapely.geometry import LineString, Point

if TYPE_CHECKING:
    from petriplan.scenario import Scenario, Scenario3D

__all__ = [
    "REL_TOL",
    "RegionGeometry2D",
    "RegionGeometry3D",
    "format_point",
    "region_geometry",
    "zone_entry",
]

#: the tolerance of "interior", relative to the workspace diameter
REL_TOL = 1e-9


def _geom(path: np.ndarray):
    return Point(path[0]) if len(path) == 1 else LineString(path)


def format_point(p) -> str:
    return "(" + ", ".join(f"{v:g}" for v in p) + ")"


class RegionGeometry2D:
    """Free space, region interiors and the checks of one 2D scenario."""

    def __init__(self, scenario: Scenario, tol: float, radius: float | None = None):
        self.tol = tol
        if radius is None:
            radius = float(getattr(scenario, "robot_radius", 0.0) or 0.0)
        self.radius = radius
        if radius > 0:  # the robot's centre keeps its radius from every obstacle and wall
            ws, obstacles = scenario.inflated(radius)
            free = ws.difference(shapely.union_all(obstacles)) if obstacles else ws
            self.what_obstacle = "comes within robot_radius of an obstacle"
            self.what_wall = "comes within robot_radius of a wall or leaves the workspace"
        else:
            ws, free = scenario.workspace, scenario.free_space
            self.what_obstacle = "crosses an obstacle"
            self.what_wall = "leaves the workspace"
        self.workspace = ws.buffer(tol, join_style="mitre")
        self.free = free.buffer(tol, join_style="mitre")
        shapely.prepare(self.free)
        self.interiors = []
        for poly in scenario.region_polygons:
            inner = poly.buffer(-tol, join_style="mitre")
            shapely.prepare(inner)
            self.interiors.append(inner)
        self.regions = list(scenario.region_polygons)

    def collision(self, path: np.ndarray) -> tuple[int, str] | None:
        if self.free.covers(_geom(path)):
            return None
        for i in range(max(len(path) - 1, 1)):
            seg = _geom(path[i : i + 2])
            if not self.free.covers(seg):
                inside = self.workspace.covers(seg)
                return i, self.what_obstacle if inside else self.what_wall
        return None  # pragma: no cover - the whole path was not covered, so a segment is not

    def visits(self, path: np.ndarray) -> list[bool]:
        geom = _geom(path)
        return [inner.intersects(geom) for inner in self.interiors]

    def ends(self, path: np.ndarray) -> list[bool]:
        end = Point(path[-1])
        return [inner.intersects(end) for inner in self.interiors]

    def _touch(self, geom) -> list[bool]:
        reach = self.radius - self.tol
        return [bool(shapely.distance(geom, poly) < reach) for poly in self.regions]

    def touches(self, path: np.ndarray) -> list[bool]:
        """Which regions' interiors the disc meets along the path (the visits, radius 0)."""
        if self.radius <= self.tol:
            return self.visits(path)
        return self._touch(_geom(path))

    def touches_at_end(self, path: np.ndarray) -> list[bool]:
        if self.radius <= self.tol:
            return self.ends(path)
        return self._touch(Point(path[-1]))


class _Prisms:
    """Vectorised predicates of one prism, shrunk by ``tol`` (the same as
    :func:`~petriplan.scenario.shapes3d.segment_enters` and
    :func:`~petriplan.scenario.shapes3d.point_inside`,
    for many segments at once, with the shrunk footprint built once)."""

    def __init__(self, prism, tol: float):
        fp = prism.footprint
        self.inner = fp.buffer(-tol, join_style="mitre") if tol > 0 else fp
        self.empty = self.inner.is_empty
        if not self.empty:
            shapely.prepare(self.inner)
        self.zlo, self.zhi = prism.zmin + tol, prism.zmax - tol

    def inside(self, pts: np.ndarray) -> np.ndarray:
        if self.empty:
            return np.zeros(len(pts), dtype=bool)
        z_ok = (pts[:, 2] > self.zlo) & (pts[:, 2] < self.zhi)
        return z_ok & shapely.contains_xy(self.inner, pts[:, 0], pts[:, 1])

    def enters(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """(n,) whether each segment a[i]-b[i] meets the shrunk interior."""
        n = len(a)
        out = np.zeros(n, dtype=bool)
        if self.empty or n == 0:
            return out
        dz = b[:, 2] - a[:, 2]
        flat = np.abs(dz) < 1e-15
        with np.errstate(divide="ignore", invalid="ignore"):
            t_lo = (self.zlo - a[:, 2]) / dz
            t_hi = (self.zhi - a[:, 2]) / dz
        t0 = np.maximum(0.0, np.minimum(t_lo, t_hi))
        t1 = np.minimum(1.0, np.maximum(t_lo, t_hi))
        in_z = (self.zlo < a[:, 2]) & (a[:, 2] < self.zhi)
        t0 = np.where(flat, 0.0, t0)
        t1 = np.where(flat, 1.0, t1)
        alive = np.where(flat, in_z, t1 > t0)
        idx = np.flatnonzero(alive)
        if len(idx) == 0:
            return out
        d = b[idx] - a[idx]
        p = a[idx, :2] + t0[idx, None] * d[:, :2]
        q = a[idx, :2] + t1[idx, None] * d[:, :2]
        start_in = shapely.contains_xy(self.inner, p[:, 0], p[:, 1])
        point_like = np.all(np.abs(p - q) <= 1e-15, axis=1)
        hit = start_in.copy()
        rest = np.flatnonzero(~start_in & ~point_like)
        if len(rest):
            segs = shapely.linestrings(np.stack([p[rest], q[rest]], axis=1))
            cand = shapely.intersects(segs, self.inner)
            sub = rest[cand]
            if len(sub):
                hit[sub] = shapely.relate_pattern(segs[cand], self.inner, "T********")
        out[idx] = hit
        return out


class RegionGeometry3D:
    """The same for a 3D scenario: a drone of ``robot_radius`` must not touch anything.
    Regions are judged on the drone's centre (the ball is not yet judged against regions)."""

    def __init__(self, scenario: Scenario3D, tol: float, radius: float | None = None):
        self.tol = tol
        self.radius = scenario.robot_radius if radius is None else float(radius)
        self.workspace, obstacles = scenario.inflated(self.radius)
        self.obstacles = [_Prisms(o, tol) for o in obstacles]
        self.regions = scenario.region_prisms
        self._regions = [_Prisms(r, tol) for r in self.regions]

    @staticmethod
    def _ends(path: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if len(path) == 1:
            return path, path
        return path[:-1], path[1:]

    def collision(self, path: np.ndarray) -> tuple[int, str] | None:
        a, b = self._ends(path)
        covered = self.workspace.covers_points(np.r_[a, b], self.tol)
        bad_ws = ~(covered[: len(a)] & covered[len(a) :])
        bad_obs = np.zeros(len(a), dtype=bool)
        for o in self.obstacles:
            bad_obs |= o.enters(a, b)
        bad = bad_ws | bad_obs
        if not bad.any():
            return None
        i = int(np.argmax(bad))
        if bad_ws[i]:
            return i, "comes too close to a wall (within robot_radius) or leaves the workspace"
        return i, "comes within robot_radius of an obstacle"

    def visits(self, path: np.ndarray) -> list[bool]:
        a, b = self._ends(path)
        return [bool(r.inside(path[:1])[0] or r.enters(a, b).any()) for r in self._regions]

    def ends(self, path: np.ndarray) -> list[bool]:
        return [bool(r.inside(path[-1:])[0]) for r in self._regions]

    def touches(self, path: np.ndarray) -> list[bool]:
        return self.visits(path)

    def touches_at_end(self, path: np.ndarray) -> list[bool]:
        return self.ends(path)


def region_geometry(
    scenario: Scenario | Scenario3D, tol: float, radius: float | None = None
) -> RegionGeometry2D | RegionGeometry3D:
    """The region geometry of a 2D or 3D ``scenario`` (by its ``dim``)."""
    if scenario.dim == 3:
        return RegionGeometry3D(scenario, tol, radius)
    return RegionGeometry2D(scenario, tol, radius)


def zone_entry(scenario: Scenario | Scenario3D, type_name: str, path: np.ndarray, tol: float):
    """The first segment of ``path`` that enters the interior of the zone a robot of type
    ``type_name`` may not be in (its avoided regions, the low obstacles that block it, grown by
    its radius: :meth:`~petriplan.scenario.Scenario.zones`), or None."""
    zone = scenario.zones(type_name)
    if zone is None or (isinstance(zone, tuple) and not zone):
        return None
    if isinstance(zone, tuple):  # 3D: prisms
        prisms = [_Prisms(p, tol) for p in zone]
        a, b = (path, path) if len(path) == 1 else (path[:-1], path[1:])
        hit = np.zeros(len(a), dtype=bool)
        for p in prisms:
            hit |= p.enters(a, b) | p.inside(a)
        return int(np.argmax(hit)) if hit.any() else None
    inner = zone.buffer(-tol, join_style="mitre")
    if inner.is_empty or not inner.intersects(_geom(path)):
        return None
    for i in range(max(len(path) - 1, 1)):
        if inner.intersects(_geom(path[i : i + 2])):
            return i
    return None  # pragma: no cover - the path meets the zone, so one of its segments does
