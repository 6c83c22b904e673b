"""The Petri-net LTL planner against the product baseline: the same satisfiability on small
instances, the same optimum for the composed MILP at the baseline's horizon, hard collisions,
suffix cycles, and the infeasibility proofs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from petriplan.errors import InputError
from petriplan.geometry import decompose
from petriplan.petri import team_model
from petriplan.planners.result import PlanStatus
from petriplan.planners.temporal.common import check_plan, quotient, team_letters
from petriplan.planners.temporal.petri import LtlPetriOptions, plan_ltl_petri
from petriplan.planners.temporal.product import ProductOptions, plan_product
from petriplan.scenario import scenario_from_dict
from petriplan.spec.regex import parse_regex, regex_automaton


def ltl_automaton(formula):
    pytest.importorskip("spot")
    from petriplan.spec.ltl import ltl_automaton as translate

    return translate(formula)


def parse_ltl(text, names):
    pytest.importorskip("spot")
    from petriplan.spec.ltl import parse_ltl as parse

    return parse(text, names)


EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
GRID = {
    "name": "grid",
    "workspace": [0, 0, 5, 3],
    "decomposition": {"method": "rectangular", "cell_size": 1},
    "regions": {"A": {"box": [4, 2, 5, 3]}, "B": {"box": [4, 0, 5, 1]}, "C": {"box": [2, 1, 3, 2]}},
    "robots": [[0.5, 0.5], [0.5, 2.5]],
}
FORMULAS = [
    "F (A & F B) & G !C",
    "F A & F B & G !C",
    "G F A & G F B",
    "!A U B",
    "F (A & B)",
    "G !A & F A",
    "F (A & X B)",
    "F (C & X (A & B))",
    "F G (A | C) & G !B",
    "(!A & !B) U C & F (A & B)",
]


@pytest.fixture(scope="module")
def grid():
    sc = scenario_from_dict(GRID)
    d = decompose(sc)
    return sc, team_model(d, sc.robots)


def _team(model, n):
    return model.with_robots(model.robot_places[:n])


@pytest.mark.parametrize("text", FORMULAS)
@pytest.mark.parametrize("n", [1, 2])
def test_petri_and_product_agree_on_satisfiability(grid, text, n):
    sc, model = grid
    m = _team(model, n)
    aut = ltl_automaton(parse_ltl(text, sc.region_names))
    base = plan_product(m, aut)
    mine = plan_ltl_petri(m, aut, LtlPetriOptions(mu=0))
    assert base.status in (PlanStatus.OPTIMAL, PlanStatus.INFEASIBLE)
    assert mine.status.has_plan == base.status.has_plan, (mine.message, base.message)
    if mine.status.has_plan:
        check_plan(aut, team_letters(m, aut), mine.runs, mine.cycle_runs)
        if not base.is_lasso and not mine.is_lasso:
            # the baseline is optimal over all plans that stop
            assert mine.stats.metrics.distance >= base.objective - 1e-9
    else:
        assert mine.status == PlanStatus.INFEASIBLE
        assert mine.stats.proof in ("structural", "quotient")


@pytest.mark.parametrize(
    "text", ["F (A & F B) & G !C", "F A & F B & G !C", "F (A & B)", "F (A & X B)"]
)
def test_composed_milp_reaches_the_baselines_optimum(grid, text):
    """At the baseline's horizon the k-step MILP (distance only) finds a plan exactly as cheap:
    both search the same words, one exhaustively."""
    sc, model = grid
    aut = ltl_automaton(parse_ltl(text, sc.region_names))
    base = plan_product(model, aut)
    assert base.status == PlanStatus.OPTIMAL and not base.is_lasso
    mine = plan_ltl_petri(
        model, aut, LtlPetriOptions(mu=0, method="composed", k=base.k, suffix="never")
    )
    assert mine.status == PlanStatus.OPTIMAL
    assert mine.objective == pytest.approx(base.objective, abs=1e-6)


def test_hard_collisions_match_the_collision_free_product(grid):
    sc, model = grid
    aut = ltl_automaton(parse_ltl("F (A & B) & G !C", sc.region_names))
    base = plan_product(model, aut, ProductOptions(collisions="avoid"))
    assert base.status == PlanStatus.OPTIMAL
    mine = plan_ltl_petri(
        model,
        aut,
        LtlPetriOptions(method="composed", k=base.k, suffix="never", collisions="hard"),
    )
    assert mine.objective == pytest.approx(base.objective, abs=1e-6)  # no congestion term
    runs = mine.runs
    for i in range(runs.shape[1]):
        assert len(set(runs[:, i])) == runs.shape[0]
    for i in range(1, runs.shape[1]):
        moved = runs[:, i] != runs[:, i - 1]
        assert not set(runs[moved, i]) & set(runs[:, i - 1])
    # auto with hard collisions goes straight to the composed MILP
    auto = plan_ltl_petri(model, aut, LtlPetriOptions(collisions="hard"))
    assert auto.status.has_plan and auto.method == "ltl-petri-milp"
    shared = model.with_robots(np.array([model.robot_places[0]] * 2))
    with pytest.raises(InputError, match="distinct cells"):
        plan_ltl_petri(shared, aut, LtlPetriOptions(collisions="hard"))


def test_suffix_cycle_with_the_composed_milp(grid):
    """One robot cannot stop in A and B at once: the plan ends in a cycle."""
    sc, model = grid
    m = _team(model, 1)
    aut = ltl_automaton(parse_ltl("G F A & G F B & G !C", sc.region_names))
    base = plan_product(m, aut)
    assert base.is_lasso
    k = max(base.k, base.cycle_runs.shape[1] - 1)
    mine = plan_ltl_petri(m, aut, LtlPetriOptions(mu=0, method="composed", k=k, suffix="always"))
    assert mine.status == PlanStatus.OPTIMAL and mine.is_lasso
    assert mine.cycle_runs[0, 0] == mine.cycle_runs[0, -1] == mine.runs[0, -1]
    total = mine.stats.metrics.distance + mine.stats.cycle.distance
    assert total <= base.objective + 1e-6
    assert {"A", "B"} <= {g for w in mine.cycle_word for g in _names(w, mine.propositions)}


def _names(mask, props):
    return [p for i, p in enumerate(props) if mask >> i & 1]


def test_stage_method_plans_the_seed_like_mission(seed_model):
    _d, model = seed_model
    aut = ltl_automaton(parse_ltl("F (Y1 & F Y3) & G !Y2", model.region_names))
    plan = plan_ltl_petri(model, aut)
    assert plan.status == PlanStatus.FEASIBLE and plan.method == "ltl-petri-stages"
    assert plan.stats.stage_search.stages == 2


def test_structural_proofs():
    """Walls of forbidden regions: no robot can reach y3 (RMTool's env_test mission)."""
    from petriplan.scenario import load_scenario

    sc = load_scenario(EXAMPLES / "ltl_rmtool_env_test.yaml")
    m = team_model(decompose(sc), sc.robots)
    aut = ltl_automaton(parse_ltl("F y3 & F y4 & G !(y1 | y2 | y5 | y6)", sc.region_names))
    plan = plan_ltl_petri(m, aut)
    assert plan.status == PlanStatus.INFEASIBLE and plan.stats.proof == "structural"
    assert plan_product(m, aut).status == PlanStatus.INFEASIBLE
    ok = ltl_automaton(parse_ltl("F y3 & F y4 & G !(y1 | y5)", sc.region_names))
    p, q = plan_ltl_petri(m, ok), plan_product(m, ok)
    assert p.status.has_plan and q.objective == pytest.approx(20.0)
    assert p.stats.metrics.distance == pytest.approx(20.0)


def test_quotient_decides_orderings(grid):
    """Entering the overlap of two regions shows one of them first: the quotient product
    proves 'never A or B until both' infeasible (no automaton pruning can)."""
    sc = scenario_from_dict(
        {
            **GRID,
            "regions": {"A": {"box": [3, 0, 5, 2]}, "B": {"box": [4, 0, 5, 3]}},
        }
    )
    m = team_model(decompose(sc), sc.robots)
    aut = ltl_automaton(parse_ltl("!(A | B) U (A & B)", sc.region_names))
    plan = plan_ltl_petri(m, aut)
    assert plan.status == PlanStatus.INFEASIBLE and plan.stats.proof == "quotient"
    assert plan_product(m, aut).status == PlanStatus.INFEASIBLE
    q = quotient(m, team_letters(m, aut))
    assert q.model.n_places < m.n_places


def test_quotient_plan_is_realised(grid):
    sc, model = grid
    aut = ltl_automaton(parse_ltl("F (A & B)", sc.region_names))
    plan = plan_ltl_petri(model, aut, LtlPetriOptions(method="auto", stages=_no_stages()))
    assert plan.method == "ltl-petri-quotient" and plan.status == PlanStatus.FEASIBLE
    check_plan(aut, team_letters(model, aut), plan.runs)


def _no_stages():
    from petriplan.planners.temporal.stages import StageBudget

    return StageBudget(max_candidates=0)


REGEXES = [
    "[!C]* ; A ; [!C]* ; B",
    ".* ; [A & B]",
    "[!A]* ; B ; [!C]* ; A",
    ". ; C ; [!C]",
    "[!A & !B]* ; C ; .* ; [A | B]",
]


@pytest.mark.parametrize("text", REGEXES)
@pytest.mark.parametrize("n", [1, 2])
def test_agreement_on_regular_missions_without_spot(grid, text, n):
    """The same agreement for regular missions, which need no Spot."""
    sc, model = grid
    m = _team(model, n)
    aut = regex_automaton(parse_regex(text, sc.region_names))
    base = plan_product(m, aut)
    mine = plan_ltl_petri(m, aut, LtlPetriOptions(mu=0))
    assert mine.status.has_plan == base.status.has_plan, (mine.message, base.message)
    if base.status.has_plan:
        check_plan(aut, team_letters(m, aut), mine.runs, mine.cycle_runs)
        assert mine.stats.metrics.distance >= base.objective - 1e-9
        if base.k > 0:
            comp = plan_ltl_petri(
                m, aut, LtlPetriOptions(mu=0, method="composed", k=base.k, suffix="never")
            )
            assert comp.objective == pytest.approx(base.objective, abs=1e-6)


def test_regular_mission_on_the_net(grid):
    sc, model = grid
    aut = regex_automaton(parse_regex("[!C]* ; A ; [!C]* ; B", sc.region_names))
    base = plan_product(model, aut)
    mine = plan_ltl_petri(model, aut, LtlPetriOptions(mu=0))
    assert mine.status.has_plan and base.status == PlanStatus.OPTIMAL
    assert mine.stats.metrics.distance >= base.objective - 1e-9
    comp = plan_ltl_petri(
        model, aut, LtlPetriOptions(mu=0, method="composed", k=base.k, suffix="never")
    )
    assert comp.objective == pytest.approx(base.objective, abs=1e-6)


def test_options_are_checked():
    with pytest.raises(InputError):
        LtlPetriOptions(collisions="maybe")
    with pytest.raises(InputError):
        LtlPetriOptions(k=0)
    with pytest.raises(InputError):
        LtlPetriOptions(method="magic")
    with pytest.raises(InputError):
        LtlPetriOptions(suffix="sometimes")


def test_stats_are_typed_and_written_flat(grid):
    """A stage plan's statistics are a PetriStats; the plan file writes its blocks flat, the
    stage path and the attempts as nested lists."""
    from petriplan.io.plan_json import stats_document
    from petriplan.planners.temporal import AutomatonSize, PetriStats, StageSearch

    sc, model = grid
    aut = regex_automaton(parse_regex("[!C]* ; A ; [!C]* ; B", sc.region_names))
    plan = plan_ltl_petri(model, aut)
    st = plan.stats
    assert plan.method == "ltl-petri-stages" and isinstance(st, PetriStats)
    assert st.automaton == AutomatonSize(states=5, edges=9, states_used=5, edge_cubes=9)
    assert st.stage_search == StageSearch(
        stages=3, path=((1, 2), (2, 3), (3, 4)), candidates_tried=4
    )
    assert st.cycle is None and st.proof is None and st.attempts == plan.attempts
    doc = stats_document(st)
    assert set(doc) == {
        "places", "transitions", "robots", "automaton_states", "automaton_edges",
        "automaton_states_used", "automaton_edge_cubes", "collisions", "exact_reading",
        "variables", "integer_variables", "binary_variables", "equalities", "inequalities",
        "nonzeros", "k", "stages", "stage_path", "candidates_tried", "solve_seconds",
        "objective", "distance", "congestion", "moves", "solved_by", "lam", "mu", "attempts",
        "seconds",
    }  # fmt: skip
    assert doc["stage_path"] == [[1, 2], [2, 3], [3, 4]] and doc["exact_reading"] is True
    assert doc["distance"] == st.metrics.distance == 6.0 and doc["collisions"] == "soft"
    assert doc["attempts"] == [
        {"k": 0, "status": "stages-found", "seconds": st.attempts[0].seconds, "objective": 1006.0}
    ]


def test_composed_stats_and_a_horizon_too_short(grid):
    """The composed plan reports its horizon search; below the horizon the mission needs, the
    plan is infeasible with the proof "horizon" (not a proof) and the search's attempts."""
    from petriplan.io.plan_json import stats_document
    from petriplan.planners.temporal import HorizonSearch, PetriStats

    sc, model = grid
    aut = regex_automaton(parse_regex("[!C]* ; A ; [!C]* ; B", sc.region_names))
    plan = plan_ltl_petri(model, aut, LtlPetriOptions(method="composed", refine=False))
    st = plan.stats
    assert plan.status == PlanStatus.OPTIMAL and isinstance(st, PetriStats)
    assert st.horizon == HorizonSearch(k_lower=4, k_cap=30) and st.k == plan.k == 6
    doc = stats_document(st)
    assert {"k_lower", "k_cap", "mip_gap", "variables", "lam", "mu"} <= set(doc)
    assert not {"stages", "stage_path", "quotient_places", "proof", "cycle_steps"} & set(doc)
    short = plan_ltl_petri(model, aut, LtlPetriOptions(method="composed", k_max=3))
    assert short.status == PlanStatus.INFEASIBLE and short.stats.proof == "horizon"
    assert "within k = 3 steps (k_max)" in short.message
    assert [a.label for a in short.stats.attempts] == ["infeasible"]
