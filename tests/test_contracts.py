"""The contracts of the scenario, geometry, paths and verify stages (issue 11): which type a
loader or a decomposition returns, which error a mistake or a broken invariant raises, and how
library messages name the options (backquoted keywords and fields, not command-line flags)."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import box

from petriplan.errors import InputError, InternalError, ScenarioError
from petriplan.geometry import decompose
from petriplan.geometry.cells import build_decomposition, check_cell_count
from petriplan.geometry.prisms import Decomposition3D, prism_decomposition
from petriplan.paths.route import route_scenario
from petriplan.scenario import (
    DECOMPOSITION_METHODS,
    Scenario,
    Scenario3D,
    random_free_points,
    scenario_from_dict,
)
from petriplan.scenario.planar import Scenario as PlanarScenario

SMALL_3D = {
    "workspace": [0, 0, 0, 2, 2, 2],
    "regions": {"A": {"box": [0.2, 0.2, 0.2, 0.8, 0.8, 0.8]}},
    "robots": [[1.5, 1.5, 1.0]],
}


def test_the_loader_returns_the_scenario_of_the_document_form():
    flat = scenario_from_dict({"workspace": [0, 0, 4, 4], "robots": [[1, 1]]})
    assert isinstance(flat, Scenario) and flat.dim == 2
    assert Scenario is PlanarScenario  # the package re-exports the 2D class
    spatial = scenario_from_dict(SMALL_3D)
    assert isinstance(spatial, Scenario3D) and spatial.dim == 3


def test_decompose_returns_prisms_for_a_3d_scenario():
    d = decompose(scenario_from_dict(SMALL_3D))
    assert isinstance(d, Decomposition3D) and d.dim == 3
    assert all(dec is None or dec.dim == 2 for dec in d.layer_cells)


def test_an_unknown_footprint_method_is_an_input_error():
    with pytest.raises(InputError, match="footprint decomposition") as err:
        prism_decomposition(scenario_from_dict(SMALL_3D), "grid")
    assert err.value.field == "decomposition"


def test_no_cells_is_an_internal_error():
    with pytest.raises(InternalError, match="no cells"):
        build_decomposition([], (), (), method="triangular")


def test_no_room_for_random_points_is_an_input_error():
    with pytest.raises(InputError, match="no free space"):
        random_free_points(np.random.default_rng(0), box(0, 0, 1, 1), 3, margin=2.0)


def test_the_cell_limit_names_the_option():
    with pytest.raises(InputError) as err:
        check_cell_count("grid", 10, 5)
    assert "`max_cells`" in err.value.message and "--" not in err.value.message
    assert err.value.field == "max_cells"


def test_route_end_points_are_named_as_options():
    s = scenario_from_dict(
        {"workspace": [0, 0, 10, 10], "obstacles": [{"box": [4, 4, 6, 6]}], "robots": [[1, 1]]}
    )
    with pytest.raises(InputError, match="not in the free space") as err:
        route_scenario(s, [5, 5], [9, 9])
    assert err.value.field == "start"
    with pytest.raises(InputError, match="not in the free space") as err:
        route_scenario(s, [1, 1], [5, 5])
    assert err.value.field == "goal"


def test_a_missing_spec_names_the_option():
    s = scenario_from_dict({"workspace": [0, 0, 4, 4], "robots": [[1, 1]]})
    with pytest.raises(ScenarioError, match="`spec`"):
        s.parse_spec()


def test_decomposition_methods_are_the_geometry_methods():
    from petriplan.geometry import METHODS

    assert METHODS == DECOMPOSITION_METHODS


def test_shortest_path_from_inside_an_obstacle_is_an_input_error():
    from petriplan.paths.visibility import shortest_path

    free = box(0, 0, 10, 10).difference(box(4, 4, 6, 6))
    with pytest.raises(InputError, match="not in the free space"):
        shortest_path(free, (5, 5), (9, 9))
    assert shortest_path(free, (1, 1), (9, 9)).length > 0
