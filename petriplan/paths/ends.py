"""Where every robot's path ends, and the geometry a robot's body must keep clear of.

End points.  A robot that never changes cell stays at its start.  A robot that moves ends in its
final cell, and the robots that end in one cell end at distinct points: a deterministic greedy
spread over a lattice of candidates inside the cell.  Every robot takes, in robot order, the
candidate closest to the cell's centroid among those at least ``spacing`` from every point
already taken in that cell (the idle robots' starts there, and the earlier robots' ends); when
none is that far, the candidate farthest from them (as spread as the cell allows).  ``spacing``
is twice the robot's radius, or, for point robots (radius 0), half the side of a square of the
cell's area shared by the robots that end there.  A single robot in a cell ends at its centroid
(when that is admissible), as the seed's paths do.

Candidates lie inside the cell at a small depth (so a robot that ends in a region's cell ends in
the region's interior) and, when given, keep ``radius`` from the regions its body must not touch
(``avoid``: the regions no robot ends in).  When that leaves nothing, the cell alone decides.

Clearance.  :func:`clear_set` is the convex part of a 2D cell whose points keep ``radius`` from a
set of polygons (the regions the plan does not enter): the cell cut by halfplanes, one at a time,
each separating the current nearest point of the polygons from the cell and moved ``radius``
into it.  A waypoint set intersected with the clear sets of the cells on both sides of it keeps
its segments clear too (a segment between two points of a convex set stays in it).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import shapely
from shapely.geometry import Point, Polygon
from shapely.ops import nearest_points

__all__ = ["end_points", "clear_set", "clear_sets", "is_idle"]

_MAX_CANDIDATES = 20000
_END_DEPTH = 1e-6  # relative to the decomposition's diameter


def is_idle(run: Sequence[int]) -> bool:
    """Whether a robot's run never changes cell."""
    cells = np.asarray(run)
    return bool((cells == cells[0]).all())


def _footprint(d, c: int) -> Polygon:
    cell = d.cells[c]
    return cell.footprint if getattr(d, "dim", 2) == 3 else cell


def _admissible(d, c: int, radius: float, avoid) -> Polygon:
    """The part of cell ``c``'s footprint where an end point may lie (see the module)."""
    fp = _footprint(d, c)
    depth = _END_DEPTH * d.scale
    inner = fp.buffer(-depth, join_style="mitre")
    if inner.is_empty:
        inner = fp
    if avoid is not None and not avoid.is_empty and radius > 0:
        # circumscribe the rounded buffer (its arcs are polygons inside the true circle)
        grown = avoid.buffer(radius / math.cos(math.pi / 64) * (1 + 1e-9), quad_segs=16)
        clear = inner.difference(grown)
        if not clear.is_empty and clear.area > 0:
            return clear
    return inner


def _candidates(poly, centre2: np.ndarray, h: float) -> np.ndarray:
    """A hexagonal lattice of step ``h`` (through ``centre2``) inside ``poly``, and the centre
    itself (first) when it lies inside."""
    x0, y0, x1, y1 = poly.bounds
    dy = h * math.sqrt(3) / 2
    js = np.arange(math.floor((y0 - centre2[1]) / dy), math.ceil((y1 - centre2[1]) / dy) + 1)
    is_ = np.arange(math.floor((x0 - centre2[0]) / h) - 1, math.ceil((x1 - centre2[0]) / h) + 2)
    I, J = np.meshgrid(is_, js)
    xs = centre2[0] + h * (I + 0.5 * (J % 2))
    ys = centre2[1] + dy * J
    pts = np.c_[xs.ravel(), ys.ravel()]
    pts = pts[shapely.contains_xy(poly, pts[:, 0], pts[:, 1])]
    if shapely.contains_xy(poly, centre2[0], centre2[1]):
        pts = np.r_[centre2[None, :], pts]
    if len(pts) == 0:
        rp = poly.representative_point()
        pts = np.array([[rp.x, rp.y]])
    return pts


