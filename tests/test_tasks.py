"""Robots' own tasks (issue 12): a local LTL task is done by its robot, never split between two,
planned jointly with the team's mission on the coloured net, and checked on the robot's path."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml
from shapely.geometry import LineString, Polygon

from petriplan.cli import main
from petriplan.errors import InputError
from petriplan.pipeline import plan_mission
from petriplan.scenario import scenario_from_dict

pytest.importorskip("spot")

PICK = [[1, 4], [3, 4], [3, 5.5], [1, 5.5]]
DROP = [[9, 0.5], [11, 0.5], [11, 2], [9, 2]]


def data(**extra):
    return {
        "name": "pick",
        "workspace": [0, 0, 12, 6],
        "regions": {"Pick": PICK, "Drop": DROP},
        # a starts near Pick, b near Drop: the cheapest way to see both regions splits them
        "robots": [{"name": "a", "at": [2, 1]}, {"name": "b", "at": [10, 5]}],
        "spec": "true",
        **extra,
    }


def enters(path, poly) -> float | None:
    """The fraction of the path's length at which it first enters ``poly`` (None: never)."""
    line = LineString(path)
    hit = line.intersection(Polygon(poly).buffer(-1e-9))
    if hit.is_empty:
        return None
    return min(line.project(p) for p in _points(hit)) / max(line.length, 1e-12)


def _points(geom):
    from shapely.geometry import Point

    parts = getattr(geom, "geoms", [geom])
    return [Point(c) for g in parts for c in g.coords]


def test_the_task_is_done_by_its_robot_never_split():
    sc = scenario_from_dict(data())
    res = plan_mission(
        sc, decomposition="rectangular", cell_size=1.0, tasks={"a": "F (Pick & F Drop)"}
    )
    assert res.plan.has_plan and res.verdict.ok
    a, b = res.paths
    t_pick, t_drop = enters(a, PICK), enters(a, DROP)
    assert t_pick is not None and t_drop is not None and t_pick < t_drop
    assert "the robots' own tasks: a: F (Pick & F Drop)" in res.plan.message
    # the same demand as a team mission is cheaper split between the two robots
    split = plan_mission(sc, "Pick & Drop", decomposition="rectangular", cell_size=1.0)
    assert split.plan.objective < res.plan.objective
    assert enters(split.paths[0], DROP) is None or enters(split.paths[1], PICK) is None


def test_two_tasks_and_a_team_mission_together():
    sc = scenario_from_dict(data(spec="final(Drop)"))
    tasks = {"a": "F Pick", "b": "F Pick & G !Drop"}
    res = plan_mission(sc, decomposition="rectangular", cell_size=1.0, tasks=tasks)
    assert res.plan.has_plan and res.verdict.ok
    a, b = res.paths
    assert enters(a, PICK) is not None and enters(b, PICK) is not None
    assert enters(b, DROP) is None  # b's own task forbids Drop, so a ends there
    assert Polygon(DROP).contains(LineString(a).interpolate(1.0, normalized=True))


def test_the_verifier_refuses_a_path_that_skips_the_task():
    from petriplan.pipeline.boolean import task_automata
    from petriplan.verify import verify_paths

    sc = scenario_from_dict(data())
    auts = task_automata(sc, {"a": "F (Pick & F Drop)"})
    wrong_order = [np.array([[2, 1], [10, 1], [10, 3], [2, 3], [2, 4.5]]), np.array([[10, 5]])]
    verdict = verify_paths(sc, sc.parse_spec(), wrong_order, tasks=auts)
    assert not verdict.ok and any("robot a does not do its task" in p for p in verdict.problems)
    right = [np.array([[2, 1], [2, 4.5], [2, 3], [10, 3], [10, 1]]), np.array([[10, 5]])]
    assert verify_paths(sc, sc.parse_spec(), right, tasks=auts).ok


def planned_with_task(tmp_path):
    """The scenario with a's task ``F (Pick & F Drop)`` written to a file and planned by the
    CLI: ``(scenario path, plan path, the plan command)``."""
    path = tmp_path / "pick.yaml"
    path.write_text(yaml.safe_dump(data(tasks={"a": "F (Pick & F Drop)"})))
    out = tmp_path / "plan.json"
    argv = ["plan", str(path), "--decomposition", "rectangular", "--cell-size", "1"]
    assert main([*argv, "--out", str(out), "-q"]) == 0
    return path, out, argv


