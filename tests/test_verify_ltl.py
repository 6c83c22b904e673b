"""Temporal verification on timed trajectories (exact words from hand-made trajectories,
lassos, failures) and the whole road: plans verified on the continuous paths, the plan file's
``timed`` trajectories on one clock."""

from __future__ import annotations

import json
import sys

import numpy as np
import pytest

from petriplan.scenario import scenario_from_dict
from petriplan.spec.hoa import read_hoa
from petriplan.spec.regex import parse_regex
from petriplan.verify.temporal import team_word, verify_timed

STRIP = {
    "name": "strip",
    "workspace": [0, 0, 10, 2],
    "obstacles": [{"box": [4.5, 1.5, 5.5, 2]}],
    "regions": {"A": {"box": [2, 0, 4, 2]}, "B": {"box": [6, 0, 8, 2]}, "C": {"box": [4, 0, 6, 2]}},
    "robots": [[1, 0.5], [9, 0.5]],
}


@pytest.fixture(scope="module")
def strip():
    return scenario_from_dict(STRIP)


def line(t0, x0, t1, x1, y=0.5):
    return np.array([[t0, x0, y], [t1, x1, y]], dtype=float)


def test_word_of_one_robot_crossing_regions(strip):
    r0 = line(0, 1, 8, 9)  # crosses A (x 2..4), C (4..6), B (6..8) at unit speed
    r1 = np.array([[0, 9, 0.5], [8, 9, 0.5]])
    word, times = team_word(strip, [r0, r1])
    # A and C share an edge: on it the robot is in neither interior (shrunk by the tolerance),
    # so the crossing shows the empty letter, as the planners' crossing letter says
    assert word == [(), ("A",), (), ("C",), (), ("B",), ()]
    assert times == pytest.approx([0, 1, 3, 3, 5, 5, 7], abs=1e-6)


def test_word_of_two_robots_and_waiting(strip):
    r0 = np.array([[0, 1, 0.5], [2, 3, 0.5], [6, 3, 0.5]])  # into A at t=1, waits there
    r1 = np.array([[0, 9, 0.5], [4, 9, 0.5], [6, 7, 0.5]])  # waits, then into B at t=5
    word, times = team_word(strip, [r0, r1])
    assert word == [(), ("A",), ("A", "B")]
    assert times == pytest.approx([0, 1, 5])


def test_a_regular_mission_and_its_failure(strip):
    ok = [line(0, 1, 8, 9), np.array([[0, 9, 0.5], [8, 9, 0.5]])]
    r = parse_regex(".* ; A ; .* ; B", strip.region_names)
    v = verify_timed(strip, r, ok)
    assert v.ok and v.satisfied and v.word[-1] == ()
    back = [line(0, 9, 8, 1), line(0, 1, 8, 1)]  # robot 0 must start at its start
    v = verify_timed(strip, r, back)
    assert not v.ok
    assert any("robot 0: the trajectory does not start" in p for p in v.problems)


def test_ltl_verdict_names_the_false_conjunct(strip):
    pytest.importorskip("spot")
    from petriplan.spec.ltl import parse_ltl

    f = parse_ltl("F (A & F B) & G !C", strip.region_names)
    trs = [line(0, 1, 8, 9), np.array([[0, 9, 0.5], [8, 9, 0.5]])]
    v = verify_timed(strip, f, trs)
    assert not v.ok and not v.satisfied
    assert any("'G !C' is false" in p for p in v.problems)
    g = parse_ltl("F (A & F B)", strip.region_names)
    assert verify_timed(strip, g, trs).ok


GF_A_GF_B = """HOA: v1
States: 1
Start: 0
AP: 2 "A" "B"
Acceptance: 2 Inf(0)&Inf(1)
--BODY--
State: 0
[!0&!1] 0
[0&!1] 0 {0}
[!0&1] 0 {1}
[0&1] 0 {0 1}
--END--"""


def test_lasso_words(strip):
    """Robot 0 shuttles between A and B forever, robot 1 stays: G F A & G F B holds on the
    lasso, not on the prefix alone."""
    aut = read_hoa(GF_A_GF_B)
    pre = [line(0, 1, 3, 3), np.array([[0, 9, 0.5], [3, 9, 0.5]])]  # into A
    cyc = [
        np.array([[3, 3, 0.5], [4.5, 4.2, 0.9], [6, 7, 0.5], [10, 3, 0.5]]),
        np.array([[3, 9, 0.5], [10, 9, 0.5]]),
    ]
    # the segment (3, .5) -> (4.2, .9) -> (7, .5) avoids the obstacle [4.5, 5.5] x [1.5, 2]
    v = verify_timed(strip, aut, pre, cycle=cyc)
    assert v.ok, v.problems
    assert v.word == ((), ("A",))
    assert ("B",) in v.cycle and v.cycle[-1] == ("A",)
    assert not verify_timed(strip, aut, pre).ok  # stopping in A never shows B again


