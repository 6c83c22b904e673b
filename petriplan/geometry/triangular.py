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
from petriplan.geometry.cells import is_convex

__all__ = ["triangulate_faces", "convex_pieces", "triangular_cells"]


def triangulate_faces(faces: list[Polygon], area_tol: float) -> list[Polygon]:
    cells: list[Polygon] = []
    for face in faces:
        tris = shapely.get_parts(shapely.constrained_delaunay_triangles(face))
        cells.extend(t for t in tris if t.area > area_tol)
    return cells


def convex_pieces(faces, inside, area_tol: float) -> list[Polygon]:
    """The ``faces`` flagged ``inside`` and larger than ``area_tol``, each kept when convex and
    triangulated otherwise (round-off can leave an arrangement face not quite convex)."""
    out: list[Polygon] = []
    for face, ok in zip(faces, inside, strict=True):
        if not ok or face.area <= area_tol:
            continue
        if is_convex(face):
            out.append(face)
        else:
            out.extend(triangulate_faces([face], area_tol))
    return out


def triangular_cells(workspace, obstacles, regions, free_space=None) -> list[Polygon]:
    faces = free_faces(workspace, obstacles, regions, free_space)
    return triangulate_faces(faces, 1e-14 * workspace.area)
