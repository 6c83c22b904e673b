"""The Boolean planner end to end on the library API."""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.errors import InputError
from petriplan.petri import markings_of_runs
from petriplan.pipeline import plan_mission
from petriplan.planners import AttemptKind, AttemptStatus, PlanStatus
from petriplan.planners.boolean import BooleanOptions, BooleanStats, plan_boolean
from petriplan.scenario.generate import random_scenario
from petriplan.spec import evaluate, parse

SEED_SPEC = "!Y2 & Y1 & !final(Y1) & final(Y3) & final(Y4) & final(Y5)"


def visits_of_runs(d, runs):
    """Team-level visited and final regions according to the cell runs."""
    names = d.region_names
    visited = {names[g] for g in np.flatnonzero(d.labels[np.unique(runs)].any(axis=0))}
    final = {names[g] for g in np.flatnonzero(d.labels[runs[:, -1]].any(axis=0))}
    return visited, final


@pytest.mark.parametrize("k", [None, 10])
def test_seed_example_plan(seed_scenario, seed_model, k):
    d, m = seed_model
    spec = parse(SEED_SPEC)
    plan = plan_boolean(m, spec, BooleanOptions(k=k))
    assert plan.status == PlanStatus.OPTIMAL
    assert plan.runs.shape == (seed_scenario.n_robots, plan.k + 1)
    assert np.array_equal(markings_of_runs(plan.runs, m.n_places), plan.markings)
    visited, final = visits_of_runs(d, plan.runs)
    assert evaluate(spec, visited, final)
    st = plan.stats
    assert isinstance(st, BooleanStats)
    assert st.net.places == m.n_places and st.net.transitions == m.n_transitions
    assert st.metrics.objective == pytest.approx(plan.objective)
    assert st.metrics.distance == pytest.approx(float(m.w @ plan.firings.sum(axis=0)))
    # congestion = the largest number of entries into one cell
    assert st.metrics.congestion == int((m.post @ plan.firings.sum(axis=0)).max())


def test_automatic_k_is_no_worse_than_a_fixed_one(seed_model):
    _, m = seed_model
    spec = parse(SEED_SPEC)
    auto = plan_boolean(m, spec)
    for k in (10, 20):
        fixed = plan_boolean(m, spec, BooleanOptions(k=k))
        assert auto.objective <= fixed.objective + 1e-6


@pytest.mark.parametrize("flow_first", [True, False])
def test_formulations_give_the_same_optimum(seed_model, flow_first):
    _, m = seed_model
    spec = parse(SEED_SPEC)
    objs = [
        plan_boolean(m, spec, BooleanOptions(k=12, formulation=f, flow_first=flow_first)).objective
        for f in ("crossings", "entries", "seed")
    ]
    assert objs[0] == pytest.approx(objs[1], rel=1e-9)
    assert objs[0] == pytest.approx(objs[2], rel=1e-9)


def test_too_small_fixed_k_is_infeasible(seed_model):
    _, m = seed_model
    plan = plan_boolean(m, parse(SEED_SPEC), BooleanOptions(k=2))
    assert plan.status == PlanStatus.INFEASIBLE
    assert "k = 2" in plan.message
    assert plan.runs is None


@pytest.mark.parametrize(
    "text, needle",
    [
        ("false", "contradiction"),
        ("Y1 & !Y1", "both requires and forbids"),
        ("final(Y1) & !Y1", "forbids visiting every cell"),
        ("final(Y1) & final(Y2) & final(Y3) & final(Y4)", "any horizon"),  # 3 robots, 4 places
        ("(Y1 | Y3) & !Y1 & !Y3", "both requires and forbids|any horizon|infeasible"),
    ],
)
def test_unsatisfiable_missions_are_infeasible(seed_model, text, needle):
    import re

    _, m = seed_model
    plan = plan_boolean(m, parse(text))
    assert plan.status == PlanStatus.INFEASIBLE
    assert re.search(needle, plan.message)


