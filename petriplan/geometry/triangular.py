"""Triangular decomposition: a constrained Delaunay triangulation of every arrangement face.

The faces come from :func:`~petriplan.geometry.arrangement.free_faces`, so the triangles respect
obstacle and region boundaries.  Faces meet along noded boundaries with identical vertices, and a
constrained triangulation adds no points, so neighbouring triangles of different faces share
whole edges.
"""

from __future__ import annotations

import shapely
from shapely.geometry import Polygon

from petriplan.geometry.arrangement import free_faces

__all__ = ["triangulate_faces", "triangular_cells"]


def triangulate_faces(faces: list[Polygon], area_tol: float) -> list[Polygon]:
    cells: list[Polygon] = []
    for face in faces:
        tris = shapely.get_parts(shapely.constrained_delaunay_triangles(face))
        cells.extend(t for t in tris if t.area > area_tol)
    return cells


def triangular_cells(workspace, obstacles, regions, free_space=None) -> list[Polygon]:
    faces = free_faces(workspace, obstacles, regions, free_space)
    return triangulate_faces(faces, 1e-14 * workspace.area)
