"""The geometric verifier: it accepts good plans and catches tampered ones."""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.pipeline import plan_mission
from petriplan.spec import parse
from petriplan.verify import verify_paths

SEED_SPEC = "!Y2 & Y1 & !final(Y1) & final(Y3) & final(Y4) & final(Y5)"


@pytest.fixture(scope="module")
def seed_result(seed_scenario):
    return plan_mission(seed_scenario)


def paths_of(result):
    return [np.array(p, dtype=float) for p in result.paths]


def test_planned_paths_pass(seed_scenario, seed_result):
    v = verify_paths(seed_scenario, parse(SEED_SPEC), paths_of(seed_result))
    assert v.ok and v.satisfied
    assert set(v.visited) >= {"Y1", "Y3", "Y4", "Y5"} and "Y2" not in v.visited
    assert set(v.final) == {"Y3", "Y4", "Y5"}


def test_path_through_an_obstacle_fails(seed_scenario, seed_result):
    paths = paths_of(seed_result)
    # send robot 0 straight through the obstacle [5, 7.5] x [3, 7]
    paths[0] = np.vstack([paths[0][:1], [[6.0, 5.0]], paths[0][1:]])
    v = verify_paths(seed_scenario, parse(SEED_SPEC), paths)
    assert not v.ok
    assert any("robot 0" in p and "crosses an obstacle" in p for p in v.problems)


def test_path_leaving_the_workspace_fails(seed_scenario, seed_result):
    paths = paths_of(seed_result)
    paths[1] = np.vstack([paths[1], [[25.0, 5.0]], paths[1][-1:]])
    v = verify_paths(seed_scenario, parse(SEED_SPEC), paths)
    assert any("leaves the workspace" in p for p in v.problems)


def test_missing_visit_fails(seed_scenario, seed_result):
    """Replace the robot that visits Y1 by one that goes straight to its end."""
    paths = paths_of(seed_result)
    base = verify_paths(seed_scenario, parse(SEED_SPEC), paths)
    who = [rv.index for rv in base.robots if "Y1" in rv.visited]
    assert len(who) == 1
    r = who[0]
    detour_free = plan_mission(seed_scenario, "final(Y3) & final(Y4) & final(Y5) & !Y1 & !Y2")
    paths[r] = np.array(detour_free.paths[r])
    v = verify_paths(seed_scenario, parse(SEED_SPEC), paths)
    assert not v.ok and not v.satisfied
    assert any("no robot visits Y1" in p for p in v.problems)


def test_forbidden_visit_fails(seed_scenario, seed_result):
    paths = paths_of(seed_result)
    # robot 2 makes a round trip into Y2 ([9, 11] x [1.5, 5]) from its start
    start = paths[2][0]
    paths[2] = np.vstack([[start], [[8.5, 1.0]], [[10.0, 3.0]], [[8.5, 1.0]], paths[2][1:]])
    v = verify_paths(seed_scenario, parse(SEED_SPEC), paths)
    assert any("'!Y2' is false" in p and "robot 2" in p for p in v.problems)


def test_wrong_end_fails(seed_scenario, seed_result):
    paths = paths_of(seed_result)
    ends_y3 = [i for i, p in enumerate(paths) if 16 < p[-1][0] < 19 and 7 < p[-1][1] < 9.5]
    assert ends_y3
    paths[ends_y3[0]] = paths[ends_y3[0]][:-1]  # stop one waypoint early, on an edge outside Y3
    v = verify_paths(seed_scenario, parse(SEED_SPEC), paths)
    assert any("no robot ends in Y3" in p for p in v.problems)


def test_wrong_start_and_count_fail(seed_scenario, seed_result):
    paths = paths_of(seed_result)
    moved = [p.copy() for p in paths]
    moved[0][0] += 0.5
    v = verify_paths(seed_scenario, parse(SEED_SPEC), moved)
    assert any("not at the robot's start" in p for p in v.problems)
    v = verify_paths(seed_scenario, parse(SEED_SPEC), paths[:2])
    assert any("3 robot(s)" in p for p in v.problems)


def test_sliding_along_a_region_boundary_is_not_a_visit():
    from petriplan.scenario import scenario_from_dict

    s = scenario_from_dict(
        {
            "workspace": [0, 0, 10, 10],
            "regions": {"A": {"box": [4, 4, 6, 6]}},
            "robots": [[1, 4]],
        }
    )
    along = [np.array([[1, 4], [4, 4], [6, 4], [9, 4]], dtype=float)]
    assert verify_paths(s, parse("!A"), along).ok
    assert not verify_paths(s, parse("A"), along).ok
    through = [np.array([[1, 4], [5, 5], [9, 4]], dtype=float)]
    assert verify_paths(s, parse("A & !final(A)"), through).ok


def test_robot_radius_is_checked_in_2d():
    from petriplan.scenario import scenario_from_dict

    data = {
        "workspace": [0, 0, 10, 10],
        "obstacles": [{"box": [4, 4, 6, 6]}],
        "regions": {"A": {"box": [8, 8, 9.5, 9.5]}},
        "robots": [[1, 5]],
    }
    near = [np.array([[1, 5], [3.8, 5.0], [3.8, 7], [8.5, 8.5]], dtype=float)]  # 0.2 from it
    assert verify_paths(scenario_from_dict(data), parse("final(A)"), near).ok
    wide = scenario_from_dict({**data, "robot_radius": 0.5})
    v = verify_paths(wide, parse("final(A)"), near)
    assert any("within robot_radius of an obstacle" in p for p in v.problems)
    clear = [np.array([[1, 5], [3.0, 5.0], [3.0, 7], [8.5, 8.5]], dtype=float)]
    assert verify_paths(wide, parse("final(A)"), clear).ok