def test_unreachable_region_is_infeasible():
    from petriplan.scenario import scenario_from_dict

    s = scenario_from_dict(
        {
            "workspace": [0, 0, 10, 4],
            "obstacles": [[[4, 0], [6, 0], [6, 4], [4, 4]]],
            "regions": {"L": {"box": [0, 0, 2, 2]}, "R": {"box": [8, 0, 10, 2]}},
            "robots": [[1, 3]],
        }
    )
    res = plan_mission(s, "final(R)")
    assert res.plan.status == PlanStatus.INFEASIBLE
    assert "no robot can reach it" in res.plan.message
    assert plan_mission(s, "L & !R").plan.status == PlanStatus.OPTIMAL


def test_non_cnf_mission_is_planned_and_verified(seed_scenario):
    text = "(Y1 & final(Y5)) | (final(Y3) <-> Y4)"
    res = plan_mission(seed_scenario, text)
    assert res.plan.status == PlanStatus.OPTIMAL
    assert res.plan.stats.mission.auxiliary_variables > 0
    assert res.verdict.ok


def test_stopping_where_you_start_counts():
    from petriplan.scenario import scenario_from_dict

    s = scenario_from_dict(
        {
            "workspace": [0, 0, 4, 4],
            "regions": {"A": {"box": [0, 0, 2, 2]}},
            "robots": [[1, 1]],
        }
    )
    res = plan_mission(s, "A & final(A)")
    assert res.plan.status == PlanStatus.OPTIMAL
    assert res.plan.stats.metrics.moves == 0
    assert res.verdict.ok


def test_time_limit_gives_a_status_not_a_crash(grid_scenario):
    from petriplan.solve import SolveOptions

    opts = BooleanOptions(k=60, solver=SolveOptions(time_limit_s=0.01, lp_first=False))
    res = plan_mission(grid_scenario, options=opts)
    assert res.plan.status in (PlanStatus.LIMIT, PlanStatus.FEASIBLE)
    if res.plan.status == PlanStatus.LIMIT:
        assert res.paths is None and "solver stopped" in res.plan.message


@pytest.mark.parametrize("seed", range(4))
def test_random_missions_are_verified(seed):
    s = random_scenario(seed, n_obstacles=5, n_regions=4, n_robots=3)
    names = s.region_names
    text = f"{names[0]} & !{names[1]} & final({names[2]}) & (final({names[3]}) | {names[0]})"
    res = plan_mission(s, text)
    assert res.plan.status == PlanStatus.OPTIMAL
    assert res.verdict.ok
    visited, final = visits_of_runs(res.decomposition, res.plan.runs)
    assert set(res.verdict.visited) == visited and set(res.verdict.final) == final


def test_grid_example_plan(grid_scenario):
    res = plan_mission(grid_scenario)
    assert res.plan.status == PlanStatus.OPTIMAL
    assert res.verdict.ok
    ends = sorted(tuple(p[-1]) for p in res.paths)
    assert ends == [(19.5, j + 0.5) for j in range(10)]
    # every robot crossed the wall through its one gap, the cell [9, 10] x [4, 5]
    d = res.decomposition
    gap = d.locate(np.array([[9.5, 4.5]]))[0]
    assert (res.plan.runs == gap).any(axis=1).all()
    assert res.plan.stats.metrics.congestion >= 10


@pytest.mark.parametrize("text", [SEED_SPEC, "final(Y4) | (Y1 & !final(Y3))", "Y3 & final(Y1)"])
def test_flow_plan_is_optimal_for_every_k(seed_model, text):
    """A plan realised from the horizon-free relaxation costs no more than the k-step MILP's
    optimum at any horizon (it meets their common lower bound)."""
    _, m = seed_model
    spec = parse(text)
    fast = plan_boolean(m, spec)
    assert fast.status == PlanStatus.OPTIMAL
    assert fast.stats.solved_by == "horizon-free relaxation + flow decomposition"
    assert np.array_equal(markings_of_runs(fast.runs, m.n_places), fast.markings)
    for k in (fast.k, fast.k + 3):
        slow = plan_boolean(m, spec, BooleanOptions(flow_first=False, k=k))
        assert slow.status == PlanStatus.OPTIMAL
        assert fast.objective <= slow.objective * (1 + 1e-6) + 1e-9
    at_k = plan_boolean(m, spec, BooleanOptions(flow_first=False, k=fast.k))
    assert fast.objective == pytest.approx(at_k.objective, rel=1e-6)


