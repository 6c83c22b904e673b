"""Counts in temporal missions (issue 12): ``count(Y) >= 2`` holds at an instant when at least
two robots are in Y at once; parsed in LTL and regular expressions (comparisons rewritten with
``>=``), planned by the composed MILP (and the product baseline), read by the verifier on the
timed trajectories (three-valued with the robots' bodies)."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from petriplan.cli import main
from petriplan.errors import InputError, SpecError
from petriplan.pipeline.temporal import plan_ltl_mission
from petriplan.planners.temporal import LtlPetriOptions
from petriplan.scenario import scenario_from_dict
from petriplan.spec.automata import count_name, count_proposition
from petriplan.spec.regex import parse_regex, regex_automaton
from petriplan.verify.temporal import verify_timed

GRID = {"decomposition": "rectangular", "cell_size": 1.0}
GATE = [[2, 0], [5, 0], [5, 1], [2, 1]]
DEPOT = [[5, 0], [7, 0], [7, 1], [5, 1]]


def corridor(robots, **extra):
    """A corridor one cell high: cells 0-1, the Gate (2-4), the Depot (5-6)."""
    return {
        "name": "corridor",
        "workspace": [0, 0, 7, 1],
        "regions": {"Gate": GATE, "Depot": DEPOT},
        "robots": robots,
        "spec": "true",
        **extra,
    }


def two():
    return scenario_from_dict(
        corridor([{"name": "a", "at": [0.5, 0.5]}, {"name": "b", "at": [1.5, 0.5]}])
    )


def in_region(res, name):
    """(N, k+1) bool: robot r is in region ``name`` at step i of the plan."""
    cells = res.model.cell_of(res.plan.runs)
    labels = res.decomposition.labels[:, list(res.decomposition.region_names).index(name)]
    return labels[cells]


@pytest.fixture(scope="module")
def spot():
    return pytest.importorskip("spot")


# -- parsing --------------------------------------------------------------------------------


def test_count_propositions_are_named_and_read_back():
    assert count_name("Depot@ground", 2) == "count(Depot@ground)>=2"
    assert count_proposition("count(Depot@ground)>=2") == ("Depot@ground", 2)
    assert count_proposition("count(Y)>=10") == ("Y", 10)
    assert count_proposition("Depot") is None and count_proposition("count(Y) >= 2") is None


def test_ltl_counts_are_rewritten_with_at_least(spot):
    from petriplan.spec.ltl import parse_ltl

    team = {"robots": ["a", "b", "c"], "types": ["ground"]}
    f = parse_ltl("G count(Y) <= 1 & F count(Y@ground) == 2", ["Y"], **team)
    assert set(f.propositions) == {"count(Y)>=2", "count(Y@ground)>=2", "count(Y@ground)>=3"}
    # >= 1 is the region itself, > 0 likewise, >= 0 is true
    g = parse_ltl("F count(Y) >= 1 & G count(Y) >= 0 & F count(Y@a) > 0", ["Y"], **team)
    assert set(g.propositions) == {"Y", "Y@a"}


@pytest.mark.parametrize(
    ("text", "column", "fragment"),
    [
        ("F count(Y) >= 4", 3, "counts up to 4 robots, but the team has 3"),
        ("F (A & count(Z) >= 2)", 14, "unknown region 'Z'"),
        ("F count(Y@gr) >= 2", 11, "unknown robot or type 'gr'"),
        ("F count(final(Y)) >= 2", 3, "final(...) is not part of temporal missions"),
        ("F count(Y) 2", 3, "expected count(REGION) OP N"),
    ],
)
def test_bad_ltl_counts_are_spec_errors_at_their_column(spot, text, column, fragment):
    from petriplan.spec.ltl import parse_ltl

    with pytest.raises(SpecError) as err:
        parse_ltl(text, ["Y", "A"], robots=["a", "b", "c"], types=["ground"])
    assert err.value.column == column and fragment in err.value.message


def test_regex_counts():
    team = {"robots": ["a", "b", "c"], "types": ["ground"]}
    r = parse_regex(".* ; [count(Y) >= 2 & !count(Y@ground) != 1]", ["Y"], **team)
    assert set(r.propositions) == {"count(Y)>=2", "Y@ground", "count(Y@ground)>=2"}
    aut = regex_automaton(r)
    assert "count(Y)>=2" in aut.propositions
    with pytest.raises(SpecError) as err:
        parse_regex(".* ; count(Y) > 3", ["Y"], **team)
    assert err.value.column == 6 and "the team has 3" in err.value.message


# -- planning -------------------------------------------------------------------------------


def test_two_of_three_robots_in_the_depot_at_once(spot):
    sc = scenario_from_dict(
        corridor(
            [
                {"name": "a", "at": [0.5, 0.5]},
                {"name": "b", "at": [1.5, 0.5]},
                {"name": "c", "at": [3.5, 0.5]},
            ]
        )
    )
    for planner in ("petri", "product"):
        res = plan_ltl_mission(sc, "F count(Depot) >= 2", planner=planner, **GRID)
        assert res.plan.has_plan and res.verdict.ok, res.plan.message
        depot = in_region(res, "Depot")
        assert (depot.sum(axis=0) >= 2).any()  # two robots in the Depot at the same step
        assert any("count(Depot)>=2" in x for x in res.verdict.word)


def test_at_most_one_robot_in_the_gate_changes_the_plan(spot):
    sc = two()
    fast = LtlPetriOptions(k=6)  # the shortest horizon: both robots pass the Gate together
    free = plan_ltl_mission(sc, "F count(Depot) >= 2", petri=fast, **GRID)
    assert free.plan.has_plan and free.verdict.ok
    assert (in_region(free, "Gate").sum(axis=0) >= 2).any()
    mission = "F count(Depot) >= 2 & G count(Gate) <= 1"
    one = plan_ltl_mission(sc, mission, **GRID)
    assert one.plan.has_plan and one.verdict.ok
    assert (in_region(one, "Gate").sum(axis=0) <= 1).all()
    assert (in_region(one, "Depot").sum(axis=0) >= 2).any()
    assert one.plan.k > free.plan.k
    # within the short horizon, one at a time is impossible
    assert not plan_ltl_mission(sc, mission, petri=fast, **GRID).plan.has_plan
    # the product baseline reads the counts on its joint states
    prod = plan_ltl_mission(sc, mission, planner="product", **GRID)
    assert prod.plan.has_plan and prod.verdict.ok
    assert (in_region(prod, "Gate").sum(axis=0) <= 1).all()


def test_the_stage_method_refuses_counts(spot):
    with pytest.raises(InputError) as err:
        plan_ltl_mission(
            two(), "F count(Depot) >= 2", petri=LtlPetriOptions(method="stages"), **GRID
        )
    assert err.value.field == "method"


def test_a_regex_count_mission(spot):
    res = plan_ltl_mission(two(), ".* ; [count(Depot) == 2]", kind="regex", **GRID)
    assert res.plan.has_plan and res.verdict.ok
    assert (in_region(res, "Depot").sum(axis=0) == 2).any()


def test_a_hoa_count_mission(spot):
    from petriplan.spec.hoa import to_hoa
    from petriplan.spec.ltl import ltl_automaton, parse_ltl

    sc = two()
    team = {"robots": sc.robot_names, "types": sc.type_names}
    aut = ltl_automaton(parse_ltl("F count(Depot) >= 2", sc.region_names, **team))
    res = plan_ltl_mission(sc, to_hoa(aut), kind="hoa", **GRID)
    assert res.plan.has_plan and res.verdict.ok
    assert (in_region(res, "Depot").sum(axis=0) >= 2).any()


def test_cli_counts(spot, tmp_path, capsys):
    path = tmp_path / "corridor.yaml"
    team = [
        {"name": "a", "at": [0.5, 0.5], "type": "ground"},
        {"name": "b", "at": [1.5, 0.5], "type": "ground"},
        {"name": "c", "at": [3.5, 0.5], "type": "drone"},
    ]
    path.write_text(yaml.safe_dump(corridor(team, types={"ground": {}, "drone": {}})))
    argv = ["plan", str(path), "--decomposition", "rectangular", "--cell-size", "1", "-q"]
    # more robots than the team has: a mistake in the mission
    assert main([*argv, "--ltl", "F count(Depot) >= 4"]) == 2
    err = capsys.readouterr().err
    assert "the team has 3" in err and "Traceback" not in err
    # three ground robots, but the team has two: no plan
    assert main([*argv, "--ltl", "F count(Depot@ground) >= 3", "--planner", "product"]) == 3
    assert main([*argv, "--ltl", "F count(Depot@ground) >= 2"]) == 0


# -- the verifier ---------------------------------------------------------------------------


def test_the_verifier_rejects_a_plan_that_breaks_a_count(spot):
    from petriplan.spec.ltl import parse_ltl

    sc = two()
    team = {"robots": sc.robot_names, "types": sc.type_names}
    mission = parse_ltl("F count(Depot) >= 2 & G count(Gate) <= 1", sc.region_names, **team)
    # both robots walk side by side along the corridor: both in the Gate at once
    together = [
        np.array([[0, 0.5, 0.5], [6, 5.5, 0.5]]),
        np.array([[0, 1.5, 0.5], [5, 6.5, 0.5]]),
    ]
    verdict = verify_timed(sc, mission, together)
    assert verdict.satisfied is False and not verdict.ok
    assert any("count(Gate)>=2" in x for x in verdict.word)
    # one after the other: b is out of the Gate before a enters it
    apart = [
        np.array([[0, 0.5, 0.5], [4, 0.5, 0.5], [9, 5.5, 0.5]]),
        np.array([[0, 1.5, 0.5], [4, 6.5, 0.5]]),
    ]
    assert verify_timed(sc, mission, apart).ok
    # the same, read with bodies of radius 0.4: a waits with its body partly in the Gate
    # while b is in it: the count is undecided
    close = [
        np.array([[0, 0.5, 0.5], [1, 1.7, 0.5], [4, 1.7, 0.5], [9, 5.5, 0.5]]),
        np.array([[0, 1.5, 0.5], [0.5, 2.5, 0.5], [4, 6.5, 0.5]]),
    ]
    assert verify_timed(sc, mission, close).ok
    bodies = verify_timed(sc, mission, close, radius=0.4)
    assert not bodies.ok and any("undecided" in p for p in bodies.problems)