def _cell_candidates(d, c: int, poly, spacing: float, n: int) -> np.ndarray:
    """Candidate end points (m, dim) in cell ``c``."""
    dim = getattr(d, "dim", 2)
    centre = np.asarray(d.centroids[c], dtype=float)
    area = max(float(poly.area), 1e-300)
    if dim == 2:
        h = min(spacing / 2, math.sqrt(area / (4 * n)))
        h = max(h, math.sqrt(area / _MAX_CANDIDATES))
        return _candidates(poly, centre[:2], h)
    pr = d.cells[c]
    depth = _END_DEPTH * d.scale
    zlo, zhi = pr.zmin + depth, pr.zmax - depth
    if zhi <= zlo:
        zlo = zhi = 0.5 * (pr.zmin + pr.zmax)
    height = zhi - zlo
    volume = max(area * max(height, 0.0), 1e-300)
    h = min(spacing / 2, (volume / (4 * n)) ** (1 / 3) if height > 0 else spacing / 2)
    h = max(h, (volume / _MAX_CANDIDATES) ** (1 / 3) if height > 0 else h)
    h = max(h, math.sqrt(area / _MAX_CANDIDATES))
    xy = _candidates(poly, centre[:2], h)
    zc = min(max(centre[2], zlo), zhi)
    up = np.arange(0, math.floor((zhi - zc) / h) + 1) * h + zc
    down = zc - np.arange(1, math.floor((zc - zlo) / h) + 1) * h
    zs = np.r_[up, down]
    zs = zs[np.argsort(np.abs(zs - zc), kind="stable")]
    cand = np.concatenate([np.c_[xy, np.full(len(xy), z)] for z in zs])
    if len(cand) > _MAX_CANDIDATES:
        cand = cand[:_MAX_CANDIDATES]
    return cand


def end_points(
    decomposition,
    runs: np.ndarray,
    starts: np.ndarray,
    *,
    radius: float = 0.0,
    avoid=None,
) -> np.ndarray:
    """The end point (N, dim) of every robot's path (see the module): its start when its run
    never changes cell, else a point of its final cell spread from the others there.

    ``avoid`` (2D; a shapely geometry or ``None``): what the bodies (discs of ``radius``) of the
    robots that end must keep clear of where the cell allows."""
    d = decomposition
    runs = np.asarray(runs)
    starts = np.asarray(starts, dtype=float)
    n_robots = runs.shape[0]
    out = starts.copy()
    idle = [is_idle(runs[r]) for r in range(n_robots)]
    by_cell: dict[int, list[int]] = {}
    for r in range(n_robots):
        if not idle[r]:
            by_cell.setdefault(int(runs[r, -1]), []).append(r)
    for c, movers in sorted(by_cell.items()):
        fixed = [starts[r] for r in range(n_robots) if idle[r] and int(runs[r, 0]) == c]
        n = len(movers) + len(fixed)
        poly = _admissible(d, c, radius, avoid if getattr(d, "dim", 2) == 2 else None)
        area = float(poly.area)
        spacing = 2 * radius if radius > 0 else 0.5 * math.sqrt(max(area, 0.0) / n)
        cand = _cell_candidates(d, c, poly, spacing, n)
        centre = np.asarray(d.centroids[c], dtype=float)
        to_centre = np.linalg.norm(cand - centre, axis=1)
        mind = np.full(len(cand), np.inf)
        for p in fixed:
            mind = np.minimum(mind, np.linalg.norm(cand - p, axis=1))
        for r in movers:
            ok = mind >= spacing * (1 - 1e-9)
            if ok.any():
                j = int(np.flatnonzero(ok)[np.argmin(to_centre[ok])])
            else:
                j = int(np.argmax(mind))
            out[r] = cand[j]
            mind = np.minimum(mind, np.linalg.norm(cand - cand[j], axis=1))
    out.setflags(write=False)
    return out


