"""Temporal missions (LTL, regex, HOA) of heterogeneous teams (issue 12): planned on the
coloured net, selectors ``Y1@r1`` / ``Y1@ground`` as propositions, robots kept out of their
types' zones (plan and verifier), collisions counted per cell over every class, the product
baseline agreeing with the Petri-net planner, bad selectors refused."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Point

from petriplan.cli import main
from petriplan.errors import SpecError
from petriplan.pipeline.temporal import plan_ltl_mission, plan_temporal
from petriplan.scenario import load_scenario, scenario_from_dict
from petriplan.spec.hoa import to_hoa
from petriplan.spec.regex import parse_regex, regex_automaton
from petriplan.verify.temporal import verify_timed

ROOT = Path(__file__).resolve().parent.parent
HETERO = ROOT / "examples" / "hetero.yaml"

# the corridor world of tests/test_hetero.py: a low wall only ground robots go around, a pond
# at the bottom right that ground robots avoid
WALL = [9.8, 0, 10.2, 8]
POND = [[14, 0], [20, 0], [20, 3], [14, 3]]
PAD = [[1, 4], [3, 4], [3, 6], [1, 6]]
RECT = {"decomposition": "rectangular"}


def world(robots):
    return scenario_from_dict(
        {
            "name": "corridor",
            "workspace": [0, 0, 20, 10],
            "obstacles": [{"box": WALL, "blocks": ["ground"]}],
            "types": {"ground": {"avoid": ["Pond"]}, "drone": {}},
            "regions": {"Pond": POND, "Goal": [[16, 4], [19, 4], [19, 6], [16, 6]], "Pad": PAD},
            "robots": robots,
        }
    )


def ground(name, x, y):
    return {"name": name, "at": [x, y], "type": "ground"}


def drone(name, x, y):
    return {"name": name, "at": [x, y], "type": "drone"}


def cells_of(res, cycle=False):
    runs = res.plan.cycle_runs if cycle else res.plan.runs
    return res.model.cell_of(runs)


def line(points):
    return LineString(points) if len(points) > 1 else Point(points[0])


def ground_rows(sc):
    return [r for r, t in enumerate(sc.robot_types) if t == "ground"]


def test_hetero_example_plans_and_ground_robots_keep_out_of_the_water(tmp_path, capsys):
    pytest.importorskip("spot")
    out = tmp_path / "plan.json"
    args = ["--ltl", "F Survey@drone & F Depot@ground", "--decomposition", "rectangular"]
    assert main(["plan", str(HETERO), *args, "--cell-size", "1", "--out", str(out), "-q"]) == 0
    raw = json.loads(out.read_text())
    assert raw["verified"] is True
    word = raw["temporal"]["word"]
    assert any("Survey@drone" in x for x in word) and any("Depot@ground" in x for x in word)
    sc = load_scenario(str(HETERO))
    water = shapely.Polygon(sc.region_polygons[sc.region_names.index("Water")])
    inner = water.buffer(-1e-6)
    robots = raw["robots"]
    for r in ground_rows(sc):
        assert robots[r]["type"] == "ground"
        assert not line(robots[r]["path"]).intersects(inner), "a ground robot in the water"
    # the cells of the plan file are cells of the decomposition (not places of the net)
    res = plan_temporal(
        sc, ltl="F Survey@drone & F Depot@ground", decomposition="rectangular", cell_size=1.0
    )
    water_cells = res.decomposition.cells_in_region("Water")
    for r in ground_rows(sc):
        assert not np.isin(robots[r]["cells"], water_cells).any()
        assert not np.isin(cells_of(res)[r], water_cells).any()
    assert np.isin(cells_of(res)[3], water_cells).any()  # the drone flies over the lake
    capsys.readouterr()
    assert main(["verify", str(HETERO), str(out)]) == 0
    assert "meets the mission" in capsys.readouterr().out


def test_the_named_robot_is_the_one_that_reaches():
    pytest.importorskip("spot")
    # g1 starts next to Pad, g2 far away: F Pad@g2 must send g2 all the same
    sc = world([ground("g1", 2.5, 3), ground("g2", 8, 9)])
    res = plan_ltl_mission(sc, "F Pad@g2", cell_size=1.0, **RECT)
    assert res.plan.has_plan and res.verdict.ok
    assert res.model.coloured
    pad = res.decomposition.cells_in_region("Pad")
    cells = cells_of(res)
    assert np.isin(cells[1], pad).any()
    assert not np.isin(cells[0], pad).any()  # g1 is not asked and stays out
    assert any("Pad@g2" in x for x in res.verdict.word)
    # "some robot": the nearest goes
    anyone = plan_ltl_mission(sc, "F Pad", cell_size=1.0, **RECT)
    assert np.isin(cells_of(anyone)[0], pad).any()
    assert not np.isin(cells_of(anyone)[1], pad).any()


def test_a_regex_names_a_robot():
    sc = world([ground("g1", 2.5, 3), ground("g2", 8, 9)])
    res = plan_temporal(sc, regex=".* ; Pad@g2", cell_size=1.0, **RECT)
    assert res.plan.has_plan and res.verdict.ok
    assert np.isin(cells_of(res)[1], res.decomposition.cells_in_region("Pad")).any()


def test_a_hoa_automaton_over_selectors():
    sc = world([ground("g1", 12, 1), drone("d1", 8, 3)])
    aut = regex_automaton(parse_regex(".* ; Goal@g1", sc.region_names, robots=["g1"], types=[]))
    res = plan_ltl_mission(sc, to_hoa(aut), kind="hoa", cell_size=2.0, **RECT)
    assert res.plan.has_plan and res.verdict.ok
    assert np.isin(cells_of(res)[0], res.decomposition.cells_in_region("Goal")).any()
    bad = to_hoa(aut).replace('"Goal@g1"', '"Goal@g7"')
    with pytest.raises(SpecError, match="unknown robot or type 'g7'"):
        plan_ltl_mission(sc, bad, kind="hoa", cell_size=2.0, **RECT)


def test_a_lasso_of_a_typed_team():
    pytest.importorskip("spot")
    sc = world([ground("g1", 12, 1), drone("d1", 8, 3)])
    res = plan_temporal(sc, ltl="G F Pad@d1 & G F Goal@d1 & G !Pad@g1", cell_size=2.0, **RECT)
    assert res.plan.has_plan and res.plan.is_lasso and res.verdict.ok
    cycle = res.verdict.cycle
    assert any("Pad@d1" in x for x in cycle) and any("Goal@d1" in x for x in cycle)
    doc_cells = [cells_of(res)[0], cells_of(res, cycle=True)[0]]
    pond = res.decomposition.cells_in_region("Pond")
    assert not any(np.isin(c, pond).any() for c in doc_cells)


def test_the_hetero_example_lasso_mission():
    pytest.importorskip("spot")
    sc = load_scenario(str(HETERO))
    # mu = 0: distance only (with the congestion term HiGHS takes its whole time limit to
    # prove the stage MILP optimal on this team)
    res = plan_temporal(sc, ltl="G F Dock@d1 & G F Depot@ground", cell_size=2.0, mu=0.0, **RECT)
    assert res.plan.has_plan and res.verdict.ok
    water = res.decomposition.cells_in_region("Water")
    for r in ground_rows(sc):
        assert not np.isin(cells_of(res)[r], water).any()
        if res.plan.cycle_runs is not None:
            assert not np.isin(cells_of(res, cycle=True)[r], water).any()


@pytest.mark.parametrize(
    "spec",
    [
        "F Goal@g1",
        "F Pond@ground",  # ground robots may not enter the pond: infeasible
        "F Pond@d1 & F Goal@ground",
        "F (Pad@d1 & Goal@g1)",
    ],
)
def test_product_and_petri_agree_on_feasibility(spec):
    pytest.importorskip("spot")
    sc = world([ground("g1", 12, 1), drone("d1", 8, 3)])
    got = {
        planner: plan_temporal(sc, ltl=spec, planner=planner, cell_size=2.0, **RECT)
        for planner in ("petri", "product")
    }
    feasible = {p: r.plan.has_plan for p, r in got.items()}
    assert feasible["petri"] == feasible["product"], feasible
    assert feasible["petri"] == (spec != "F Pond@ground")
    for r in got.values():
        if r.plan.has_plan:
            assert r.verdict.ok
            pond = r.decomposition.cells_in_region("Pond")
            assert not np.isin(cells_of(r)[0], pond).any()


@pytest.mark.parametrize("planner", ["petri", "product"])
def test_hard_collisions_count_every_class_in_a_cell(planner):
    pytest.importorskip("spot")
    # Goal is one cell: meeting there needs two robots (of two classes) in one cell
    sc = scenario_from_dict(
        {
            "name": "one",
            "workspace": [0, 0, 10, 4],
            "types": {"ground": {}, "drone": {}},
            "regions": {"Goal": [[6, 0], [8, 0], [8, 2], [6, 2]]},
            "robots": [ground("g1", 1, 1), drone("d1", 1, 3)],
        }
    )
    spec = "F (Goal@g1 & Goal@d1)"
    soft = plan_temporal(sc, ltl=spec, planner=planner, cell_size=2.0, **RECT)
    assert soft.plan.has_plan and soft.verdict.ok
    hard = plan_temporal(sc, ltl=spec, planner=planner, cell_size=2.0, collisions="hard", **RECT)
    assert not hard.plan.has_plan
    apart = plan_temporal(
        sc, ltl="F Goal@g1 & F Goal@d1", planner=planner, cell_size=2.0, collisions="hard", **RECT
    )
    assert apart.plan.has_plan and apart.verdict.ok
    cells = cells_of(apart)
    assert (cells[0] != cells[1]).all()


def test_the_verifier_keeps_a_ground_robot_out_of_the_pond():
    sc = world([ground("g1", 12, 1)])
    mission = parse_regex(".* ; Goal", sc.region_names)
    through = np.array([[0, 12, 1], [5, 17, 1], [6, 17.5, 5]], dtype=float)
    verdict = verify_timed(sc, mission, [through])
    assert verdict.satisfied and not verdict.ok
    assert any("g1 (ground)" in p and "may not be" in p for p in verdict.problems)
    around = np.array([[0, 12, 1], [4, 12, 5], [9.5, 17.5, 5]], dtype=float)
    assert verify_timed(sc, mission, [around]).ok


def test_selector_letters_in_the_verifiers_word():
    sc = world([ground("g1", 2, 2), drone("d1", 12, 5)])
    team = {"robots": ["g1", "d1"], "types": ["ground", "drone"]}
    mission = parse_regex(".* ; [Pad@g1 & Pad@ground & !Pad@d1]", sc.region_names, **team)
    g1 = np.array([[0, 2, 2], [1, 2, 5]], dtype=float)
    d1 = np.array([[0, 12, 5], [1, 12, 5]], dtype=float)
    verdict = verify_timed(sc, mission, [g1, d1])
    assert verdict.ok, verdict.problems
    assert ("Pad", "Pad@g1", "Pad@ground") in verdict.word
    # the drone in Pad instead: Pad@d1 holds, Pad@g1 not
    stays = np.array([[0, 2, 2], [1, 2, 2]], dtype=float)
    flies = np.array([[0, 12, 5], [1, 2, 5]], dtype=float)
    verdict = verify_timed(sc, mission, [stays, flies])
    assert not verdict.satisfied
    assert ("Pad", "Pad@d1") in verdict.word


@pytest.mark.parametrize(
    ("option", "text", "column"),
    [
        ("ltl", "F Pad@g9", 7),
        ("ltl", "F Pad@ground & G !Pod@d1", 19),
        ("ltl", "F count(Pad) ", 3),  # a count needs a comparison
        ("regex", ".* ; Pad@g9", 10),
        ("regex", "count(Pad)", 11),
        ("ltl", "F count(Pad@g9) >= 1", 13),
        ("regex", "count(Pad) >= 3", 1),  # beyond the team of two
    ],
)
def test_bad_selectors_are_spec_errors(option, text, column):
    if option == "ltl":
        pytest.importorskip("spot")
    sc = world([ground("g1", 12, 1), drone("d1", 8, 3)])
    with pytest.raises(SpecError) as err:
        plan_temporal(sc, cell_size=2.0, **{option: text}, **RECT)
    assert err.value.column == column
    assert "unknown" in str(err.value) or "count" in str(err.value)


def test_an_unknown_selector_is_exit_2(capsys):
    assert main(["plan", str(HETERO), "--regex", ".* ; Dock@d9", "-q"]) == 2
    err = capsys.readouterr().err
    assert "unknown robot or type 'd9'" in err and "column" in err
