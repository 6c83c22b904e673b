"""Robots' own tasks with temporal missions (issue 12): a co-safe task is done once its robot
has read a good prefix of it, planned jointly with the team's LTL / regex / HOA mission on the
coloured net (the mission AND "eventually #task:NAME"), checked on the robot's own path, by
every planner; a task that is not co-safe is refused."""

from __future__ import annotations

import json
import random

import pytest
import yaml
from shapely.geometry import LineString, Point, Polygon

from petriplan.cli import main
from petriplan.errors import InputError
from petriplan.pipeline.temporal import plan_ltl_mission, plan_temporal
from petriplan.planners.temporal import LtlPetriOptions
from petriplan.scenario import scenario_from_dict
from petriplan.spec.automata import Automaton, Edge, Guard, accepts_lasso, with_eventually

PICK = [[0, 4], [4, 4], [4, 6], [0, 6]]
DROP = [[8, 0], [12, 0], [12, 2], [8, 2]]
A = [[4, 0], [6, 0], [6, 2], [4, 2]]
B = [[6, 4], [8, 4], [8, 6], [6, 6]]
GRID = {"decomposition": "rectangular", "cell_size": 2.0}


def data(**extra):
    return {
        "name": "pick",
        "workspace": [0, 0, 12, 6],
        "regions": {"Pick": PICK, "Drop": DROP, "A": A, "B": B},
        # a starts near Pick, b near Drop: seeing both regions is cheapest split between them
        "robots": [{"name": "a", "at": [1, 1]}, {"name": "b", "at": [11, 5]}],
        "spec": "true",
        **extra,
    }


def enters(path, poly) -> float | None:
    """How far along ``path`` (a fraction of its length) it first enters ``poly``."""
    if len(path) < 2:
        return 0.0 if Polygon(poly).buffer(-1e-9).contains(Point(path[0])) else None
    line = LineString(path)
    hit = line.intersection(Polygon(poly).buffer(-1e-9))
    if hit.is_empty:
        return None
    pts = [Point(c) for g in getattr(hit, "geoms", [hit]) for c in g.coords]
    return min(line.project(p) for p in pts) / max(line.length, 1e-12)


# -- the flag automaton on its own ----------------------------------------------------------


def _letters(n_props, rng, n):
    out = []
    while len(out) < n:
        x = rng.randrange(1 << n_props)
        if not out or out[-1] != x:
            out.append(x)
    return out


def test_with_eventually_is_the_mission_and_eventually_each_flag():
    # "F a" over {a}: a state-based Büchi automaton written by hand (stutter invariant)
    fa = Automaton(
        ("a",),
        2,
        0,
        frozenset({1}),
        (
            Edge(0, 0, Guard.of([(0, 1)])),
            Edge(0, 1, Guard.of([(1, 0)])),
            Edge(1, 1, Guard.of([(0, 0)])),
        ),
        "hoa",
        "F a",
        stutter_invariant=True,
        cosafe=True,
    )
    both = with_eventually(fa, ["t", "u"])
    assert both.propositions == ("a", "t", "u") and both.cosafe and both.stutter_invariant
    assert with_eventually(fa, []) is fa
    rng = random.Random(7)
    for _ in range(300):
        word = _letters(3, rng, rng.randint(1, 5))
        expected = any(x & 1 for x in word) and any(x & 2 for x in word)
        expected = expected and any(x & 4 for x in word)
        assert accepts_lasso(both, word) == expected, word


def test_with_eventually_adds_no_letters_to_a_mission_that_is_not_stutter_invariant():
    # "X a" over {a} (the second letter holds a): a flag that changes alone must not count
    # as the mission's next letter
    xa = Automaton(
        ("a",),
        3,
        0,
        frozenset({2}),
        (
            Edge(0, 1, Guard.of([(0, 0)])),
            Edge(1, 2, Guard.of([(1, 0)])),
            Edge(2, 2, Guard.of([(0, 0)])),
        ),
        "hoa",
        "X a",
    )
    e = with_eventually(xa, ["t"])
    a, t = 1, 2
    assert accepts_lasso(e, [0, t, a])  # {}, {t}, {a}: the mission reads {}, {a}
    assert not accepts_lasso(e, [0, t])  # the mission reads {} forever
    assert not accepts_lasso(e, [0, a])  # no flag
    assert accepts_lasso(e, [a | t])  # {a,t} forever: the mission reads a, a, ...
    assert accepts_lasso(e, [0, a, a | t])
    assert accepts_lasso(e, [t, 0, a, 0])  # the mission reads {}, {a}, {}
    assert not accepts_lasso(e, [t, 0, 0 | t])  # a repeated letter is one the mission reads
    assert not accepts_lasso(xa, [0, 0, a])


