"""Rectangular decomposition: an axis-aligned grid through every vertex, clipped to the faces.

The grid lines pass through every vertex of the boundary arrangement (including the points where
boundaries cross), optionally refined so that no cell side exceeds ``cell_size``.  Inside one grid
rectangle no vertex lies in the interior, so every boundary crossing the rectangle cuts it along
a full chord and every piece is convex: in axis-aligned environments the cells are exactly the
grid rectangles; a slanted boundary leaves trapezoids or triangles along it.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import Polygon

from petriplan.geometry.arrangement import free_faces, vertex_coordinates
from petriplan.geometry.cells import check_cell_count, is_convex
from petriplan.geometry.triangular import triangulate_faces

__all__ = ["rectangular_cells", "grid_lines"]


def grid_lines(vertices: np.ndarray, lo: float, hi: float, cell_size: float | None) -> np.ndarray:
    """Sorted grid coordinates: the vertices, plus a uniform refinement, near-duplicates merged."""
    coords: list[np.ndarray] = [np.asarray(vertices, dtype=float), np.array([lo, hi])]
    if cell_size is not None:
        n = int(np.ceil((hi - lo) / cell_size - 1e-9))
        coords.append(lo + cell_size * np.arange(n + 1))
    c = np.unique(np.clip(np.concatenate(coords), lo, hi))
    tol = 1e-9 * max(hi - lo, 1e-300)
    keep = np.r_[True, np.diff(c) > tol]
    return c[keep]


def rectangular_cells(
    workspace, obstacles, regions, free_space=None, cell_size=None, max_cells=None
) -> list[Polygon]:
    """The rectangles' pieces; raises :class:`~petriplan.errors.InputError` before any work when
    the grid would have more than ``max_cells`` rectangles."""
    xmin, ymin, xmax, ymax = workspace.bounds
    if cell_size is not None:  # the refinement alone, before the vertices are even looked at
        nx = math.ceil((xmax - xmin) / cell_size - 1e-9)
        n = nx * math.ceil((ymax - ymin) / cell_size - 1e-9)
        check_cell_count("rectangular", n, max_cells, cell_size)
    faces = free_faces(workspace, obstacles, regions, free_space)
    if not faces:
        return []
    vx, vy = vertex_coordinates(faces)
    xs = grid_lines(vx, xmin, xmax, cell_size)
    ys = grid_lines(vy, ymin, ymax, cell_size)
    check_cell_count("rectangular", (len(xs) - 1) * (len(ys) - 1), max_cells, cell_size)
    x0, y0 = np.meshgrid(xs[:-1], ys[:-1], indexing="ij")
    x1, y1 = np.meshgrid(xs[1:], ys[1:], indexing="ij")
    rects = shapely.box(x0.ravel(), y0.ravel(), x1.ravel(), y1.ravel())
    face_arr = np.array(faces, dtype=object)
    tree = shapely.STRtree(face_arr)
    ri, fi = tree.query(rects, predicate="intersects")
    pieces = shapely.intersection(rects[ri], face_arr[fi])
    area_tol = 1e-14 * workspace.area
    cells: list[Polygon] = []
    for piece in pieces:
        for part in shapely.get_parts(piece):
            if not isinstance(part, Polygon) or part.area <= area_tol:
                continue
            if is_convex(part):
                cells.append(part)
            else:  # round-off near merged grid lines: fall back to triangles for this piece
                cells.extend(triangulate_faces([part], area_tol))
    return cells
