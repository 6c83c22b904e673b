"""The check every decomposition passes: its cell graph is as connected as the free space.

A decomposition whose adjacency misses a shared edge splits one free region into pieces that
the planners cannot cross, and a mission that is feasible is then reported infeasible.  The
free space's connected components are counted from the geometry alone (a valid polygon has a
connected interior, so in 2D they are the free space's polygons; in 3D the free footprints of
consecutive altitude layers that overlap with positive area are joined) and compared with the
components of the cell graph.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import scipy.sparse as sp
import shapely
from scipy.sparse.csgraph import connected_components

from petriplan.errors import InternalError

__all__ = ["graph_components", "free_components_2d", "free_components_layers", "check_connected"]


def graph_components(n_cells: int, edges: np.ndarray) -> int:
    """The number of connected components of the cell graph."""
    if n_cells == 0:
        return 0
    e = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    adj = sp.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n_cells, n_cells))
    return int(connected_components(adj, directed=False)[0])


def _parts(geom, area_tol: float) -> list:
    return [p for p in shapely.get_parts(geom) if p.geom_type == "Polygon" and p.area > area_tol]


def free_components_2d(free_space, area_tol: float) -> int:
    """Connected components of a 2D free space (its polygons of positive area)."""
    return len(_parts(free_space, area_tol))


def free_components_layers(footprints: Sequence, area_tol: float) -> int:
    """Connected components of a stack of layers, ``footprints[j]`` the free footprint of layer
    ``j`` (empty for a layer with no room): parts of consecutive layers are joined when they
    overlap with positive area."""
    parts = [_parts(f, area_tol) if f is not None else [] for f in footprints]
    offsets = np.cumsum([0] + [len(p) for p in parts])
    rows: list[int] = []
    cols: list[int] = []
    for j in range(len(parts) - 1):
        for a, pa in enumerate(parts[j]):
            for b, pb in enumerate(parts[j + 1]):
                if pa.intersects(pb) and pa.intersection(pb).area > area_tol:
                    rows.append(int(offsets[j] + a))
                    cols.append(int(offsets[j + 1] + b))
    return graph_components(int(offsets[-1]), np.array([rows, cols], dtype=np.int64).T)


def check_connected(method: str, n_cells: int, edges: np.ndarray, free_parts: int) -> None:
    """Raise :class:`InternalError` when the cell graph has another number of connected
    components than the free space (a decomposition bug, never the user's input)."""
    got = graph_components(n_cells, edges)
    if got != free_parts:
        raise InternalError(
            f"the {method} decomposition's cell graph has {got} connected part(s) but the free "
            f"space has {free_parts}: a missing or extra adjacency"
        )