def test_geometric_failures(strip):
    r = parse_regex(".*", strip.region_names)
    through = [np.array([[0, 1, 0.5], [4, 5, 1.8], [8, 9, 0.5]]), line(0, 9, 8, 9)]
    v = verify_timed(strip, r, through)
    assert any("segment" in p and "obstacle" in p for p in v.problems)
    backwards = [np.array([[0, 1, 0.5], [2, 2, 0.5], [1, 3, 0.5]]), line(0, 9, 8, 9)]
    assert any("times decrease" in p for p in verify_timed(strip, r, backwards).problems)
    assert not verify_timed(strip, r, [line(0, 1, 1, 1)]).ok  # one trajectory for two robots
    open_cycle = [line(8, 1, 9, 2), line(8, 9, 9, 9)]
    v = verify_timed(strip, r, [line(0, 1, 8, 1), line(0, 9, 8, 9)], cycle=open_cycle)
    assert any("cycle does not start and end" in p for p in v.problems)


# --------------------------------------------------------------------------------------------
# the whole road


def _check_document(doc, result):
    robots = doc["robots"]
    assert len(robots) == result.scenario.n_robots
    ends = []
    for entry in robots:
        timed = np.asarray(entry["timed"])
        assert timed.shape[1] == 1 + len(entry["start"])
        assert timed[0, 0] == 0.0 and (np.diff(timed[:, 0]) >= -1e-12).all()
        assert np.allclose(timed[0, 1:], entry["start"])
        ends.append(timed[-1, 0])
    assert np.allclose(ends, ends[0])  # one clock for the team: everybody is done together
    json.dumps(doc, allow_nan=False)


@pytest.mark.parametrize("planner", ["petri", "product"])
def test_seed_like_mission_verified_on_continuous_paths(seed_scenario, planner):
    pytest.importorskip("spot")
    from petriplan.pipeline.temporal import ltl_plan_document, plan_ltl_mission

    r = plan_ltl_mission(seed_scenario, "F (Y1 & F Y3) & G !Y2", planner=planner)
    assert r.plan.status.has_plan and r.verdict.ok
    word = [set(x) for x in r.verdict.word]
    assert all("Y2" not in x for x in word)
    first_y1 = next(i for i, x in enumerate(word) if "Y1" in x)
    assert any("Y3" in x for x in word[first_y1:])
    doc = ltl_plan_document(r)
    _check_document(doc, r)
    t = doc["temporal"]
    assert t["class"] == "obligation" and t["cosafe"] is False and t["lasso"] is False
    assert t["word"] == [list(x) for x in r.verdict.word]


def test_not_cosafe_formula_gets_a_suffix_cycle(seed_scenario):
    pytest.importorskip("spot")
    from petriplan.pipeline.temporal import ltl_plan_document, plan_ltl_mission

    one = scenario_from_dict(
        {
            "name": "one",
            "workspace": [0, 0, 20, 10],
            "obstacles": [
                [list(p) for p in o.exterior.coords[:-1]] for o in seed_scenario.obstacles
            ],
            "regions": {
                n: [list(p) for p in g.exterior.coords[:-1]]
                for n, g in seed_scenario.regions.items()
            },
            "robots": [[1, 1]],
        }
    )
    r = plan_ltl_mission(one, "G F Y3 & G F Y5 & G !Y2")
    assert r.plan.is_lasso and r.verdict.ok and r.verdict.cycle
    assert r.classification["cosafe"] is False and "suffix cycle" in r.classification["guarantee"]
    doc = ltl_plan_document(r)
    entry = doc["robots"][0]
    cyc = np.asarray(entry["timed_cycle"])
    assert cyc[0, 0] == pytest.approx(np.asarray(entry["timed"])[-1, 0])
    assert np.allclose(cyc[0, 1:], cyc[-1, 1:])  # one period comes back
    assert entry["cycle_cells"][0] == entry["cycle_cells"][-1] == entry["cells"][-1]
    letters = {g for x in r.verdict.cycle for g in x}
    assert {"Y3", "Y5"} <= letters and "Y2" not in letters


