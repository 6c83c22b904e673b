"""Grid decomposition: uniform square cells, with the squares that boundaries cross split.

Squares of side ``cell_size`` are laid from the workspace's lower-left corner of its bounding
box.  A square that no boundary crosses is a cell as it is.  A square crossed by a boundary
(workspace, obstacle or region) is cut along the boundary arrangement into its free,
region-homogeneous pieces (:func:`~petriplan.geometry.arrangement.free_faces`); a piece that is
not convex (an obstacle corner inside the square, an obstacle wholly inside it) is split further
by the vertical chords through its reflex vertices (:func:`~petriplan.geometry.trapezoidal.
vertical_split`), which gives the fewest vertical cuts that make it convex.

The default side is a "nice" number (1, 2, 2.5 or 5 times a power of ten) close to a twentieth
of the workspace's longer side: 1 for a 20 x 10 workspace (RMTool's unit grid).
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import Polygon

from petriplan.geometry.arrangement import free_faces
from petriplan.geometry.cells import check_cell_count, is_convex
from petriplan.geometry.trapezoidal import vertical_split

__all__ = ["grid_cells", "default_cell_size"]


def default_cell_size(workspace) -> float:
    """A nice number near ``max(width, height) / 20``."""
    xmin, ymin, xmax, ymax = workspace.bounds
    target = max(xmax - xmin, ymax - ymin) / 20.0
    p = 10.0 ** math.floor(math.log10(target))
    nice = [m * p for m in (1.0, 2.0, 2.5, 5.0, 10.0)]
    return min(nice, key=lambda v: abs(math.log(v / target)))


def grid_cells(
    workspace, obstacles, regions, free_space=None, cell_size=None, max_cells=None
) -> list[Polygon]:
    """The grid's cells; raises :class:`~petriplan.errors.InputError` before any work when the
    squares would number more than ``max_cells``."""
    size = float(cell_size) if cell_size is not None else default_cell_size(workspace)
    xmin, ymin, xmax, ymax = workspace.bounds
    nx = max(1, math.ceil((xmax - xmin) / size - 1e-9))
    ny = max(1, math.ceil((ymax - ymin) / size - 1e-9))
    check_cell_count("grid", nx * ny, max_cells, size)
    faces = free_faces(workspace, obstacles, regions, free_space)
    if not faces:
        return []
    # Every grid line is computed once, so neighbouring squares share their side bit for bit
    # (``x0 + size`` and ``xmin + size * (i + 1)`` differ in the last bit, and a gap of 1e-16
    # between two squares is no shared edge).
    xs = xmin + size * np.arange(nx + 1)
    ys = ymin + size * np.arange(ny + 1)
    gx, gy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    ix, iy = gx.ravel(), gy.ravel()
    squares = shapely.box(xs[ix], ys[iy], xs[ix + 1], ys[iy + 1])
    face_arr = np.array(faces, dtype=object)
    si, fi = shapely.STRtree(face_arr).query(squares, predicate="intersects")
    pieces = shapely.intersection(squares[si], face_arr[fi])
    area_tol = 1e-14 * workspace.area
    tol = 1e-9 * max(xmax - xmin, ymax - ymin)
    cells: list[Polygon] = []
    for piece in pieces:
        for part in shapely.get_parts(piece):
            if part.geom_type != "Polygon" or part.area <= area_tol:
                continue
            if is_convex(part):
                cells.append(part)
            else:
                cells.extend(vertical_split(part, reflex_only=True, tol=tol))
    return cells