def test_tasks_from_the_scenario_and_the_command_line(tmp_path, capsys):
    _, out, argv = planned_with_task(tmp_path)
    doc = json.loads(out.read_text())
    a = [r for r in doc["robots"] if r["name"] == "a"][0]["path"]
    assert enters(a, PICK) is not None and enters(a, DROP) is not None
    # --task wins over the scenario's task for that robot
    assert main([*argv, "--task", "a:F Drop", "--out", str(out), "-q"]) == 0
    a = [r for r in json.loads(out.read_text())["robots"] if r["name"] == "a"][0]["path"]
    assert enters(a, PICK) is None and enters(a, DROP) is not None


@pytest.mark.parametrize(
    ("extra", "args", "fragment"),
    [
        ({"tasks": {"c": "F Pick"}}, [], "no robot is called 'c'"),
        ({"tasks": {"a": ""}}, [], "expected an LTL formula"),
        ({}, ["--task", "aF Pick"], "expected ROBOT:LTL"),
        ({}, ["--task", "z:F Pick"], "a task for 'z', which is no robot"),
        ({}, ["--task", "a:F Nowhere"], "Nowhere"),
        ({}, ["--task", "a:G Pick", "--ltl", "F Drop"], "is not co-safe"),
        ({"tasks": {"a": "G F Pick"}}, ["--ltl", "F Drop"], "is not co-safe"),
    ],
)
def test_bad_tasks_are_input_errors(tmp_path, capsys, extra, args, fragment):
    path = tmp_path / "pick.yaml"
    path.write_text(yaml.safe_dump(data(**extra)))
    assert main(["plan", str(path), *args, "-q"]) == 2
    err = capsys.readouterr().err
    assert fragment in err and "Traceback" not in err, err


def test_a_task_that_fails_where_its_robot_starts():
    sc = scenario_from_dict(data())
    with pytest.raises(InputError, match="fails where it starts"):
        plan_mission(sc, tasks={"b": "G Pick"})  # b starts outside Pick


def test_plan_files_carry_the_task_and_verify_checks_it(tmp_path):
    path, out, _ = planned_with_task(tmp_path)
    doc = json.loads(out.read_text())
    assert [r.get("task") for r in doc["robots"]] == ["F (Pick & F Drop)", None]
    assert main(["verify", str(path), str(out)]) == 0
    # a task the paths do not do: verify says so (exit 3)
    doc["robots"][0]["task"] = "F Drop & G !Pick"
    out.write_text(json.dumps(doc))
    assert main(["verify", str(path), str(out)]) == 3


def test_temporal_missions_refuse_tasks_that_are_not_cosafe_in_the_library_too():
    from petriplan.pipeline.temporal import plan_temporal

    sc = scenario_from_dict(data(tasks={"a": "G F Pick"}))
    with pytest.raises(InputError, match="not co-safe") as err:
        plan_temporal(sc, ltl="F Drop")
    assert err.value.field == "tasks"


def test_a_task_reads_the_shared_edge_between_two_regions_as_the_verifier_does():
    """``(A | B) U C`` with A and B side by side: on their shared edge the robot is in neither
    (the verifier's crossing letter), so the task cannot go A -> B -> C; the Boolean planner's
    task memory reads that letter too, so a plan exists only when C can be entered from inside A
    or B and the
    mission is infeasible when it cannot -- never a plan the verifier rejects (regions are read
    by their interiors)."""
    regions = {
        "A": {"box": [0, 0, 4, 2]},
        "B": {"box": [4, 0, 8, 2]},
        "C": {"box": [8, 0, 10, 2]},
    }
    sc = scenario_from_dict(
        {
            "name": "edge",
            "workspace": [0, 0, 10, 2],
            "regions": regions,
            "robots": [{"name": "r", "at": [1, 1]}],
            "decomposition": {"method": "rectangular", "cell_size": 1.0},
            "tasks": {"r": "(A | B) U C"},
        }
    )
    res = plan_mission(sc, "true")
    assert res.plan.status.value == "infeasible"
    ok = scenario_from_dict(
        {
            "name": "edge-ok",
            "workspace": [0, 0, 10, 2],
            # A overlaps C: the robot enters C while still in A
            "regions": {"A": {"box": [0, 0, 8.5, 2]}, "C": {"box": [8, 0, 10, 2]}},
            "robots": [{"name": "r", "at": [1, 1]}],
            "decomposition": {"method": "rectangular", "cell_size": 1.0},
            "tasks": {"r": "A U C"},
        }
    )
    done = plan_mission(ok, "true")
    assert done.plan.has_plan and done.verdict is not None and done.verdict.ok