def test_hoa_mission_through_the_pipeline(monkeypatch, seed_scenario):
    from petriplan.pipeline.temporal import plan_ltl_mission

    monkeypatch.setitem(sys.modules, "spot", None)  # HOA needs no Spot
    text = """HOA: v1
States: 2
Start: 0
AP: 2 "Y4" "Y2"
Acceptance: 1 Inf(0)
--BODY--
State: 0
[!0&!1] 0
[0&!1] 1
State: 1 {0}
[t] 1
--END--"""
    r = plan_ltl_mission(seed_scenario, text, kind="hoa", source="reach.hoa")
    assert r.verdict.ok and any("Y4" in x for x in r.verdict.word)
    bad = text.replace('"Y2"', '"Y9"')
    from petriplan.errors import SpecError

    with pytest.raises(SpecError, match="'Y9'"):
        plan_ltl_mission(seed_scenario, bad, kind="hoa", source="bad.hoa")


def test_3d_mission():
    pytest.importorskip("spot")
    from pathlib import Path

    from petriplan.pipeline.temporal import ltl_plan_document, plan_ltl_mission
    from petriplan.scenario import load_scenario

    sc = load_scenario(Path(__file__).resolve().parent.parent / "examples" / "small3d.yaml")
    r = plan_ltl_mission(sc, "F (A & F (B & F C))")
    assert r.verdict.ok
    doc = ltl_plan_document(r)
    assert len(doc["robots"][0]["timed"][0]) == 4  # [t, x, y, z]


def test_start_on_a_region_boundary_is_refused():
    """Refused when the scenario is read (for every mission kind), naming robot and region."""
    from petriplan.errors import ScenarioError

    with pytest.raises(ScenarioError, match=r"robots\[0\].*boundary of region A"):
        scenario_from_dict({**STRIP, "robots": [[2, 0.5], [9, 0.5]]})  # on A's boundary


def test_command_line_entry_point(tmp_path, seed_scenario):
    """plan_temporal is what `petriplan plan --ltl/--regex/--buchi` calls."""
    from petriplan.errors import InputError
    from petriplan.pipeline.temporal import plan_temporal, summary_lines

    hoa = tmp_path / "reach.hoa"
    hoa.write_text(
        'HOA: v1\nStates: 2\nStart: 0\nAP: 1 "Y4"\nAcceptance: 1 Inf(0)\n--BODY--\n'
        "State: 0\n[!0] 0\n[0] 1\nState: 1 {0}\n[t] 1\n--END--\n"
    )
    r = plan_temporal(seed_scenario, buchi=str(hoa), collisions="hard")
    assert r.verdict.ok and r.plan.method == "ltl-petri-milp"
    lines = summary_lines(r)
    assert lines[0].startswith("mission   hoa") and any(x.startswith("verified") for x in lines)
    r2 = plan_temporal(seed_scenario, regex=".* ; Y4", planner="product")
    assert r2.plan.status.value == "optimal"
    with pytest.raises(InputError, match="exactly one"):
        plan_temporal(seed_scenario, regex="Y1", buchi=str(hoa))
    with pytest.raises(InputError, match="file not found"):
        plan_temporal(seed_scenario, buchi=str(tmp_path / "missing.hoa"))
    with pytest.raises(InputError, match="Petri-net planner"):
        plan_temporal(seed_scenario, regex="Y1", planner="product", k=3)


@pytest.mark.parametrize(
    ("kind", "text"),
    [("regex", ".* ; Y1 ; [!Y2]* ; Y3"), ("hoa", None)],
)
def test_plan_files_are_verified_again(tmp_path, seed_scenario, kind, text):
    """A written plan file carries its mission and timed trajectories: verify it back, and
    catch a tampered one."""
    from petriplan.io.plan_json import to_json
    from petriplan.pipeline.temporal import (
        ltl_plan_document,
        plan_ltl_mission,
        verify_plan_document,
    )
    from petriplan.spec.hoa import read_hoa, to_hoa

    if kind == "hoa":
        text = to_hoa(read_hoa(GF_A_GF_B.replace('"A"', '"Y3"').replace('"B"', '"Y5"')))
    r = plan_ltl_mission(seed_scenario, text, kind=kind)
    doc = json.loads(to_json(ltl_plan_document(r)))
    assert verify_plan_document(seed_scenario, doc).ok
    rows = doc["robots"][0]["timed"]
    rows.insert(1, [rows[0][0], 6.0, 5.0])  # robot 0 jumps into an obstacle and back
    v = verify_plan_document(seed_scenario, doc)
    assert not v.ok and any("crosses an obstacle" in p for p in v.problems)
    for entry in doc["robots"]:  # nobody moves: the word is the start's letter forever
        entry["timed"] = entry["timed"][:1]
        entry.pop("timed_cycle", None)
    v = verify_plan_document(seed_scenario, doc)
    assert not v.satisfied and any("team's word" in p for p in v.problems)
