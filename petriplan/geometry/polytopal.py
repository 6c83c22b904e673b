"""Polytopal decomposition: the cells of the arrangement of the boundaries' supporting lines.

Every edge of the workspace, of every obstacle and of every region is extended to a full line
across the workspace's bounding box.  The faces of the arrangement of these lines are convex, and
no boundary edge crosses the interior of a face, so each face lies wholly inside or outside the
workspace, every obstacle and every region.  The faces inside the free space are the cells
(RMTool's polytopal decomposition).  With L distinct lines there are O(L^2) cells: many more than
the other methods give, but each is as large as the boundaries allow.
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import Polygon

from petriplan.geometry.arrangement import free_faces
from petriplan.geometry.triangular import convex_pieces

__all__ = ["polytopal_cells", "supporting_lines"]


def _edges(geoms) -> np.ndarray:
    """All boundary edges (e, 2, 2) of the polygons in ``geoms``."""
    segs = []
    for g in geoms:
        for poly in shapely.get_parts(g):
            if poly.geom_type != "Polygon" or poly.is_empty:
                continue
            for ring in (poly.exterior, *poly.interiors):
                xy = np.asarray(ring.coords)
                segs.append(np.stack([xy[:-1], xy[1:]], axis=1))
    return np.concatenate(segs) if segs else np.zeros((0, 2, 2))


def supporting_lines(geoms, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Distinct lines ``n . x = c`` (unit normals (L, 2), offsets (L,)) through the polygons'
    edges; lines closer than ``tol`` (in angle times extent and in offset) are merged."""
    segs = _edges(geoms)
    d = segs[:, 1] - segs[:, 0]
    length = np.linalg.norm(d, axis=1)
    keep = length > tol
    segs, d, length = segs[keep], d[keep], length[keep]
    n = np.c_[-d[:, 1], d[:, 0]] / length[:, None]
    # canonical orientation: angle of the normal in [0, pi)
    flip = (n[:, 1] < 0) | ((np.abs(n[:, 1]) <= 1e-15) & (n[:, 0] < 0))
    n[flip] *= -1
    c = np.einsum("ij,ij->i", n, segs[:, 0])
    order = np.lexsort((c, np.round(n[:, 1], 9), np.round(n[:, 0], 9)))
    normals: list[np.ndarray] = []
    offsets: list[float] = []
    for i in order:
        if normals:
            dn = np.abs(np.asarray(normals) - n[i]).max(axis=1)
            dc = np.abs(np.asarray(offsets) - c[i])
            if np.any((dn <= 1e-12) & (dc <= tol)):
                continue
        normals.append(n[i])
        offsets.append(c[i])
    return np.asarray(normals).reshape(-1, 2), np.asarray(offsets)


def polytopal_cells(workspace, obstacles, regions, free_space=None) -> list[Polygon]:
    """The arrangement cells of all supporting lines that lie in the free space."""
    faces = free_faces(workspace, obstacles, regions, free_space)
    if not faces:
        return []
    free = shapely.union_all(faces)
    xmin, ymin, xmax, ymax = workspace.bounds
    size = max(xmax - xmin, ymax - ymin)
    tol = 1e-9 * size
    clipped = [shapely.intersection(r, workspace) for r in regions]
    normals, offsets = supporting_lines([workspace, *obstacles, *clipped], tol)
    # every line as a segment across a box a little larger than the workspace's bounds
    pad = 0.01 * size
    bx0, by0, bx1, by1 = xmin - pad, ymin - pad, xmax + pad, ymax + pad
    big = 4.0 * size
    centre = np.array([(bx0 + bx1) / 2, (by0 + by1) / 2])
    foot = centre + (offsets - normals @ centre)[:, None] * normals
    direction = np.c_[-normals[:, 1], normals[:, 0]]
    lines = shapely.linestrings(np.stack([foot - big * direction, foot + big * direction], axis=1))
    frame = shapely.box(bx0, by0, bx1, by1)
    segments = shapely.intersection(lines, frame)
    noded = shapely.union_all([frame.boundary, *segments])
    cells = shapely.get_parts(shapely.polygonize(shapely.get_parts(noded)))
    if len(cells) == 0:  # pragma: no cover
        return []
    shapely.prepare(free)
    inside = shapely.contains(free, shapely.point_on_surface(cells))
    return convex_pieces(cells, inside, 1e-14 * workspace.area)
