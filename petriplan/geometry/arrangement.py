"""The arrangement of all boundaries: faces of the free space with constant region labels.

Noding the boundaries of the workspace, the obstacles and every region together and polygonising
the result gives faces whose interiors no boundary crosses.  Each face that lies in free space is
therefore wholly inside or wholly outside every region; decompositions split faces further into
convex cells and so inherit that property.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import shapely
from shapely.geometry import Polygon

__all__ = ["free_faces", "vertex_coordinates"]


def free_faces(
    workspace: Polygon,
    obstacles: Sequence[Polygon],
    regions: Sequence[Polygon],
    free_space=None,
) -> list[Polygon]:
    """Faces of the boundary arrangement that lie in the free space (polygons, may have holes)."""
    if free_space is None:
        free_space = workspace.difference(shapely.union_all(obstacles)) if obstacles else workspace
    boundaries = [workspace.boundary]
    boundaries += [o.boundary for o in obstacles]
    # Regions only matter inside the workspace; clip so no stray lines lie outside it.
    boundaries += [shapely.intersection(r, workspace).boundary for r in regions]
    noded = shapely.union_all(boundaries)
    faces = shapely.get_parts(shapely.polygonize(shapely.get_parts(noded)))
    if len(faces) == 0:
        return []
    reps = shapely.point_on_surface(faces)
    shapely.prepare(free_space)
    inside = shapely.contains(free_space, reps)
    area_tol = 1e-14 * workspace.area
    return [f for f, ok in zip(faces, inside, strict=True) if ok and f.area > area_tol]


def vertex_coordinates(faces: Sequence[Polygon]) -> tuple[np.ndarray, np.ndarray]:
    """All distinct x and y coordinates of the faces' vertices (sorted)."""
    coords = shapely.get_coordinates(np.array(list(faces), dtype=object))
    return np.unique(coords[:, 0]), np.unique(coords[:, 1])