# -- planning -------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def spot():
    return pytest.importorskip("spot")


def test_an_ltl_mission_and_a_task_done_by_its_own_robot(spot):
    sc = scenario_from_dict(data())
    task = {"a": "F (Pick & F Drop)"}
    res = plan_ltl_mission(sc, "F Pick & F Drop", tasks=task, **GRID)
    assert res.plan.has_plan and res.verdict.ok
    a, b = res.paths
    t_pick, t_drop = enters(a, PICK), enters(a, DROP)
    assert t_pick is not None and t_drop is not None and t_pick < t_drop
    assert res.tasks == task and "the robots' own tasks: a: F (Pick & F Drop)" in res.plan.message
    # a's cells show Pick, then Drop
    cells = res.model.cell_of(res.plan.runs)[0]
    labels = res.decomposition.labels
    names = list(res.decomposition.region_names)
    pick = [i for i, c in enumerate(cells) if labels[c, names.index("Pick")]]
    drop = [i for i, c in enumerate(cells) if labels[c, names.index("Drop")]]
    assert pick and drop and min(pick) < max(drop)
    # the same mission without the task is cheaper, split between the robots
    split = plan_ltl_mission(sc, "F Pick & F Drop", tasks={}, **GRID)
    assert split.plan.has_plan and split.verdict.ok
    assert enters(split.paths[0], DROP) is None or enters(split.paths[0], PICK) is None


@pytest.mark.parametrize("method", ["stages", "composed", "auto"])
def test_every_petri_method_plans_a_task(spot, method):
    sc = scenario_from_dict(data())
    res = plan_ltl_mission(
        sc, "F B", tasks={"b": "F (Pick & F Drop)"}, petri=LtlPetriOptions(method=method), **GRID
    )
    assert res.plan.has_plan and res.verdict.ok, res.plan.message
    b = res.paths[1]
    assert enters(b, PICK) is not None and enters(b, DROP) is not None


def test_the_product_baseline_plans_a_task(spot):
    sc = scenario_from_dict(data())
    res = plan_ltl_mission(sc, "F B", planner="product", tasks={"a": "F (Pick & F Drop)"}, **GRID)
    assert res.plan.has_plan and res.verdict.ok
    a = res.paths[0]
    assert enters(a, PICK) < enters(a, DROP)


def test_a_lasso_mission_and_a_task(spot):
    sc = scenario_from_dict(data())
    mission = "G F A & G F B & G !(A & B)"  # A and B in turn, forever: a suffix cycle
    res = plan_ltl_mission(sc, mission, tasks={"a": "F (Pick & F Drop)"}, **GRID)
    assert res.plan.has_plan and res.plan.is_lasso and res.verdict.ok
    a = res.paths[0]
    assert enters(a, PICK) is not None and enters(a, PICK) < enters(a, DROP)


def test_a_regex_mission_and_a_task(spot):
    sc = scenario_from_dict(data())
    res = plan_ltl_mission(sc, "(true)* ; B", kind="regex", tasks={"a": "F Drop"}, **GRID)
    assert res.plan.has_plan and res.verdict.ok
    assert enters(res.paths[0], DROP) is not None


def wall_world(tmp_path=None):
    """a and b are ground robots; a low wall across the workspace blocks them (drones pass)."""
    d = data(
        types={"ground": {}},
        obstacles=[{"box": [5.8, 0, 6.2, 6], "blocks": ["ground"]}],
        robots=[
            {"name": "a", "at": [1, 1], "type": "ground"},
            {"name": "b", "at": [11, 5], "type": "ground"},
        ],
    )
    return d


