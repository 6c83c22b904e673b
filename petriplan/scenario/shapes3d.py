"""Vertical prisms (a 2D polygon times an altitude interval): the 3D shapes of scenarios.

A box ``[xmin, ymin, zmin, xmax, ymax, zmax]`` is the prism of a rectangle.  Prisms are convex
when their footprint is.  The predicates here are exact up to a tolerance and shared by the
scenario loader, the 3D decomposition and the verifier (which must not depend on the
decomposition).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon, box

__all__ = ["Prism", "prism_box", "segment_enters", "point_inside"]


@dataclass(frozen=True, eq=False)
class Prism:
    footprint: Polygon
    zmin: float
    zmax: float

    @property
    def volume(self) -> float:
        return float(self.footprint.area * (self.zmax - self.zmin))

    @property
    def bounds(self) -> tuple[float, float, float, float, float, float]:
        x0, y0, x1, y1 = self.footprint.bounds
        return (x0, y0, self.zmin, x1, y1, self.zmax)

    @property
    def centroid(self) -> np.ndarray:
        c = self.footprint.centroid
        return np.array([c.x, c.y, 0.5 * (self.zmin + self.zmax)])

    def grown(self, r: float) -> Prism:
        """Inflated by ``r`` (mitred footprint, so a box stays a box; a superset of the set of
        points within distance r).  Negative ``r`` shrinks; the result may be empty."""
        if r == 0:
            return self
        fp = self.footprint.buffer(r, join_style="mitre", mitre_limit=10.0)
        if fp.geom_type != "Polygon":
            fp = Polygon() if fp.is_empty else max(shapely.get_parts(fp), key=lambda g: g.area)
        return Prism(shapely.normalize(fp), self.zmin - r, self.zmax + r)

    @property
    def is_empty(self) -> bool:
        return self.footprint.is_empty or self.footprint.area <= 0 or self.zmax <= self.zmin

    def contains_points(self, pts: np.ndarray, tol: float = 0.0) -> np.ndarray:
        """Points (n, 3) strictly inside (by more than ``tol``)."""
        pts = np.asarray(pts, dtype=float).reshape(-1, 3)
        inner = self.footprint.buffer(-tol, join_style="mitre") if tol > 0 else self.footprint
        if inner.is_empty:
            return np.zeros(len(pts), dtype=bool)
        z_ok = (pts[:, 2] > self.zmin + tol) & (pts[:, 2] < self.zmax - tol)
        xy_ok = shapely.contains_xy(inner, pts[:, 0], pts[:, 1])
        return z_ok & xy_ok

    def covers_points(self, pts: np.ndarray, tol: float = 0.0) -> np.ndarray:
        """Points (n, 3) inside or on the boundary (within ``tol``)."""
        pts = np.asarray(pts, dtype=float).reshape(-1, 3)
        outer = self.footprint.buffer(tol, join_style="mitre") if tol > 0 else self.footprint
        z_ok = (pts[:, 2] >= self.zmin - tol) & (pts[:, 2] <= self.zmax + tol)
        xy_ok = shapely.intersects_xy(outer, pts[:, 0], pts[:, 1])
        return z_ok & xy_ok


def prism_box(b) -> Prism:
    x0, y0, z0, x1, y1, z1 = (float(v) for v in b)
    return Prism(box(x0, y0, x1, y1), z0, z1)


def _clip_z(a: np.ndarray, b: np.ndarray, zlo: float, zhi: float):
    """The part of segment a-b with zlo < z < zhi, as parameters (t0, t1), or None."""
    dz = b[2] - a[2]
    if abs(dz) < 1e-15:
        if zlo < a[2] < zhi:
            return 0.0, 1.0
        return None
    t_lo = (zlo - a[2]) / dz
    t_hi = (zhi - a[2]) / dz
    t0, t1 = max(0.0, min(t_lo, t_hi)), min(1.0, max(t_lo, t_hi))
    if t1 <= t0:
        return None
    return t0, t1


def segment_enters(a, b, prism: Prism, tol: float) -> bool:
    """Does the segment a-b (3D) meet the interior of ``prism`` shrunk by ``tol``?"""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    inner_fp = prism.footprint.buffer(-tol, join_style="mitre") if tol > 0 else prism.footprint
    if inner_fp.is_empty:
        return False
    span = _clip_z(a, b, prism.zmin + tol, prism.zmax - tol)
    if span is None:
        return False
    p = a + span[0] * (b - a)
    q = a + span[1] * (b - a)
    if np.allclose(p[:2], q[:2], atol=1e-15, rtol=0):
        return bool(inner_fp.contains(Point(p[:2])))
    seg = LineString([p[:2], q[:2]])
    # interior-interior intersection of the projected piece and the footprint
    return bool(
        shapely.relate_pattern(seg, inner_fp, "T********") or inner_fp.contains(Point(p[:2]))
    )


def point_inside(p, prism: Prism, tol: float) -> bool:
    return bool(prism.contains_points(np.asarray(p, dtype=float)[None, :], tol)[0])


def diameter(bounds) -> float:
    x0, y0, z0, x1, y1, z1 = bounds
    return float(math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2))
