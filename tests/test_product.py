"""The transition-system x Büchi baseline on tiny instances: exact costs, lassos, the word
semantics (one letter change a step, the crossing letter), the caps, the reductions."""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.errors import InputError
from petriplan.geometry import decompose
from petriplan.petri import team_model
from petriplan.planners.result import PlanStatus
from petriplan.planners.temporal.common import plan_word, team_letters
from petriplan.planners.temporal.product import ProductOptions, plan_product
from petriplan.scenario import scenario_from_dict
from petriplan.spec.automata import letter_names
from petriplan.spec.regex import parse_regex, regex_automaton


def corridor(robots, regions=None):
    """A 1 x 5 corridor of unit cells (a move costs 1)."""
    sc = scenario_from_dict(
        {
            "name": "corridor",
            "workspace": [0, 0, 5, 1],
            "decomposition": {"method": "rectangular", "cell_size": 1},
            "regions": regions or {"A": {"box": [4, 0, 5, 1]}, "B": {"box": [2, 0, 3, 1]}},
            "robots": robots,
        }
    )
    d = decompose(sc)
    return sc, d, team_model(d, sc.robots)


def aut_of(text, sc):
    pytest.importorskip("spot")
    from petriplan.spec.ltl import ltl_automaton, parse_ltl

    return ltl_automaton(parse_ltl(text, sc.region_names))


def words_of(plan, model, aut):
    tl = team_letters(model, aut)
    pre, cyc = plan_word(tl, plan.runs, plan.cycle_runs)
    return [letter_names(x, tl.propositions) for x in pre], [
        letter_names(x, tl.propositions) for x in cyc
    ]


def test_exact_costs_in_a_corridor():
    sc, _d, m = corridor([[0.5, 0.5]])
    p = plan_product(m, aut_of("F A", sc))
    assert p.status == PlanStatus.OPTIMAL and p.objective == pytest.approx(4.0) and p.k == 4
    q = plan_product(m, aut_of("F (A & F B)", sc))
    assert q.objective == pytest.approx(6.0)
    w, c = words_of(q, m, aut_of("F (A & F B)", sc))
    assert w == [(), ("B",), (), ("A",), (), ("B",)] and c == []
    assert not q.is_lasso


def test_a_lasso_for_a_recurrence():
    sc, _d, m = corridor([[0.5, 0.5]])
    aut = aut_of("G F A & G F B", sc)
    p = plan_product(m, aut)
    assert p.status == PlanStatus.OPTIMAL and p.is_lasso
    assert p.stats.cycle.distance == pytest.approx(4.0)  # B <-> A, twice two hops
    assert p.cycle_runs[0, 0] == p.cycle_runs[0, -1] == p.runs[0, -1]
    _, cyc = words_of(p, m, aut)
    assert set(cyc) == {("A",), (), ("B",)}
    # with two robots, stopping in both regions is cheaper than any cycle
    sc2, _d, m2 = corridor([[0.5, 0.5], [1.5, 0.5]])
    p2 = plan_product(m2, aut_of("G F A & G F B", sc2))
    # robots in cells 0 and 1: one stops in B (cell 2), the other in A (cell 4): 1 + 4 = 2 + 3
    assert not p2.is_lasso and p2.objective == pytest.approx(5.0)


def test_next_sees_the_boundary_between_adjacent_regions():
    """B and A adjacent: a robot crossing from B into A shows the empty letter on the shared
    edge, so 'B then, next, A' needs a second robot already in A."""
    regions = {"A": {"box": [3, 0, 4, 1]}, "B": {"box": [2, 0, 3, 1]}}
    sc, _d, m = corridor([[0.5, 0.5]], regions)
    p = plan_product(m, aut_of("F (B & X A)", sc))
    assert p.status == PlanStatus.INFEASIBLE
    sc2, _d, m2 = corridor([[0.5, 0.5], [4.5, 0.5]], regions)
    q = plan_product(m2, aut_of("F (B & X A)", sc2))
    assert q.status == PlanStatus.OPTIMAL
    w, _ = words_of(q, m2, aut_of("F (B & X A)", sc2))
    w = [set(x) for x in w] + [set(w[-1])]
    assert any("B" in a and "A" in b for a, b in zip(w, w[1:], strict=False))


def test_one_letter_change_per_step():
    sc, _d, m = corridor([[1.5, 0.5], [3.5, 0.5]])  # next to B and next to A
    p = plan_product(m, aut_of("F (A & B)", sc))
    assert p.objective == pytest.approx(2.0)
    assert p.k == 2  # both robots enter a region: two steps, not one
    tl = team_letters(m, aut_of("F (A & B)", sc))
    changes = (tl.cell[p.runs[:, 1:]] != tl.cell[p.runs[:, :-1]]).sum(axis=0)
    assert changes.max() <= 1


def test_infeasible_missions_are_proven():
    sc, _d, m = corridor([[0.5, 0.5]])
    p = plan_product(m, aut_of("G !B & F A", sc))
    assert p.status == PlanStatus.INFEASIBLE and "no accepting run" in p.message
    sc2, _d, m2 = corridor([[4.5, 0.5]])
    q = plan_product(m2, aut_of("G !A", sc2))
    assert q.status == PlanStatus.INFEASIBLE and "first observation" in q.message


