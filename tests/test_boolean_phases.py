"""The Boolean planners' shared preparation, options and messages (issue 11)."""

from __future__ import annotations

from typing import get_args

import numpy as np
import pytest

from petriplan.cli.flags import flag_wording
from petriplan.errors import InputError, InternalError
from petriplan.planners import PlanStatus
from petriplan.planners.boolean import (
    FORMULATIONS,
    BooleanOptions,
    Formulation,
    build_boolean_milp,
    plan_boolean,
)
from petriplan.planners.boolean.hard import build_hard_milp
from petriplan.planners.boolean.milp import extract_plan
from petriplan.planners.boolean.prepare import (
    InfeasibleMission,
    PreparedMission,
    prepare_mission,
)
from petriplan.spec import parse
from petriplan.spec.clauses import to_clauses

SEED_SPEC = "!Y2 & Y1 & !final(Y1) & final(Y3) & final(Y4) & final(Y5)"


def test_formulations_are_one_literal():
    assert FORMULATIONS == get_args(Formulation) == ("crossings", "entries", "seed")
    assert BooleanOptions().formulation == "crossings"


def test_an_unknown_formulation_is_an_input_error_at_once(seed_model):
    with pytest.raises(InputError, match="unknown formulation") as err:
        BooleanOptions(formulation="tightest")  # type: ignore[arg-type]
    assert err.value.field == "formulation"
    _, m = seed_model
    with pytest.raises(InputError, match="choose one of crossings, entries, seed"):
        build_boolean_milp(m, to_clauses(parse(SEED_SPEC)), 2, formulation="tightest")


def test_the_builders_weights_are_the_options_defaults(seed_model):
    _, m = seed_model
    cf = to_clauses(parse(SEED_SPEC))
    opts = BooleanOptions()
    problem, layout = build_boolean_milp(m, cf, 2)
    assert problem.c[layout.b] == opts.mu == 1000.0
    assert np.allclose(problem.c[layout.sigma : layout.x_traj], opts.lam * np.tile(m.w, 2))
    hard, hl = build_hard_milp(m, cf, 1)
    assert np.allclose(hard.c[hl.sigma : hl.x_traj], opts.lam * m.w)


def test_aggregate_with_more_steps_is_an_internal_error(seed_model):
    _, m = seed_model
    with pytest.raises(InternalError, match="one step"):
        build_boolean_milp(m, to_clauses(parse(SEED_SPEC)), 2, aggregate=True)


def test_fractional_firings_are_an_internal_error(seed_model):
    _, m = seed_model
    _, layout = build_boolean_milp(m, to_clauses(parse(SEED_SPEC)), 1)
    x = np.zeros(layout.n_vars)
    x[layout.sigma] = 0.5
    with pytest.raises(InternalError, match="fractional"):
        extract_plan(m, layout, x)


def test_prepare_mission_outcomes(seed_model):
    _, m = seed_model
    ready = prepare_mission(m, parse(SEED_SPEC), 5.0)
    assert isinstance(ready, PreparedMission)
    assert ready.deadline == pytest.approx(ready.t_start + 5.0)
    assert ready.bounds.k_lower >= 1 and ready.bounds.k_star >= ready.bounds.k_lower
    assert ready.size.cnf is not None and ready.size.collisions is None
    hard = prepare_mission(m, parse(SEED_SPEC), None, hard=True)
    assert isinstance(hard, PreparedMission) and hard.deadline is None
    assert hard.size.collisions == "hard" and hard.size.cnf is None
    never = prepare_mission(m, parse("false"), None)
    assert isinstance(never, InfeasibleMission) and "contradiction" in never.message
    both = prepare_mission(m, parse("Y1 & !Y1"), None)
    assert isinstance(both, InfeasibleMission) and "requires and forbids" in both.message
    with pytest.raises(InputError, match="unknown region"):
        prepare_mission(m, parse("Nowhere"), None)


def test_size_cap_message_names_options(seed_model):
    _, m = seed_model
    # not a conjunction of literals (no greedy walks) and no relaxation walks: the k-step
    # search runs, and its first horizon is over the cap
    opts = BooleanOptions(max_variables=1, flow_first=False)
    plan = plan_boolean(m, parse("Y1 | final(Y3)"), opts)
    assert plan.status == PlanStatus.LIMIT
    assert "fix `k` or raise `max_variables`" in plan.message
    assert "fix --k or raise --max-variables" in flag_wording(plan.message)


def test_fixed_horizon_too_short_names_the_option(seed_model):
    _, m = seed_model
    plan = plan_boolean(m, parse(SEED_SPEC), BooleanOptions(k=1, flow_first=False))
    assert plan.status == PlanStatus.INFEASIBLE
    assert "(try a larger `k`)" in plan.message


def test_the_relaxation_gets_the_time_when_no_k_step_milp_fits(seed_model):
    from petriplan.planners.result import AttemptKind
    from petriplan.solve import SolveOptions

    _, m = seed_model
    spec = parse("(Y1 | Y2) & final(Y3)")  # no greedy walks: not a conjunction of literals
    # a budget far too short for the relaxation; the k-step MILPs fit: the search plans
    fits = BooleanOptions(relaxation_budget_s=1e-6)
    assert plan_boolean(m, spec, fits).has_plan
    # nothing fits the size cap: the relaxation is the only way, and gets the planner's time
    capped = BooleanOptions(
        relaxation_budget_s=1e-6, max_variables=1, solver=SolveOptions(time_limit_s=60)
    )
    plan = plan_boolean(m, spec, capped)
    assert plan.has_plan and plan.stats.solved_by.startswith("horizon-free relaxation")
    first = plan.attempts[0]
    assert first.kind is AttemptKind.RELAXATION and first.status.value == "optimal"
