"""Heterogeneous teams planned end to end (issue 12): types restrict moves, selectors force
robots, counts hold exactly, bad missions are refused, the coloured net does not grow with the
robots of a type."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Point, box

from petriplan.cli import main
from petriplan.errors import InputError, SpecError
from petriplan.geometry import decompose
from petriplan.petri.colours import coloured_team
from petriplan.pipeline import plan_mission
from petriplan.planners.result import PlanStatus
from petriplan.scenario import load_scenario, scenario_from_dict

ROOT = Path(__file__).resolve().parent.parent
HETERO = ROOT / "examples" / "hetero.yaml"

# A corridor world: a low wall across the middle that only ground robots must go around (by
# the gap at its top), and a pond at the bottom right that ground robots avoid.
WALL = [9.8, 0, 10.2, 8]
POND = [[14, 0], [20, 0], [20, 3], [14, 3]]


def world(robots, spec, **extra):
    data = {
        "name": "corridor",
        "workspace": [0, 0, 20, 10],
        "obstacles": [{"box": WALL, "blocks": ["ground"]}],
        "types": {"ground": {"avoid": ["Pond"]}, "drone": {}},
        "regions": {
            "Pond": POND,
            "Goal": [[16, 4], [19, 4], [19, 6], [16, 6]],
            "Pad": [[1, 4], [3, 4], [3, 6], [1, 6]],
        },
        "robots": robots,
        "spec": spec,
        **extra,
    }
    return scenario_from_dict(data)


def ground(name, x, y):
    return {"name": name, "at": [x, y], "type": "ground"}


def drone(name, x, y):
    return {"name": name, "at": [x, y], "type": "drone"}


def cells_of(result):
    return result.model.cell_of(result.plan.runs)


def test_a_drone_crosses_the_low_wall_that_a_ground_robot_goes_around():
    sc = world([ground("g1", 8, 2), drone("d1", 8, 3)], "final(Goal@g1) & final(Goal@d1)")
    res = plan_mission(sc, decomposition="rectangular", cell_size=0.5)
    assert res.plan.has_plan and res.verdict.ok
    wall = box(*WALL)
    g_path, d_path = (LineString(p) for p in res.paths)
    assert not g_path.intersects(wall.buffer(-1e-9)), "the ground robot crossed the low wall"
    assert d_path.intersects(wall.buffer(-1e-6)), "the drone went round: the wall is no shortcut"
    # the ground robot goes round the wall's top end (y > 8), the drone does not need to
    assert max(p[1] for p in res.paths[0]) > 8 > max(p[1] for p in res.paths[1])
    assert g_path.length > d_path.length + 4


def test_ground_robots_never_enter_the_pond():
    # the pond is the short way to the goal for a robot starting below it
    sc = world([ground("g1", 12, 1), drone("d1", 12, 2)], "final(Goal@ground) & final(Goal@d1)")
    res = plan_mission(sc, decomposition="rectangular", cell_size=0.5)
    assert res.plan.has_plan and res.verdict.ok
    pond = shapely.Polygon(POND).buffer(-1e-9)
    assert not LineString(res.paths[0]).intersects(pond)
    d = res.decomposition
    pond_cells = d.cells_in_region("Pond")
    assert not np.isin(cells_of(res)[0], pond_cells).any()


def test_the_verifier_refuses_a_ground_path_through_the_pond():
    from petriplan.verify import verify_paths

    sc = world([ground("g1", 12, 1)], "final(Goal)")
    straight = np.array([[12, 1], [17, 1], [17.5, 5]])  # through the pond
    verdict = verify_paths(sc, sc.parse_spec(), [straight])
    assert not verdict.ok
    assert any("g1 (ground)" in p and "may not be" in p for p in verdict.problems)
    around = np.array([[12, 1], [12, 5], [17.5, 5]])
    assert verify_paths(sc, sc.parse_spec(), [around]).ok


def test_a_named_robot_is_the_one_that_goes():
    # g2 is far from Pad, g1 right next to it: final(Pad@g2) must send g2 all the same
    sc = world([ground("g1", 2.5, 3), ground("g2", 8, 9)], "final(Pad@g2)")
    res = plan_mission(sc, decomposition="rectangular", cell_size=1.0)
    assert res.plan.has_plan and res.verdict.ok
    pad = shapely.Polygon([[1, 4], [3, 4], [3, 6], [1, 6]]).buffer(-1e-9)
    assert pad.contains(Point(res.paths[1][-1]))
    assert not pad.contains(Point(res.paths[0][-1]))
    # "some robot" lets the nearest go
    anyone = plan_mission(sc, "final(Pad)", decomposition="rectangular", cell_size=1.0)
    assert pad.contains(Point(anyone.paths[0][-1]))


@pytest.mark.parametrize(("op", "n", "expect"), [(">=", 2, 2), ("==", 1, 1), ("<=", 0, 0)])
def test_counts_hold_exactly(op, n, expect):
    robots = [ground("g1", 1, 1), ground("g2", 1, 2), ground("g3", 1, 3)]
    sc = world(robots, f"count(final(Pad@ground)) {op} {n} & final(Goal)")
    res = plan_mission(sc, decomposition="rectangular", cell_size=1.0)
    assert res.plan.has_plan and res.verdict.ok
    pad = shapely.Polygon([[1, 4], [3, 4], [3, 6], [1, 6]]).buffer(-1e-9)
    ends = sum(pad.contains(Point(p[-1])) for p in res.paths)
    assert ends == expect
    assert any(
        shapely.Polygon([[16, 4], [19, 4], [19, 6], [16, 6]]).contains(Point(p[-1]))
        for p in res.paths
    )


def test_a_count_of_distinct_visitors():
    robots = [ground("g1", 1, 1), ground("g2", 1, 2), drone("d1", 1, 9)]
    sc = world(robots, "count(Pad@ground) >= 2")
    res = plan_mission(sc, decomposition="rectangular", cell_size=1.0)
    assert res.plan.has_plan and res.verdict.ok
    pad = shapely.Polygon([[1, 4], [3, 4], [3, 6], [1, 6]]).buffer(-1e-9)
    assert sum(LineString(p).intersects(pad) for p in res.paths[:2]) == 2


def test_more_robots_of_a_type_than_it_has_is_infeasible_exit_3(capsys):
    robots = [ground("g1", 1, 1), ground("g2", 1, 2), drone("d1", 1, 9)]
    sc = world(robots, "count(final(Pad@ground)) >= 3")
    res = plan_mission(sc, decomposition="rectangular", cell_size=1.0)
    assert res.plan.status == PlanStatus.INFEASIBLE
    # the shipped example: 4 robots, 3 of them ground robots
    assert main(["plan", str(HETERO), "--spec", "count(final(Depot@ground)) >= 4"]) == 3
    assert "status    infeasible" in capsys.readouterr().out


def test_bad_missions_are_input_errors(tmp_path, capsys):
    path = tmp_path / "s.yaml"
    path.write_text(HETERO.read_text())
    cases = [
        ("final(Dock@boat)", "unknown robot or type 'boat'"),
        ("final(Dock@g9)", "unknown robot or type 'g9'"),
        ("count(final(Depot)) >= 5", "counts up to 5 robots, but the team has 4"),
        ("count(final(Depot)) >=", "integer"),
    ]
    for spec, fragment in cases:
        assert main(["plan", str(path), "--spec", spec, "-q"]) == 2, spec
        err = capsys.readouterr().err
        assert fragment in err and "Traceback" not in err, (spec, err)


def test_the_shipped_example_plans_and_its_file_names_robots(tmp_path):
    out = tmp_path / "plan.json"
    assert main(["plan", str(HETERO), "--out", str(out), "-q"]) == 0
    doc = json.loads(out.read_text())
    names = [(r["name"], r["type"]) for r in doc["robots"]]
    assert names == [("g1", "ground"), ("g2", "ground"), ("g3", "ground"), ("d1", "drone")]
    res = plan_mission(load_scenario(HETERO))
    assert [list(c) for c in cells_of(res)] == [r["cells"] for r in doc["robots"]]
    water = set(res.decomposition.cells_in_region("Water").tolist())
    for r in doc["robots"]:
        assert max(r["cells"]) < doc["decomposition"]["cells"]  # cells, not the net's places
        if r["type"] == "ground":
            assert not water & set(r["cells"])
    assert doc["stats"]["token_classes"] == ["ground", "drone"]
    assert main(["verify", str(HETERO), str(out)]) == 0


def test_the_coloured_net_does_not_grow_with_the_robots_of_a_type():
    def size(n_ground):
        robots = [ground(f"g{i}", 1 + 0.5 * i, 1) for i in range(n_ground)]
        sc = world([*robots, drone("d1", 1, 9)], "final(Goal@drone) & final(Pad@ground)")
        dec = decompose(sc, "rectangular", cell_size=1.0)
        team = coloured_team(
            dec, sc.robots, sc.parse_spec(), names=sc.robot_names, types=sc.robot_types
        )
        return team.model.n_places, team.model.n_transitions, team.model.n_robots

    small, large = size(2), size(12)
    assert small[:2] == large[:2] and (small[2], large[2]) == (3, 13)


def test_a_plain_team_keeps_the_plain_net():
    sc = load_scenario(ROOT / "examples" / "seed.yaml")
    dec = decompose(sc)
    team = coloured_team(
        dec, sc.robots, sc.parse_spec(), names=sc.robot_names, types=sc.robot_types
    )
    assert not team.model.coloured and team.model.n_places == dec.n_cells
    with pytest.raises(SpecError):
        sc.parse_spec("final(Y1@nobody)")
    with pytest.raises(InputError):
        coloured_team(
            dec,
            sc.robots,
            sc.parse_spec("count(final(Y3)) >= 4"),
            names=sc.robot_names,
            types=sc.robot_types,
        )


def test_hard_collisions_count_every_class_in_a_cell():
    from petriplan.petri.conflicts import check_runs

    # two types whose robots must pass each other in the corridor above the wall
    robots = [ground("g1", 8, 9), drone("d1", 12, 9), ground("g2", 13.5, 8.5)]
    sc = world(robots, "final(Pad@d1) & final(Goal@g1) & final(Goal@g2)")
    res = plan_mission(sc, decomposition="rectangular", cell_size=1.0, collisions="hard")
    assert res.plan.has_plan and res.verdict.ok
    m = res.model
    assert m.coloured and set(m.class_names) == {"g1", "d1", "g2"}  # all three named
    cells = cells_of(res)
    for step in range(cells.shape[1]):
        assert len(set(cells[:, step])) == cells.shape[0], f"two robots share a cell at {step}"
    verdict = check_runs(
        cells,
        n_cells=m.cells,
        src=m.cell_of(m.src),
        dst=m.cell_of(m.dst),
        starts=m.cell_of(m.robot_places),
    )
    assert verdict.ok, verdict.summary()


def test_a_3d_type_keeps_out_of_the_region_it_avoids():
    import yaml

    data = {
        "name": "h3d",
        "workspace": [0, 0, 0, 2.4, 2.0, 1.6],
        "obstacles": [{"box": [1.0, 0.0, 0.0, 1.3, 1.1, 1.6]}],
        "types": {"small": {}, "big": {"radius": 0.12, "avoid": ["C"]}},
        "regions": {
            "A": {"box": [0.2, 1.3, 0.4, 0.8, 1.8, 1.0]},
            "B": {"box": [1.6, 0.2, 0.4, 2.2, 0.8, 1.0]},
            "C": {"box": [1.6, 1.3, 0.4, 2.2, 1.8, 1.0]},
        },
        "robots": [
            {"name": "s1", "at": [0.3, 0.3, 0.5], "type": "small"},
            {"name": "b1", "at": [0.6, 0.3, 0.5], "type": "big"},
            {"name": "s2", "at": [0.3, 0.8, 0.5], "type": "small"},
        ],
        # b1 must reach B, and C lies on its shortest way from the start to B
        "spec": "final(C) & final(B@big) & final(A@s2)",
    }
    sc = scenario_from_dict(yaml.safe_load(yaml.safe_dump(data)))
    res = plan_mission(sc)
    assert res.plan.has_plan and res.verdict.ok
    lo, hi = np.array([1.6, 1.3, 0.4]) - 0.12, np.array([2.2, 1.8, 1.0]) + 0.12
    path = res.paths[1]
    samples = np.concatenate(
        [np.linspace(a, b, 50) for a, b in zip(path[:-1], path[1:], strict=True)]
    )
    inside = np.all((samples > lo + 1e-9) & (samples < hi - 1e-9), axis=1)
    assert not inside.any(), "the big drone entered C, which its type avoids"


def test_every_type_moves_at_its_own_speed(tmp_path):
    out = tmp_path / "plan.json"
    assert main(["plan", str(HETERO), "--out", str(out), "--speed", "1", "-q"]) == 0
    doc = json.loads(out.read_text())
    assert doc["timing"]["speeds"] == [0.5, 0.5, 0.5, 1.5]  # ground 0.5, drone 1.5 (types)
    for r, v in zip(doc["robots"], doc["timing"]["speeds"], strict=True):
        rows = np.asarray(r["timed"])
        step = np.linalg.norm(np.diff(rows[:, 1:], axis=0), axis=1)
        dt = np.diff(rows[:, 0])
        moving = step > 1e-9
        assert np.allclose(step[moving] / dt[moving], v), r["name"]