def test_flow_plan_with_fixed_k_is_padded(seed_model):
    _, m = seed_model
    plan = plan_boolean(m, parse(SEED_SPEC), BooleanOptions(k=30))
    assert plan.k == 30 and plan.runs.shape[1] == 31
    assert plan.stats.milp.variables == 30 * (m.n_places + m.n_transitions) + 2 * m.n_regions + 1


def test_walk_bound_only_with_symmetric_costs(seed_scenario):
    """The horizon-free relaxation bounds every firing count by N (each robot fires each
    transition at most once in an optimal plan) only when costs are symmetric, and never for
    the hard-collision relaxation (a robot may have to make way and come back)."""
    from petriplan.geometry import decompose
    from petriplan.petri.team import TeamModel, team_model
    from petriplan.planners.boolean.milp import build_boolean_milp, symmetric_costs
    from petriplan.spec.clauses import to_clauses

    model = team_model(decompose(seed_scenario), seed_scenario.robots)
    cf = to_clauses(seed_scenario.parse_spec())
    assert symmetric_costs(model)
    prob, lay = build_boolean_milp(model, cf, 1, aggregate=True)
    sig = prob.col_upper[lay.sigma : lay.x_traj]
    assert np.all(sig == model.n_robots)
    free, _ = build_boolean_milp(model, cf, 1, aggregate=True, walk_bound=False)
    assert np.all(np.isinf(free.col_upper[lay.sigma : lay.x_traj]))
    w = np.array(model.w, dtype=float)
    w[0] += 1.0  # one transition now costs more than its reverse
    skew = TeamModel(
        model.n_places,
        model.src,
        model.dst,
        model.edge,
        w,
        model.m0,
        model.robot_places,
        model.V,
        model.region_names,
    )
    assert not symmetric_costs(skew)
    prob2, _ = build_boolean_milp(skew, cf, 1, aggregate=True)
    assert np.all(np.isinf(prob2.col_upper[lay.sigma : lay.x_traj]))
    # a k-step model is always bounded by N (at most N tokens fire in a step)
    kstep, lk = build_boolean_milp(skew, cf, 3)
    assert np.all(kstep.col_upper[lk.sigma : lk.x_traj] == model.n_robots)


def test_relaxation_missing_its_budget_is_retried_unbounded_then_the_search_goes_on():
    """A relaxation budget far too small for HiGHS: the bounded relaxation stops at its limit,
    the unbounded one is tried once, and the k-step search still returns a verified optimum."""
    from pathlib import Path

    from petriplan.scenario import load_scenario

    grid = load_scenario(Path(__file__).resolve().parent.parent / "examples" / "rmtool_grid.yaml")
    opts = BooleanOptions(relaxation_budget_s=1e-4)
    result = plan_mission(grid, options=opts)
    tried = [(a.kind, a.status) for a in result.plan.attempts]
    assert tried[0] in (
        (AttemptKind.RELAXATION, AttemptStatus.LIMIT),
        (AttemptKind.RELAXATION, AttemptStatus.FEASIBLE),
    )
    assert tried[1][0] is AttemptKind.RELAXATION_UNBOUNDED
    assert result.plan.attempts[0].label.startswith("relaxation-")
    assert result.plan.status.has_plan and result.verdict.ok
    reference = plan_mission(grid)  # the default budget settles it by the relaxation
    assert result.plan.objective == pytest.approx(reference.plan.objective)
    with pytest.raises(InputError):
        BooleanOptions(relaxation_budget_s=0)
