"""Every decomposition behind one interface: a partition of the free space into convex cells,
labels exact, adjacency symmetric; and what makes each method what it is."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from checks import check_partition

from petriplan.errors import InputError
from petriplan.geometry import METHODS, decompose
from petriplan.geometry.grid import default_cell_size
from petriplan.geometry.polytopal import supporting_lines
from petriplan.scenario import scenario_from_dict
from petriplan.scenario.generate import random_scenario


def _mixed_scenario():
    """A non-convex workspace, a triangle and an L-shaped (non-convex) obstacle, overlapping
    regions and a region crossing an obstacle."""
    return scenario_from_dict(
        {
            "workspace": [[0, 0], [12, 0], [12, 5], [6, 5], [6, 10], [0, 10]],
            "obstacles": [
                [[1, 1], [3, 1.5], [2, 3]],
                [[7, 1], [10, 1], [10, 2], [8, 2], [8, 4], [7, 4]],
            ],
            "regions": {
                "A": [[3.5, 0.5], [6.5, 0.5], [6.5, 3.5], [3.5, 3.5]],
                "B": [[4, 1], [6, 1.5], [5, 3]],  # inside A
                "C": [[0.5, 6], [5.5, 6], [4, 9.5]],
                "D": {"box": [9, 0.5, 11.5, 3]},  # crosses the L-shaped obstacle
            },
            "robots": [[0.5, 0.5]],
        }
    )


SCENARIOS = {
    "seed": None,  # the fixture
    "mixed": _mixed_scenario,
    "random0": lambda: random_scenario(0, n_obstacles=5, n_regions=3),
    "random1": lambda: random_scenario(1, n_obstacles=7, n_regions=4),
}


@pytest.mark.parametrize("name", sorted(SCENARIOS))
@pytest.mark.parametrize("method", METHODS)
def test_every_decomposition_partitions_free_space(name, method, seed_scenario):
    s = seed_scenario if name == "seed" else SCENARIOS[name]()
    d = decompose(s, method)
    assert d.method == method
    check_partition(s, d)


def test_grid_with_a_cell_size(seed_scenario):
    d = decompose(seed_scenario, "grid", cell_size=0.7)
    check_partition(seed_scenario, d)
    assert d.parameters["cell_size"] == 0.7


def test_overlapping_regions_stay_nested():
    s = _mixed_scenario()
    for method in ("trapezoidal", "polytopal", "grid"):
        d = decompose(s, method)
        a, b = d.labels[:, 0], d.labels[:, 1]
        assert b.any() and not (b & ~a).any()  # B's cells are A's cells


def _two_obstacles():
    # a wide obstacle A over a small one B: the ray up from B's top corners stops at A's
    # bottom, and no ray crosses the space above A
    return scenario_from_dict(
        {
            "workspace": [0, 0, 10, 10],
            "obstacles": [{"box": [2, 6, 8, 7]}, {"box": [4, 2, 5, 3]}],
            "robots": [[1, 1]],
        }
    )


def test_trapezoidal_rays_stop_at_the_nearest_boundary():
    s = _two_obstacles()
    d = decompose(s, "trapezoidal")
    check_partition(s, d)
    boxes = sorted(tuple(round(v, 9) for v in c.bounds) for c in d.cells)
    # derived by hand: seven cells, one of them the whole strip above the wide obstacle
    assert boxes == sorted(
        [
            (0, 0, 2, 10),
            (2, 0, 4, 6),
            (4, 0, 5, 2),
            (4, 3, 5, 6),
            (5, 0, 8, 6),
            (2, 7, 8, 10),
            (8, 0, 10, 10),
        ]
    )


@pytest.mark.parametrize("seed", range(3))
def test_trapezoidal_cells_are_trapezoids(seed):
    s = random_scenario(seed, n_obstacles=5, n_regions=3)
    d = decompose(s, "trapezoidal")
    tol = 1e-9 * s.scale
    for cell in d.cells:
        xy = np.asarray(shapely.simplify(cell, 0.0).exterior.coords)
        sides = np.diff(xy, axis=0)
        slanted = np.abs(sides[:, 0]) > tol
        # at most two non-vertical sides (the top and the bottom) and two vertical ones
        assert slanted.sum() <= 2
        assert (~slanted).sum() <= 2


def test_polytopal_cells_are_the_line_arrangement():
    # one box in a square: the lines x = 0, 4, 6, 10 and y = 0, 4, 6, 10 make a 3 x 3 grid
    s = scenario_from_dict(
        {"workspace": [0, 0, 10, 10], "obstacles": [{"box": [4, 4, 6, 6]}], "robots": [[1, 1]]}
    )
    d = decompose(s, "polytopal")
    check_partition(s, d)
    assert d.n_cells == 8
    assert sorted(np.round(d.areas, 9)) == sorted([16.0] * 4 + [8.0] * 4)


@pytest.mark.parametrize("seed", range(2))
def test_polytopal_cells_are_not_crossed_by_any_supporting_line(seed):
    s = random_scenario(seed, n_obstacles=4, n_regions=3)
    d = decompose(s, "polytopal")
    normals, offsets = supporting_lines(
        [s.workspace, *s.obstacles, *s.region_polygons], 1e-9 * s.scale
    )
    tol = 1e-7 * s.scale
    for cell in d.cells:
        xy = np.asarray(cell.exterior.coords)
        side = xy @ normals.T - offsets  # (vertices, lines)
        assert np.all((side.max(axis=0) <= tol) | (side.min(axis=0) >= -tol))


def test_grid_squares_and_split_pieces():
    # a 2 x 2 box on a unit grid, offset by half a cell: 91 squares untouched, four side
    # squares cut to rectangles, four corner squares cut to L shapes and split in two
    s = scenario_from_dict(
        {
            "workspace": [0, 0, 10, 10],
            "obstacles": [{"box": [2.5, 2.5, 4.5, 4.5]}],
            "robots": [[1, 1]],
        }
    )
    d = decompose(s, "grid", cell_size=1.0)
    check_partition(s, d)
    assert d.n_cells == 91 + 4 + 8
    squares = [c for c in d.cells if abs(c.area - 1.0) < 1e-12]
    assert len(squares) == 91
    for c in d.cells:  # every cell lies in one grid square
        x0, y0, x1, y1 = c.bounds
        assert np.floor(x0 + 1e-9) == np.floor(x1 - 1e-9)
        assert np.floor(y0 + 1e-9) == np.floor(y1 - 1e-9)


def test_grid_default_cell_size():
    assert default_cell_size(shapely.box(0, 0, 20, 10)) == pytest.approx(1.0)
    assert default_cell_size(shapely.box(0, 0, 4, 2.5)) == pytest.approx(0.2)
    for w in (3.0, 7.0, 13.0, 55.0):
        size = default_cell_size(shapely.box(0, 0, w, 1))
        assert w / 20 / 1.5 <= size <= w / 20 * 1.5
    d = decompose(random_scenario(2, n_obstacles=3, n_regions=2), "grid")
    assert d.parameters["cell_size"] == pytest.approx(1.0)


def test_scenario_files_name_the_new_methods(tmp_path):
    from petriplan.scenario import load_scenario

    f = tmp_path / "s.yaml"
    f.write_text(
        "workspace: [0, 0, 4, 4]\nrobots: [[1, 1]]\ndecomposition: {method: grid, cell_size: 0.5}\n"
    )
    s = load_scenario(f)
    d = decompose(s)
    assert d.method == "grid" and d.n_cells == 64


def test_3d_scenarios_refuse_the_2d_only_methods():
    from pathlib import Path

    from petriplan.scenario import load_scenario

    s = load_scenario(Path(__file__).resolve().parent.parent / "examples" / "lab3d.yaml")
    with pytest.raises(InputError, match="3D scenarios support"):
        decompose(s, "polytopal")
