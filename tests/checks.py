"""Checks shared by the decomposition tests: a decomposition is a partition of the free space
into convex cells with exact labels and symmetric adjacency."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from petriplan.geometry import is_convex


def check_partition(scenario, d):
    free = scenario.free_space
    scale = scenario.scale
    cells = np.array(d.cells, dtype=object)
    # a partition of the free space by area: the areas add up and the union is the free space
    assert d.areas.sum() == pytest.approx(free.area, rel=1e-9)
    union = shapely.union_all(cells)
    assert union.symmetric_difference(free).area <= 1e-9 * free.area
    grown = free.buffer(1e-9 * scale)
    for cell in d.cells:
        assert is_convex(cell)
        assert grown.covers(cell)
    # labels exact: a cell is wholly inside or wholly outside every region
    for g, poly in enumerate(scenario.region_polygons):
        inter = shapely.area(shapely.intersection(cells, poly))
        inside = d.labels[:, g]
        assert np.allclose(inter[inside], d.areas[inside], rtol=1e-7, atol=1e-12 * scale**2)
        assert np.allclose(inter[~inside], 0.0, atol=1e-9 * scale**2)
    # adjacency: symmetric, one entry per pair, the shared edge on both cells' boundaries
    e = d.edges
    assert (e[:, 0] < e[:, 1]).all()
    assert len({tuple(p) for p in e}) == len(e)
    A = d.adjacency
    assert (A != A.T).nnz == 0
    for (i, j), seg in zip(e, d.edge_segments, strict=True):
        line = shapely.LineString(seg)
        assert line.length > 1e-8 * scale
        assert d.edge_index(i, j) == d.edge_index(j, i)
        for c in (i, j):
            assert (
                d.cells[c].boundary.distance(shapely.Point(d.edge_midpoints[d.edge_index(i, j)]))
                < 1e-7 * scale
            )
            assert d.cells[c].exterior.buffer(1e-7 * scale).covers(line)
    # pairs that are not adjacent share no boundary of positive length
    tree = shapely.STRtree(cells)
    a, b = tree.query(cells, predicate="touches")
    pairs = {tuple(p) for p in e}
    for i, j in zip(a, b, strict=True):
        if i < j and (i, j) not in pairs:
            shared = d.cells[i].boundary.intersection(d.cells[j].boundary)
            assert shared.length < 1e-8 * scale