def test_a_task_behind_a_wall_is_infeasible(spot, tmp_path, capsys):
    sc = scenario_from_dict(wall_world())
    res = plan_ltl_mission(sc, "F Pick", tasks={"a": "F Drop"}, **GRID)  # Drop is behind it
    assert res.plan.status.value == "infeasible" and res.verdict is None
    path = tmp_path / "wall.yaml"
    path.write_text(yaml.safe_dump(wall_world()))
    argv = ["plan", str(path), "--ltl", "F Pick", "--task", "a:F Drop", "-q"]
    assert main([*argv, "--decomposition", "rectangular", "--cell-size", "2"]) == 3


def test_a_task_that_is_not_cosafe_is_refused(spot, tmp_path, capsys):
    sc = scenario_from_dict(data(tasks={"a": "G F Pick"}))
    with pytest.raises(InputError, match="not co-safe") as err:
        plan_temporal(sc, ltl="F Drop", **GRID)
    assert err.value.field == "tasks"
    path = tmp_path / "pick.yaml"
    path.write_text(yaml.safe_dump(data()))
    assert main(["plan", str(path), "--ltl", "F Drop", "--task", "a:G Pick", "-q"]) == 2
    err_text = capsys.readouterr().err
    assert "not co-safe" in err_text and "tasks" in err_text and "Traceback" not in err_text


def test_the_cli_plans_a_task_with_ltl_and_verify_checks_it(spot, tmp_path):
    path = tmp_path / "pick.yaml"
    path.write_text(yaml.safe_dump(data()))
    out = tmp_path / "plan.json"
    argv = ["plan", str(path), "--ltl", "F B", "--task", "a:F (Pick & F Drop)"]
    argv += ["--decomposition", "rectangular", "--cell-size", "2", "--out", str(out), "-q"]
    assert main(argv) == 0
    doc = json.loads(out.read_text())
    assert doc["verified"] is True
    assert [r.get("task") for r in doc["robots"]] == ["F (Pick & F Drop)", None]
    assert main(["verify", str(path), str(out), "-q"]) == 0
    # a task the trajectories do not do: verify says so (exit 3)
    doc["robots"][0]["task"] = "F Drop & G !Pick"
    out.write_text(json.dumps(doc))
    assert main(["verify", str(path), str(out), "-q"]) == 3
    # the scenario's own task is planned too
    path.write_text(yaml.safe_dump(data(tasks={"b": "F Pick"})))
    argv = ["plan", str(path), "--ltl", "F A", "--decomposition", "rectangular"]
    assert main([*argv, "--cell-size", "2", "--out", str(out), "-q"]) == 0
    doc = json.loads(out.read_text())
    b = [r for r in doc["robots"] if r["name"] == "b"][0]
    assert b["task"] == "F Pick" and enters([p[1:] for p in b["timed"]], PICK) is not None


def test_a_task_reads_the_crossing_between_two_cells(spot):
    # A and B touch but share no region: on the edge between them the robot is in neither, so
    # "(A | B) U C" cannot be done by walking A -> B -> C (the verifier reads that instant)
    sc = scenario_from_dict(
        {
            "name": "abc",
            "workspace": [0, 0, 6, 1],
            "regions": {
                "A": [[1, 0], [3, 0], [3, 1], [1, 1]],
                "B": [[3, 0], [5, 0], [5, 1], [3, 1]],
                "C": [[5, 0], [6, 0], [6, 1], [5, 1]],
            },
            "robots": [{"name": "a", "at": [1.5, 0.5]}, {"name": "b", "at": [0.5, 0.5]}],
        }
    )
    grid = {"decomposition": "rectangular", "cell_size": 1.0}
    res = plan_ltl_mission(sc, "F B", tasks={"a": "(A | B) U C"}, **grid)
    assert res.plan.status.value == "infeasible"
    res = plan_ltl_mission(sc, "F B", tasks={"a": "A U (!A & F C)"}, **grid)  # {} on the edge
    assert res.plan.has_plan and res.verdict.ok
