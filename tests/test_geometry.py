"""Cell decompositions: partition of the free space, exact labels, convexity, adjacency."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from petriplan.generate import random_scenario
from petriplan.geometry import decompose, is_convex


def check_decomposition(scenario, d):
    free = scenario.free_space
    scale = scenario.scale
    # areas sum up to the free space, and the cells do not overlap
    assert d.areas.sum() == pytest.approx(free.area, rel=1e-9)
    union = shapely.union_all(list(d.cells))
    assert union.symmetric_difference(free).area == pytest.approx(0.0, abs=1e-9 * free.area)
    # every cell convex and inside free space
    for cell in d.cells:
        assert is_convex(cell)
        assert free.buffer(1e-9 * scale).covers(cell)
    # labels exact: every cell wholly inside or wholly outside every region
    for g, poly in enumerate(scenario.region_polygons):
        inter = shapely.area(shapely.intersection(np.array(d.cells, dtype=object), poly))
        inside = d.labels[:, g]
        assert np.allclose(inter[inside], d.areas[inside], rtol=1e-7, atol=1e-12 * scale**2)
        assert np.allclose(inter[~inside], 0.0, atol=1e-9 * scale**2)
    # adjacency: unique pairs i < j, a shared edge of positive length on both boundaries
    e = d.edges
    assert (e[:, 0] < e[:, 1]).all()
    assert len({tuple(p) for p in e}) == len(e)
    A = d.adjacency
    assert (A != A.T).nnz == 0
    for (i, j), seg in zip(e, d.edge_segments, strict=True):
        line = shapely.LineString(seg)
        assert line.length > 1e-8 * scale
        for c in (i, j):
            assert (
                d.cells[c].boundary.distance(shapely.Point(d.edge_midpoints[d.edge_index(i, j)]))
                < 1e-7 * scale
            )
            assert d.cells[c].exterior.buffer(1e-7 * scale).covers(line)
    # non-adjacent cells share no boundary of positive length (spot check all pairs of small sets)
    if d.n_cells <= 80:
        pairs = {tuple(p) for p in e}
        for i in range(d.n_cells):
            for j in range(i + 1, d.n_cells):
                if (i, j) in pairs:
                    continue
                shared = d.cells[i].boundary.intersection(d.cells[j].boundary)
                assert shared.length < 1e-8 * scale


@pytest.mark.parametrize("method", ["triangular", "rectangular"])
def test_seed_example(seed_scenario, method):
    d = decompose(seed_scenario, method)
    check_decomposition(seed_scenario, d)
    assert d.method == method


def test_seed_triangulation_has_about_48_cells(seed_scenario):
    d = decompose(seed_scenario, "triangular")
    assert 40 <= d.n_cells <= 56


def test_grid_example_is_rmtools_grid(grid_scenario):
    d = decompose(grid_scenario)  # the scenario asks for a rectangular grid of unit cells
    check_decomposition(grid_scenario, d)
    assert d.n_cells == 200
    assert 2 * d.n_edges == 740
    assert np.allclose(d.areas, 1.0)
    # every region of the example is one cell
    assert (d.labels.sum(axis=0) == 1).all()


def test_rectangular_cells_are_rectangles_in_axis_aligned_worlds():
    s = random_scenario(3, n_obstacles=5, n_regions=3, axis_aligned=True)
    d = decompose(s, "rectangular")
    check_decomposition(s, d)
    for cell in d.cells:
        assert cell.area == pytest.approx(cell.envelope.area, rel=1e-9)


def test_rectangular_cell_size_refines():
    s = random_scenario(5, n_obstacles=2, n_regions=2, axis_aligned=True)
    coarse = decompose(s, "rectangular")
    fine = decompose(s, "rectangular", cell_size=0.5)
    assert fine.n_cells > coarse.n_cells
    check_decomposition(s, fine)
    for cell in fine.cells:
        x0, y0, x1, y1 = cell.bounds
        assert x1 - x0 <= 0.5 + 1e-9 and y1 - y0 <= 0.5 + 1e-9


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("method", ["triangular", "rectangular"])
def test_random_environments(seed, method):
    s = random_scenario(seed, n_obstacles=6, n_regions=4, n_robots=2)
    d = decompose(s, method)
    check_decomposition(s, d)


def test_overlapping_regions_and_non_convex_workspace():
    from petriplan.scenario import scenario_from_dict

    s = scenario_from_dict(
        {
            "workspace": [[0, 0], [10, 0], [10, 4], [4, 4], [4, 10], [0, 10]],  # an L shape
            "obstacles": [[[1, 1], [2, 1], [2, 2], [1, 2]]],
            "regions": {
                "A": [[3, 0.5], [8, 0.5], [8, 3.5], [3, 3.5]],
                "B": [[5, 1], [7.5, 2], [6, 3]],  # inside A
                "C": [[0.5, 3], [3.5, 3], [3.5, 9], [0.5, 9]],
            },
            "robots": [[0.5, 0.5]],
        }
    )
    for method in ("triangular", "rectangular"):
        d = decompose(s, method)
        check_decomposition(s, d)
        both = d.labels[:, 0] & d.labels[:, 1]
        assert both.any()  # cells of B are also cells of A
        assert not (d.labels[:, 1] & ~d.labels[:, 0]).any()


def test_disconnected_free_space_is_allowed():
    from petriplan.scenario import scenario_from_dict

    s = scenario_from_dict(
        {
            "workspace": [0, 0, 10, 4],
            "obstacles": [[[4, 0], [6, 0], [6, 4], [4, 4]]],  # a wall across the workspace
            "regions": {"L": {"box": [0, 0, 2, 2]}, "R": {"box": [8, 0, 10, 2]}},
            "robots": [[1, 3]],
        }
    )
    d = decompose(s)
    check_decomposition(s, d)
    from scipy.sparse.csgraph import connected_components

    n, _ = connected_components(d.adjacency, directed=False)
    assert n == 2


def test_locate(seed_scenario):
    d = decompose(seed_scenario)
    cells = d.locate(d.centroids)
    assert (cells == np.arange(d.n_cells)).all()
    assert d.locate(np.array([[-5.0, -5.0]]))[0] == -1
    # a shared vertex belongs to the lowest-numbered cell containing it
    i, j = d.edges[0]
    assert d.locate(d.edge_midpoints[:1])[0] == min(i, j)


def test_unknown_method(seed_scenario):
    from petriplan.errors import InputError

    with pytest.raises(InputError, match="unknown decomposition"):
        decompose(seed_scenario, "hexagonal")
