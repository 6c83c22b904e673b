"""The horizon-free relaxation solved by congestion levels (planners/boolean/levels.py) agrees
with the relaxation solved whole, proves the least congestion, and bounds what it left."""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.geometry import decompose
from petriplan.petri.colours import coloured_team
from petriplan.pipeline.boolean import with_zones
from petriplan.planners.boolean import horizon_bounds
from petriplan.planners.boolean.greedy import greedy_walks
from petriplan.planners.boolean.levels import solve_by_levels, with_congestion
from petriplan.planners.boolean.milp import build_boolean_milp
from petriplan.scenario import scenario_from_dict
from petriplan.solve import MilpStatus, SolveOptions, solve
from petriplan.spec.clauses import to_clauses

MU = 1000.0


def relaxation(spec, n_robots=4):
    data = {
        "name": "levels",
        "workspace": [0, 0, 10, 6],
        "obstacles": [{"box": [4, 0, 5, 3]}, {"box": [4, 4, 5, 6]}],  # a one-cell door
        "regions": {"Depot": {"box": [8, 2, 9, 4]}},  # two cells
        "robots": [{"name": f"r{i}", "at": [0.5, 0.5 + i]} for i in range(n_robots)],
        "decomposition": {"method": "rectangular", "cell_size": 1.0},
        "types": {"robot": {}},
    }
    sc = scenario_from_dict(data)
    dec = decompose(with_zones(sc, sc.for_planning()), "rectangular", cell_size=1.0)
    team = coloured_team(
        dec, sc.robots, sc.parse_spec(spec), names=sc.robot_names, types=sc.robot_types
    )
    m, f = team.model, team.formula
    cf = to_clauses(f)
    forbidden = horizon_bounds(m, cf)[2]
    problem, layout = build_boolean_milp(
        m, cf, 1, mu=MU, aggregate=True, forbidden_places=forbidden
    )
    walks = greedy_walks(m, f, cf, forbidden, mu=MU, budget_s=2.0)
    assert walks is not None
    start = int((m.cell_post @ walks.firings.sum(axis=0)).max())
    return m, f, problem, layout, forbidden, start


def test_levels_agree_with_the_whole_relaxation_and_prove_the_least_congestion():
    # three robots end in a two-cell depot behind a one-cell door: the door is entered three
    # times, so no plan has congestion below 3
    m, f, problem, layout, forbidden, start = relaxation("count(final(Depot)) >= 3")
    whole = solve(problem, SolveOptions(mip_rel_gap=1e-9))
    assert whole.status == MilpStatus.OPTIMAL
    out = solve_by_levels(
        m,
        f,
        problem,
        layout,
        SolveOptions(mip_rel_gap=1e-9),
        start=start + 1,
        mu=MU,
        forbidden=forbidden,
    )
    assert out.proven and out.best is not None
    assert out.best.result.objective == pytest.approx(whole.objective)
    assert out.best.b == 3
    statuses = {lv.b: lv.result.status for lv in out.levels}
    assert statuses[2] == MilpStatus.INFEASIBLE  # the proof of the least congestion
    assert out.result.status == MilpStatus.OPTIMAL
    assert out.lower_bound == pytest.approx(whole.objective)
    walks = out.best.walks
    assert walks is not None
    assert int((m.cell_post @ walks.firings.sum(axis=0)).max()) == 3


def test_a_fixed_congestion_below_the_least_is_infeasible():
    m, f, problem, layout, forbidden, start = relaxation("count(final(Depot)) >= 3")
    res = solve(with_congestion(problem, layout.b, 2), SolveOptions())
    assert res.status == MilpStatus.INFEASIBLE
    assert solve(with_congestion(problem, layout.b, 3), SolveOptions()).status.has_solution


def test_without_time_the_levels_prove_nothing_and_bound_only_what_they_solved():
    m, f, problem, layout, forbidden, start = relaxation("count(final(Depot)) >= 3")
    out = solve_by_levels(
        m,
        f,
        problem,
        layout,
        SolveOptions(time_limit_s=0.01),
        start=start,
        mu=MU,
        forbidden=forbidden,
    )
    assert not out.proven
    assert out.result.status != MilpStatus.OPTIMAL
    if out.best is not None:
        assert out.lower_bound is not None and out.lower_bound <= out.best.result.objective
    if not out.levels:
        assert out.lower_bound is None


def test_the_bound_counts_mu_for_every_level_left():
    m, f, problem, layout, forbidden, start = relaxation("count(final(Depot)) >= 3")
    out = solve_by_levels(
        m, f, problem, layout, SolveOptions(), start=start, mu=MU, forbidden=forbidden
    )
    assert out.proven
    # every level solved or proven infeasible: the bound is the optimum, at least mu * 3
    assert out.lower_bound >= MU * 3
    assert np.isclose(out.lower_bound, out.best.result.objective)