def _separating_normal(S: Polygon, avoid, a: np.ndarray, p: np.ndarray, reach: float):
    """A unit normal ``u`` with the part of ``avoid`` within ``reach`` of ``a`` on the side
    ``(y - a) . u <= 0`` and ``S`` on the other, if one exists (the middle of the feasible
    directions, or ``p - a`` when that is feasible), else the direction from ``a`` to ``p``
    (or to ``S``'s centroid)."""
    local = avoid.intersection(Point(a).buffer(reach, quad_segs=8))
    wa = shapely.get_coordinates(local) - a
    ws = np.asarray(S.exterior.coords)[:-1] - a
    w = np.r_[wa, -ws]
    w = w[np.linalg.norm(w, axis=1) > 1e-12 * max(reach, 1e-300)]
    gap = p - a
    fallback = gap if np.linalg.norm(gap) > 0 else np.asarray(S.centroid.coords[0]) - a
    nf = np.linalg.norm(fallback)
    fallback = fallback / nf if nf > 0 else np.array([1.0, 0.0])
    if len(w) == 0:
        return fallback
    slack = 1e-9
    if (
        np.linalg.norm(gap) > 0
        and (w @ (gap / np.linalg.norm(gap)) <= slack * np.linalg.norm(w, axis=1)).all()
    ):
        return gap / np.linalg.norm(gap)
    # u . w <= 0 for every w: u's angle within [theta_w + pi/2, theta_w + 3 pi/2]
    th = np.arctan2(w[:, 1], w[:, 0]) + math.pi
    lo, hi = th[0] - math.pi / 2 - slack, th[0] + math.pi / 2 + slack
    for t in th[1:]:
        best = None
        for shift in (-2 * math.pi, 0.0, 2 * math.pi):
            nlo = max(lo, t + shift - math.pi / 2 - slack)
            nhi = min(hi, t + shift + math.pi / 2 + slack)
            if nhi >= nlo and (best is None or nhi - nlo > best[1] - best[0]):
                best = (nlo, nhi)
        if best is None:
            return fallback
        lo, hi = best
    mid = 0.5 * (lo + hi)
    return np.array([math.cos(mid), math.sin(mid)])


def clear_set(cell: Polygon, avoid, radius: float, *, max_cuts: int = 40) -> Polygon | None:
    """The convex part of ``cell`` (convex) that keeps ``radius`` from ``avoid`` (polygons whose
    interiors the cell's interior does not meet); ``None`` when the cuts leave nothing or do not
    converge.  ``cell`` itself when nothing is within ``radius``."""
    if avoid is None or avoid.is_empty or radius <= 0:
        return cell
    S = cell
    scale = math.sqrt(max(cell.area, 0.0)) + cell.length
    target = radius * (1 - 1e-9)
    for _ in range(max_cuts):
        if S.is_empty or S.area <= 1e-18 * scale * scale:
            return None
        if S.distance(avoid) >= target:
            return S
        pa, ps = nearest_points(avoid, S)
        a, p = np.asarray(pa.coords[0]), np.asarray(ps.coords[0])
        u = _separating_normal(S, avoid, a, p, 2 * radius + 1e-9 * scale)
        # the halfplane (x - a) . u >= radius, as a big polygon
        big = 4 * scale + 4 * radius
        base = a + u * radius
        t = np.array([-u[1], u[0]])
        half = Polygon(
            [base + t * big, base - t * big, base - t * big + u * big, base + t * big + u * big]
        )
        S = S.intersection(half)
        if S.geom_type != "Polygon":
            polys = [g for g in getattr(S, "geoms", []) if g.geom_type == "Polygon"]
            if not polys:
                return None
            S = max(polys, key=lambda g: g.area)
    return S if not S.is_empty and S.distance(avoid) >= target else None


def clear_sets(decomposition, runs: np.ndarray, avoid, radius: float) -> dict[int, Polygon]:
    """:func:`clear_set` of every cell of ``runs`` (2D) that ``avoid`` comes within ``radius``
    of; cells missing from the answer need no cut (or admit none)."""
    d = decomposition
    if avoid is None or avoid.is_empty or radius <= 0 or getattr(d, "dim", 2) != 2:
        return {}
    out = {}
    shapely.prepare(avoid)
    for c in np.unique(np.asarray(runs)):
        cell = d.cells[int(c)]
        if cell.distance(avoid) >= radius:
            continue
        # a hair more than the radius: the corridor's cuts allow their round-off (1e-10)
        s = clear_set(cell, avoid, radius + 1e-8 * d.scale)
        if s is not None:
            out[int(c)] = s
    return out
