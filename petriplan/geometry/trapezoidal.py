"""Trapezoidal decomposition: the vertical cell decomposition of every arrangement face.

From every vertex of a face (outer ring and holes) a vertical ray goes up and one goes down, each
only as far as the nearest boundary of the face (not across the whole workspace: these are the
chords of the classic sweep, not full-height slabs).  The chords cut the face into trapezoids,
some degenerate into triangles: between two consecutive chords a piece is bounded above by one
boundary edge and below by one, because every vertex on its top or bottom chain sent a chord
into it.  The faces come from :func:`~petriplan.geometry.arrangement.free_faces`, so the rays
also stop at region boundaries and every cell is wholly inside or outside every region.

:func:`vertical_split` is also used by the grid decomposition to make the non-convex pieces of
its squares convex: chords through the *reflex* vertices alone suffice there (a chord splits a
reflex angle into two angles below 180 degrees, and no other vertex is reflex).
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import LineString, Polygon
from shapely.geometry.polygon import orient

from petriplan.geometry.arrangement import free_faces
from petriplan.geometry.cells import is_convex
from petriplan.geometry.triangular import convex_pieces, triangulate_faces

__all__ = ["trapezoidal_cells", "vertical_split"]


def _ring_vertices(poly: Polygon, reflex_only: bool, tol: float) -> np.ndarray:
    """Vertices of every ring; with ``reflex_only`` only those whose interior angle exceeds 180
    degrees (rings oriented with the interior on the left: a right turn is reflex)."""
    poly = orient(poly, sign=1.0)
    out = []
    for ring in (poly.exterior, *poly.interiors):
        xy = np.asarray(ring.coords)[:-1]
        if not reflex_only:
            out.append(xy)
            continue
        prev = np.roll(xy, 1, axis=0)
        nxt = np.roll(xy, -1, axis=0)
        a, b = xy - prev, nxt - xy
        cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
        size = np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1)
        out.append(xy[cross < -tol * np.maximum(size, 1e-300)])
    return np.concatenate(out) if out else np.zeros((0, 2))


def _chords(poly: Polygon, vertices: np.ndarray, tol: float) -> list[LineString]:
    """The vertical chord of ``poly`` through each vertex (the part of the vertical line inside
    the polygon that contains the vertex), stretched by ``tol`` beyond both ends so that noding
    certainly splits the boundary edges they end on."""
    if len(vertices) == 0:
        return []
    _, ymin, _, ymax = poly.bounds
    lo, hi = ymin - 1.0 - abs(ymin), ymax + 1.0 + abs(ymax)
    lines = shapely.linestrings(
        np.stack(
            [
                np.c_[vertices[:, 0], np.full(len(vertices), lo)],
                np.c_[vertices[:, 0], np.full(len(vertices), hi)],
            ],
            axis=1,
        )
    )
    pieces = shapely.intersection(poly, lines)
    out = []
    for (x, y), inter in zip(vertices, pieces, strict=True):
        spans = sorted(
            (float(ys.min()), float(ys.max()))
            for part in shapely.get_parts(inter)
            if part.geom_type == "LineString" and part.length > 0
            for ys in [np.asarray(part.coords)[:, 1]]
        )
        # pieces of the line meet where it touches the boundary: merge them into intervals
        merged: list[list[float]] = []
        for a, b in spans:
            if merged and a <= merged[-1][1] + tol:
                merged[-1][1] = max(merged[-1][1], b)
            else:
                merged.append([a, b])
        for a, b in merged:
            if a - tol <= y <= b + tol and (a < y - tol or b > y + tol):
                out.append(LineString([(x, a - tol), (x, b + tol)]))
                break
    return out


def vertical_split(poly: Polygon, *, reflex_only: bool = False, tol: float | None = None):
    """Cut ``poly`` (may have holes) by the vertical chords through its vertices (all of them,
    or only the reflex ones) into convex pieces."""
    xmin, ymin, xmax, ymax = poly.bounds
    size = max(xmax - xmin, ymax - ymin)
    if tol is None:
        tol = 1e-9 * size
    verts = _ring_vertices(poly, reflex_only, 1e-12)
    chords = _chords(poly, verts, tol)
    if not chords:
        return [poly] if is_convex(poly) else triangulate_faces([poly], 1e-14 * poly.area)
    noded = shapely.union_all([poly.boundary, *chords])
    faces = shapely.get_parts(shapely.polygonize(shapely.get_parts(noded)))
    if len(faces) == 0:  # pragma: no cover - polygonize of a valid polygon's boundary
        return triangulate_faces([poly], 1e-14 * poly.area)
    inside = shapely.contains(poly, shapely.point_on_surface(faces))
    return convex_pieces(faces, inside, 1e-12 * poly.area)


def trapezoidal_cells(workspace, obstacles, regions, free_space=None) -> list[Polygon]:
    """Trapezoids (and triangles) of the vertical decomposition of every free face."""
    faces = free_faces(workspace, obstacles, regions, free_space)
    xmin, ymin, xmax, ymax = workspace.bounds
    tol = 1e-9 * max(xmax - xmin, ymax - ymin)
    cells: list[Polygon] = []
    for face in faces:
        cells.extend(vertical_split(face, tol=tol))
    return cells
