"""Cell decompositions: partition of the free space, exact labels, convexity, adjacency."""

from __future__ import annotations

import numpy as np
import pytest
from checks import check_partition

from petriplan.geometry import decompose
from petriplan.scenario.generate import random_scenario


@pytest.mark.parametrize("method", ["triangular", "rectangular"])
def test_seed_example(seed_scenario, method):
    d = decompose(seed_scenario, method)
    check_partition(seed_scenario, d)
    assert d.method == method


def test_seed_triangulation_has_about_48_cells(seed_scenario):
    d = decompose(seed_scenario, "triangular")
    assert 40 <= d.n_cells <= 56


def test_grid_example_is_rmtools_grid(grid_scenario):
    d = decompose(grid_scenario)  # the scenario asks for a rectangular grid of unit cells
    check_partition(grid_scenario, d)
    assert d.n_cells == 200
    assert 2 * d.n_edges == 740
    assert np.allclose(d.areas, 1.0)
    # every region of the example is one cell
    assert (d.labels.sum(axis=0) == 1).all()


def test_rectangular_cells_are_rectangles_in_axis_aligned_worlds():
    s = random_scenario(3, n_obstacles=5, n_regions=3, axis_aligned=True)
    d = decompose(s, "rectangular")
    check_partition(s, d)
    for cell in d.cells:
        assert cell.area == pytest.approx(cell.envelope.area, rel=1e-9)


def test_rectangular_cell_size_refines():
    s = random_scenario(5, n_obstacles=2, n_regions=2, axis_aligned=True)
    coarse = decompose(s, "rectangular")
    fine = decompose(s, "rectangular", cell_size=0.5)
    assert fine.n_cells > coarse.n_cells
    check_partition(s, fine)
    for cell in fine.cells:
        x0, y0, x1, y1 = cell.bounds
        assert x1 - x0 <= 0.5 + 1e-9 and y1 - y0 <= 0.5 + 1e-9


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("method", ["triangular", "rectangular"])
def test_random_environments(seed, method):
    s = random_scenario(seed, n_obstacles=6, n_regions=4, n_robots=2)
    d = decompose(s, method)
    check_partition(s, d)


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
        check_partition(s, d)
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
    check_partition(s, d)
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