def test_symmetric_reduction_is_exact():
    sc, _d, m = corridor([[0.5, 0.5], [1.5, 0.5], [3.5, 0.5]])
    aut = aut_of("F (A & F (B & !A))", sc)
    sym = plan_product(m, aut)
    lab = plan_product(m, aut, ProductOptions(symmetric=False))
    assert sym.objective == pytest.approx(lab.objective)
    assert sym.stats.size.team_states < lab.stats.size.team_states
    assert sym.stats.size.team_states == 35  # multisets of 3 out of 5 cells
    assert lab.stats.size.team_states == 125


def test_collision_avoidance():
    sc, _d, m = corridor([[0.5, 0.5], [1.5, 0.5]])
    aut = aut_of("F (A & B)", sc)
    free = plan_product(m, aut)
    safe = plan_product(m, aut, ProductOptions(collisions="avoid"))
    assert safe.objective == pytest.approx(free.objective)
    for i in range(safe.runs.shape[1]):
        assert len(set(safe.runs[:, i])) == 2
    for i in range(1, safe.runs.shape[1]):  # a robot enters only a cell empty before the step
        moved = safe.runs[:, i] != safe.runs[:, i - 1]
        assert not set(safe.runs[moved, i]) & set(safe.runs[:, i - 1])
    sc2, _d, m2 = corridor([[0.5, 0.5], [0.6, 0.5]])
    with pytest.raises(InputError, match="distinct cells"):
        plan_product(m2, aut, ProductOptions(collisions="avoid"))


def test_caps_stop_with_a_clear_status():
    sc, _d, m = corridor([[0.5, 0.5], [1.5, 0.5], [3.5, 0.5]])
    aut = aut_of("F A & F B", sc)
    p = plan_product(m, aut, ProductOptions(max_states=20))
    assert p.status == PlanStatus.LIMIT
    assert "cap of 20 product states" in p.message and not p.has_plan
    q = plan_product(m, aut, ProductOptions(max_memory_mb=1e-4))
    assert q.status == PlanStatus.LIMIT and "memory cap" in q.message
    with pytest.raises(InputError):
        ProductOptions(collisions="sometimes")


def test_plan_runs_are_consistent():
    sc, _d, m = corridor([[0.5, 0.5], [2.5, 0.5]])
    p = plan_product(m, aut_of("F (A & F !B)", sc))
    from petriplan.petri.runs import markings_of_runs

    assert np.array_equal(p.markings, markings_of_runs(p.runs, m.n_places))
    assert p.firings.shape == (p.k, m.n_transitions)
    assert p.stats.metrics.distance == pytest.approx(float(m.w @ p.firings.sum(axis=0)))


def test_regular_missions_without_spot():
    sc, _d, m = corridor([[0.5, 0.5]])
    aut = regex_automaton(parse_regex(".* ; A ; .* ; B", sc.region_names))
    p = plan_product(m, aut)
    assert p.status == PlanStatus.OPTIMAL and p.objective == pytest.approx(6.0)
    w, _ = words_of(p, m, aut)
    assert w == [(), ("B",), (), ("A",), (), ("B",)]
    never = regex_automaton(parse_regex("[!B]* ; A", sc.region_names))
    assert plan_product(m, never).status == PlanStatus.INFEASIBLE  # B is in the way
    capped = plan_product(m.with_robots([0, 1, 2]), aut, ProductOptions(max_states=10))
    assert capped.status == PlanStatus.LIMIT and "cap of 10 product states" in capped.message


def test_stats_are_typed_and_written_flat():
    """The product's statistics are a ProductStats; the plan file writes its blocks flat, and
    a cap leaves out what was not built."""
    from petriplan.io.plan_json import stats_document
    from petriplan.planners.temporal import ProductSize, ProductStats

    sc, _d, m = corridor([[0.5, 0.5]])
    aut = regex_automaton(parse_regex(".* ; A ; .* ; B", sc.region_names))
    p = plan_product(m, aut)
    st = p.stats
    assert isinstance(st, ProductStats) and st.symmetric and st.collisions == "ignore"
    assert st.size == ProductSize(team_states=5, team_moves=8, product_states=25, product_edges=46)
    assert st.times is not None and st.cycle is None and st.lasso_search is None
    doc = stats_document(st)
    assert set(doc) == {
        "places", "transitions", "robots", "automaton_states", "automaton_edges", "symmetric",
        "collisions", "team_states", "team_moves", "product_states", "product_edges",
        "team_seconds", "product_seconds", "search_seconds", "seconds", "memory_mb_estimated",
        "k", "distance", "objective", "moves",
    }  # fmt: skip
    assert doc["product_states"] == 25 and doc["distance"] == doc["objective"] == 6.0
    capped = plan_product(m.with_robots([0, 1, 2]), aut, ProductOptions(max_states=10))
    assert capped.status == PlanStatus.LIMIT and capped.stats.size is None
    assert set(stats_document(capped.stats)) == {
        "places", "transitions", "robots", "automaton_states", "automaton_edges", "symmetric",
        "collisions", "seconds", "memory_mb_estimated",
    }  # fmt: skip
