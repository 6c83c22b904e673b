"""Boolean-specification planning on the team Petri net (the seed's MILP, formulation (2)).

:func:`plan_boolean` first solves the horizon-free relaxation
(:mod:`petriplan.planners.boolean.relax`): a lower bound on every horizon, a fast
infeasibility proof and, when its optimum can be realised as robot walks, the plan itself.
Otherwise it searches the horizon k of the k-step MILP (:mod:`petriplan.planners.boolean.milp`,
whose docstring states the formulation).  It shares with the hard-collision planner
(:mod:`petriplan.planners.boolean.hard`) the preparation of
:mod:`petriplan.planners.boolean.prepare` (clause form, trivial cases, horizon bounds).

The phases, each with a typed outcome: :func:`~petriplan.planners.boolean.prepare.prepare_mission`
(a :class:`~petriplan.planners.boolean.prepare.PreparedMission`), the relaxation
(:class:`RelaxationOutcome`), the horizon search (:class:`HorizonSearch`, its end a
:class:`SearchEnd`, its solves :class:`HorizonAttempt`), then the plan of the walks or of the
best MILP solution.

**Choosing k.**  ``m_{i-1} >= Pre sigma_i`` lets every robot move at most one cell a step, so k
bounds the number of hops.  Feasibility is monotone in k (robots may idle), so the automatic
search starts from a lower bound (the largest hop distance from the team to a region the mission
requires, avoiding cells the mission forbids) and grows k by half until the MILP is feasible;
then, because more steps can only lower the cost, it grows k again while the optimum improves.
It stops at ``K* = (|R_phi| + 1) (c - 1)``, with |R_phi| the number of regions the formula
names and c the size of the largest connected set of allowed cells that holds a robot: a bound
that provably suffices, because any satisfying plan can be shortened so that each robot walks,
inside the cells its own plan already used, along shortest paths from its start through one cell
of each region it was the witness for (at most |R_phi| of them) to its final cell, every leg at
most c - 1 hops, without changing which regions are visited or occupied at the end.  An
infeasible MILP at ``K*`` therefore proves the mission infeasible.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InternalError
from petriplan.petri.runs import token_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.greedy import greedy_walks, mission_goals
from petriplan.planners.boolean.levels import solve_by_levels, with_congestion
from petriplan.planners.boolean.milp import (
    BooleanLayout,
    build_boolean_milp,
    completion,
    extract_plan,
    symmetric_costs,
)
from petriplan.planners.boolean.options import BooleanOptions
from petriplan.planners.boolean.prepare import (
    HorizonBounds,
    InfeasibleMission,
    PreparedMission,
    SearchEnd,
    prepare_mission,
)
from petriplan.planners.boolean.relax import Walks, solve_relaxation, with_reachability
from petriplan.planners.boolean.stats import BooleanSearch, BooleanStats, Weights
from petriplan.planners.result import (
    Attempt,
    AttemptKind,
    AttemptStatus,
    Plan,
    PlanMetrics,
    PlanStatus,
)
from petriplan.solve import MilpProblem, MilpResult, MilpStatus, SolveOptions, solve
from petriplan.spec.boolean import Formula

__all__ = [
    "HorizonAttempt",
    "HorizonSearch",
    "Horizons",
    "RelaxationOutcome",
    "plan_boolean",
]

METHOD = "boolean-milp"
#: relative MIP gap of the horizon-free relaxation (HiGHS's default is 1e-4)
AGGREGATE_GAP = 1e-6
#: how a plan of the greedy walks says where they come from
GREEDY_ORIGIN = (
    "walks built on the cell graph (robots assigned to the final regions, detours for the visits)"
)
#: how a plan of the relaxation restricted to the built walks' corridor says where it comes from
CORRIDOR_ORIGIN = (
    "the horizon-free relaxation restricted to the cells near walks built on the cell graph, "
    "realised as robot walks"
)
#: nets with at least this many transitions (and every coloured net: counts, named robots and
#: tasks make its relaxation hard) get walks built, and improved in their corridor, before any
#: MILP on the whole net: there, HiGHS's first LP alone can take seconds
LARGE_NET = 20_000
#: the corridor: the cells within this many moves of a class's built walks
CORRIDOR_MOVES = 1
#: the share of the time left that building walks and their corridor's relaxation may take
FIRST_SHARE = 0.7
#: the corridor's relaxation gets this many times the relaxation's budget (or the share above)
CORRIDOR_FACTOR = 3
#: a walks plan reports the size of its horizon's MILP only when that is at most this large
SIZE_REPORT_MAX = 1_000_000


# --------------------------------------------------------------------------------------------
# The phases' outcomes


@dataclass(frozen=True)
class Horizons:
    """The horizons the search may try: from ``first`` up to ``cap`` (both ``k`` when fixed)."""

    fixed: bool
    first: int
    cap: int

    @property
    def k_fixed(self) -> int | None:
        """The fixed horizon, else ``None``."""
        return self.first if self.fixed else None


@dataclass(frozen=True, eq=False)
class RelaxationOutcome:
    """The horizon-free relaxation, solved (once or twice: bounded and unbounded).

    ``walks`` are its optimum realised as robot walks within the cap (then the plan, optimal for
    every horizon); ``incumbent`` the walks of a relaxation that a limit stopped (a plan, not a
    proven one); ``lower_bound`` the best bound on every plan's objective.
    """

    problem: MilpProblem
    result: MilpResult
    walks: Walks | None
    incumbent: Walks | None
    lower_bound: float | None


@dataclass(frozen=True, eq=False)
class HorizonAttempt:
    """One k-step MILP, solved."""

    k: int
    problem: MilpProblem
    layout: BooleanLayout
    result: MilpResult

    @property
    def objective(self) -> float:
        """The objective of a solution (an :class:`InternalError` without one)."""
        if self.result.objective is None:
            raise InternalError(f"the solve at k = {self.k} has no objective")
        return self.result.objective


@dataclass(frozen=True, eq=False)
class HorizonSearch:
    """The outcome of the horizon search: the best and the last solve."""

    end: SearchEnd
    best: HorizonAttempt | None
    last: HorizonAttempt | None
    #: a refinement solve hit its budget (the proven plan before it was kept)
    refine_stopped: bool
    #: the best plan meets the horizon-free lower bound: no horizon can do better
    all_k_optimal: bool


@dataclass(frozen=True, eq=False)
class _Run:
    """What every phase of one call of :func:`plan_boolean` reads (and the attempts so far)."""

    model: TeamModel
    mission: PreparedMission
    options: BooleanOptions
    horizons: Horizons
    attempts: list[Attempt]

    @property
    def bounds(self) -> HorizonBounds:
        return self.mission.bounds

    def milp(self, k: int) -> tuple[MilpProblem, BooleanLayout]:
        """The k-step MILP with the options' weights and formulation."""
        return build_boolean_milp(
            self.model,
            self.mission.clauses,
            k,
            lam=self.options.lam,
            mu=self.options.mu,
            forbidden_places=self.bounds.forbidden,
            formulation=self.options.formulation,
        )

    def relaxation(
        self, walk_bound: bool, forbidden: Any = None, tied_visits: bool = False
    ) -> tuple[MilpProblem, BooleanLayout]:
        """The horizon-free relaxation with the options' weights; ``forbidden`` places (default:
        the mission's); ``tied_visits``: with reachability flows for the mission's visits from
        the first solve (a fixed congestion makes cycles no robot reaches cheap fakes of a
        visit)."""
        problem, layout = build_boolean_milp(
            self.model,
            self.mission.clauses,
            1,
            lam=self.options.lam,
            mu=self.options.mu,
            forbidden_places=self.bounds.forbidden if forbidden is None else forbidden,
            aggregate=True,
            walk_bound=walk_bound,
        )
        goals = mission_goals(self.model, self.mission.clauses) if tied_visits else None
        if goals is not None and goals.visit:
            problem = with_reachability(self.model, problem, layout, goals.visit)
        return problem, layout

    def stats(self, **fields: Any) -> BooleanStats:
        """The plan's statistics: the model's and the mission's sizes, then ``fields``."""
        return BooleanStats(net=self.mission.net, mission=self.mission.size, **fields)

    def search_trace(self, **fields: Any) -> BooleanSearch:
        """The horizon search so far: its bounds and attempts, then ``fields``."""
        return BooleanSearch(
            self.bounds.k_lower, self.bounds.k_star, tuple(self.attempts), **fields
        )


def _horizons(bounds: HorizonBounds, options: BooleanOptions) -> Horizons:
    if options.k is not None:
        return Horizons(True, int(options.k), int(options.k))
    cap = min(bounds.k_star, options.k_max) if options.k_max is not None else bounds.k_star
    return Horizons(False, min(bounds.k_lower, cap), cap)


def _walks_cost(
    model: TeamModel, options: BooleanOptions, firings: Any
) -> tuple[float, float, int]:
    """``(objective, distance, congestion)`` of robot walks' ``firings``, as the k-step MILP
    counts them (objective = lambda distance + mu congestion)."""
    total = firings.sum(axis=0)
    distance = float(model.w @ total)
    congestion = int((model.cell_post @ total).max(initial=0))
    return options.lam * distance + options.mu * congestion, distance, congestion


def _objective(run: _Run, walks: Walks) -> float:
    """The walks' objective (``lambda * distance + mu * congestion``)."""
    return _walks_cost(run.model, run.options, walks.firings)[0]


def _grow(k: int) -> int:
    return max(k + 1, math.ceil(1.5 * k))


# --------------------------------------------------------------------------------------------
# The horizon-free relaxation


#: how many times its budget the relaxation gets when no k-step MILP fits the size cap and the
#: planner has no time limit of its own
ONLY_WAY_FACTOR = 10


def _relaxation_options(run: _Run, only_way: bool = True) -> SolveOptions:
    """The relaxation gets a few seconds (``relaxation_budget_s``); its plan is claimed optimal
    for every horizon, so it is solved to a tight gap.  When even the first k-step MILP would
    exceed the size cap, the relaxation is the only way to a plan: it gets the planner's whole
    time (without a time limit, ``ONLY_WAY_FACTOR`` times its budget), unless ``only_way`` is
    False (walks built on the cell graph are a plan already)."""
    options, h = run.options, run.horizons
    solver = options.solver
    budget = options.relaxation_budget_s
    per_step = run.model.n_places + run.model.n_transitions
    left = run.mission.left()
    if only_way and not h.fixed and h.first * per_step > options.max_variables:
        budget = max(budget, left) if left is not None else ONLY_WAY_FACTOR * budget
    if left is not None:  # never past the planner's deadline
        budget = min(budget, max(left, 1e-3))
    return replace(
        solver,
        label="horizon-free relaxation",
        time_limit_s=min(budget, solver.time_limit_s or budget),
        mip_rel_gap=AGGREGATE_GAP if solver.mip_rel_gap is None else solver.mip_rel_gap,
    )


def _solve_relaxation(
    run: _Run, walk_bound: bool, opts: SolveOptions
) -> tuple[MilpResult, MilpProblem, Walks | None]:
    """Build and solve the horizon-free relaxation: ``(result, problem, walks or None)``."""
    model, mission, options = run.model, run.mission, run.options
    problem, layout = run.relaxation(walk_bound)
    return solve_relaxation(
        model,
        mission.spec,
        problem,
        layout,
        opts,
        options.flow_first,
        run.horizons.k_fixed,
        run.bounds.forbidden,
    )


def _relax(run: _Run, only_way: bool = True) -> RelaxationOutcome:
    """The relaxation: a bound, an infeasibility proof and, often, the plan itself."""
    options, attempts = run.options, run.attempts
    agg_opts = _relaxation_options(run, only_way)
    agg_res, agg, fast = _solve_relaxation(run, options.walk_bound, agg_opts)
    attempts.append(
        Attempt(
            0,
            AttemptStatus.of(agg_res.status),
            agg_res.solve_seconds,
            agg_res.objective,
            AttemptKind.RELAXATION,
        )
    )
    bounds = [agg_res.bound] if agg_res.bound is not None else []
    left = run.mission.left()
    if (
        fast is None
        and agg_res.status not in (MilpStatus.OPTIMAL, MilpStatus.INFEASIBLE)
        and options.walk_bound
        and symmetric_costs(run.model)
        and (left is None or left > 0.5)
    ):
        # HiGHS's search on the bounded relaxation missed its budget; the unbounded one is a
        # different (weaker, but sometimes luckier) model: try it once, keep the better bound
        free_opts = agg_opts
        now_left = run.mission.left()
        if now_left is not None and agg_opts.time_limit_s is not None:
            budget = min(agg_opts.time_limit_s, max(0.1, now_left))
            free_opts = replace(agg_opts, time_limit_s=budget)
        res2, free, fast2 = _solve_relaxation(run, False, free_opts)
        attempts.append(
            Attempt(
                0,
                AttemptStatus.of(res2.status),
                res2.solve_seconds,
                res2.objective,
                AttemptKind.RELAXATION_UNBOUNDED,
            )
        )
        if res2.bound is not None:
            bounds.append(res2.bound)
        if fast2 is not None or res2.status == MilpStatus.INFEASIBLE:
            total = agg_res.solve_seconds + res2.solve_seconds
            agg_res, agg, fast = replace(res2, solve_seconds=total), free, fast2
    # both relaxations bound every plan from below
    lower_bound = max(bounds) if bounds else None
    if fast is not None and fast.runs.shape[1] - 1 > run.horizons.cap:
        # the relaxation's walks need more steps than the cap k_max allows: the k-step search
        # looks for the best plan within the cap instead
        attempts.append(
            Attempt(0, AttemptStatus.WALKS_EXCEED_K_MAX, 0.0, None, AttemptKind.RELAXATION)
        )
        fast = None
    incumbent = None
    if fast is not None and agg_res.status != MilpStatus.OPTIMAL:
        # walks of a relaxation that a limit stopped: a plan, not a proven one; the k-step
        # search may do better, and this one is kept if it does not
        incumbent, fast = fast, None
    return RelaxationOutcome(agg, agg_res, fast, incumbent, lower_bound)


def _relax_by_levels(run: _Run, built: Walks) -> RelaxationOutcome:
    """The relaxation solved level by level of congestion from the ``built`` walks
    (:mod:`petriplan.planners.boolean.levels`), with the time the relaxation would get."""
    model, mission, options = run.model, run.mission, run.options
    problem, layout = run.relaxation(options.walk_bound, tied_visits=True)
    outcome = solve_by_levels(
        model,
        mission.spec,
        problem,
        layout,
        _relaxation_options(run),
        start=_walks_cost(model, options, built.firings)[2],
        mu=options.mu,
        k_fixed=run.horizons.k_fixed,
        forbidden=run.bounds.forbidden,
    )
    for level in outcome.levels:
        res = level.result
        run.attempts.append(
            Attempt(
                0, AttemptStatus.of(res.status), res.solve_seconds, res.objective, AttemptKind.LEVEL
            )
        )
    result = outcome.result
    best = outcome.best
    walks = best.walks if best is not None else None
    if walks is not None and walks.runs.shape[1] - 1 > run.horizons.cap:
        walks = None
    bound = outcome.lower_bound
    if outcome.proven and walks is not None:  # every level settled: the best one is optimal
        return RelaxationOutcome(outcome.problem, result, walks, None, bound)
    return RelaxationOutcome(outcome.problem, result, None, walks, bound)


def _levels_after(run: _Run, built: Walks, plain: RelaxationOutcome) -> RelaxationOutcome:
    """The relaxation by congestion levels, after the ``plain`` one proved nothing: its plan
    when it proves one, else the better incumbent and the better lower bound of the two."""
    levels = _relax_by_levels(run, built)
    if levels.walks is not None:
        return levels
    bounds = [b for b in (plain.lower_bound, levels.lower_bound) if b is not None]
    incumbents = [w for w in (plain.incumbent, levels.incumbent) if w is not None]
    incumbent = min(incumbents, key=lambda w: _objective(run, w), default=None)
    return replace(plain, incumbent=incumbent, lower_bound=max(bounds) if bounds else None)


def _greedy_incumbent(run: _Run, budget_s: float = 1.0) -> Walks | None:
    """Walks built directly (congestion negotiated for ``budget_s``), kept in case HiGHS finds
    nothing better in time."""
    mission, options = run.mission, run.options
    left = mission.left()
    built = greedy_walks(
        run.model,
        mission.spec,
        mission.clauses,
        run.bounds.forbidden,
        run.horizons.k_fixed,
        lam=options.lam,
        mu=options.mu,
        budget_s=budget_s if left is None else max(0.0, min(budget_s, 0.2 * left)),
    )
    if built is None or built.runs.shape[1] - 1 > run.horizons.cap:
        return None
    run.attempts.append(
        Attempt(0, AttemptStatus.WALKS, 0.0, _objective(run, built), AttemptKind.GREEDY)
    )
    return built


def _corridor_forbidden(model: TeamModel, walks: Walks, forbidden: Any) -> np.ndarray:
    """The places outside the corridor of ``walks`` (the cells within ``CORRIDOR_MOVES`` moves
    of the cells the walks of a token class use, in every memory copy of that class), with
    the mission's ``forbidden`` places."""
    classes = (
        model.place_class
        if model.place_class is not None
        else np.zeros(model.n_places, dtype=np.int64)
    )
    cell = model.cell_of(np.arange(model.n_places))
    n_cells, n_classes = model.cells, int(classes.max(initial=0)) + 1
    step = sp.csr_matrix(
        (np.ones(len(model.src)), (cell[model.dst], cell[model.src])), shape=(n_cells, n_cells)
    )
    near = np.zeros((n_cells, n_classes), dtype=bool)
    runs = walks.runs
    for r in range(runs.shape[0]):
        near[cell[runs[r]], classes[runs[r, 0]]] = True
    for _ in range(CORRIDOR_MOVES):
        near |= (step @ near.astype(np.float64)) > 0
    out = ~near[cell, classes]
    if forbidden is not None:
        out[np.asarray(forbidden, dtype=np.int64)] = True
    return np.flatnonzero(out)


def _corridor_walks(run: _Run, built: Walks, budget_s: float) -> Walks | None:
    """The horizon-free relaxation restricted to the corridor of the ``built`` walks, with the
    congestion fixed: first one below the built walks' (a better plan if feasible), then theirs
    (the shortest walks as congested); realised as walks when they cost less than ``built``
    (else ``None``).  Fixing the congestion makes the relaxation a capacitated flow problem,
    whose LP is nearly integral: seconds instead of minutes for the min-max term."""
    model, options = run.model, run.options
    forbidden = _corridor_forbidden(model, built, run.bounds.forbidden)
    problem, layout = run.relaxation(options.walk_bound, forbidden, tied_visits=True)
    best_cost = _walks_cost(model, options, built.firings)
    deadline = time.perf_counter() + budget_s
    for b in (best_cost[2] - 1, best_cost[2]):
        left = deadline - time.perf_counter()
        if b < 1 or left <= 0.05:
            continue
        # below the built walks' congestion the LP often proves infeasibility alone
        fixed = with_congestion(problem, layout.b, b)
        walks = _corridor_at(run, fixed, layout, forbidden, left, b < best_cost[2])
        if walks is None:
            continue
        if (
            walks.runs.shape[1] - 1 <= run.horizons.cap
            and _objective(run, walks) < best_cost[0] - 1e-9
        ):
            return walks
    return None


def _corridor_at(
    run: _Run,
    problem: MilpProblem,
    layout: BooleanLayout,
    forbidden: Any,
    budget_s: float,
    lp_first: bool,
) -> Walks | None:
    """One solve of the corridor's relaxation (an attempt of the search), realised as walks."""
    options = run.options
    opts = replace(
        options.solver,
        label="relaxation in the built walks' corridor",
        time_limit_s=max(budget_s, 1e-3),
        lp_first=lp_first,
        mip_rel_gap=AGGREGATE_GAP
        if options.solver.mip_rel_gap is None
        else options.solver.mip_rel_gap,
    )
    res, _, walks = solve_relaxation(
        run.model, run.mission.spec, problem, layout, opts, True, run.horizons.k_fixed, forbidden
    )
    objective = None if walks is None else _objective(run, walks)
    run.attempts.append(
        Attempt(0, AttemptStatus.of(res.status), res.solve_seconds, objective, AttemptKind.CORRIDOR)
    )
    return walks


def _built_first(run: _Run) -> tuple[Walks | None, str | None]:
    """On a large or coloured net, walks built on the cell graph and improved in their corridor,
    before any MILP on the whole net: ``(walks, origin)``, or ``(None, None)``."""
    if not run.options.build_first or (
        run.model.n_transitions < LARGE_NET and not run.model.coloured
    ):
        return None, None
    left = run.mission.left()
    share = None if left is None else FIRST_SHARE * left
    built = _greedy_incumbent(run, 1.0 if share is None else min(1.0, 0.3 * share))
    if built is None:
        return None, None
    left = run.mission.left()
    budget = CORRIDOR_FACTOR * run.options.relaxation_budget_s
    if left is not None:
        budget = min(budget, max(0.0, FIRST_SHARE * left))
    better = _corridor_walks(run, built, budget) if budget > 0.05 else None
    if better is not None:
        return better, CORRIDOR_ORIGIN
    return built, GREEDY_ORIGIN


def _solved_by(origin: str | None) -> str:
    if origin is None:
        return "horizon-free relaxation + flow decomposition"
    if origin == CORRIDOR_ORIGIN:
        return "horizon-free relaxation in a corridor + flow decomposition"
    return "walks built on the cell graph"


# --------------------------------------------------------------------------------------------
# The horizon search


def _solve_at(run: _Run, k: int, budget: float | None) -> HorizonAttempt:
    """Build and solve the MILP for one horizon ``k`` within ``budget`` and the deadline."""
    problem, layout = run.milp(k)
    solver = replace(run.options.solver, label=f"k = {k}")
    limits = [x for x in (budget, run.mission.left()) if x is not None]
    if limits:
        solver = replace(solver, time_limit_s=max(min(limits), 1e-3))
    res = solve(problem, solver, completion(run.model, run.mission.clauses, layout))
    run.attempts.append(Attempt(k, AttemptStatus.of(res.status), res.solve_seconds, res.objective))
    return HorizonAttempt(k, problem, layout, res)


def _refine_budget(options: BooleanOptions, best: HorizonAttempt | None) -> float | None:
    """Refining, an optional improvement gets a bounded time budget."""
    if best is None:
        return None
    if options.refine_budget_s is not None:
        return options.refine_budget_s
    return min(max(0.25, best.result.solve_seconds), 10.0)


def _search(run: _Run, lower_bound: float | None) -> HorizonSearch:
    """Grow k from the first horizon until the MILP is feasible, then (automatic k, with
    ``refine``) while the optimum improves, within the cap, the size cap and the deadline."""
    h, options = run.horizons, run.options
    per_step = run.model.n_places + run.model.n_transitions
    k = h.first
    best: HorizonAttempt | None = None
    last: HorizonAttempt | None = None
    refine_stopped = all_k_optimal = size_capped = False
    while True:
        if not h.fixed and k * per_step > options.max_variables and best is None:
            size_capped = True
            break
        if run.mission.out_of_time():
            break  # even building the MILP would overrun the deadline
        last = _solve_at(run, k, _refine_budget(options, best))
        status = last.result.status
        if best is not None and status != MilpStatus.OPTIMAL:
            refine_stopped = True  # the refinement hit its budget: keep the proven plan
            break
        if status.has_solution:
            improved = best is None or last.objective < best.objective - 1e-9 * max(
                1.0, abs(best.objective)
            )
            if improved:
                best = last
            if (
                lower_bound is not None
                and status == MilpStatus.OPTIMAL
                and last.objective <= lower_bound + 1e-7 * max(1.0, abs(lower_bound))
            ):
                all_k_optimal = True  # no horizon can beat the horizon-free lower bound
                break
            if h.fixed or not options.refine or not improved or k >= h.cap:
                break
            if status != MilpStatus.OPTIMAL:
                break  # a limit was hit: stop searching
        elif status == MilpStatus.INFEASIBLE:
            if best is not None or h.fixed or k >= h.cap:
                break
        else:  # limit without a solution, unbounded or error
            break
        if run.mission.out_of_time():
            break
        k = min(_grow(k), h.cap)
    if best is not None:
        end = SearchEnd.FOUND
    elif size_capped:
        end = SearchEnd.SIZE_CAPPED
    elif last is None:
        end = SearchEnd.NO_TIME
    elif last.result.status == MilpStatus.INFEASIBLE:
        end = SearchEnd.INFEASIBLE
    else:
        end = SearchEnd.STOPPED
    return HorizonSearch(end, best, last, refine_stopped, all_k_optimal)


# --------------------------------------------------------------------------------------------
# Plans


def _weights(options: BooleanOptions) -> Weights:
    return Weights(options.lam, options.mu, options.formulation)


def _walks_message(
    run: _Run, k: int, proven: bool, gap: float | None, bound: float | None, origin: str | None
) -> str:
    spec_text = run.mission.spec_text
    how = "fixed" if run.horizons.fixed else "automatic: the longest walk"
    if proven:
        return (
            f"optimal plan for '{spec_text}' with k = {k} ({how}); it meets the horizon-free "
            "lower bound, so no horizon can do better (within the MIP gap)"
        )
    source = origin or (
        "the horizon-free relaxation's solution realised as robot walks (with detours "
        "where its visits needed them)"
    )
    return (
        f"feasible plan for '{spec_text}' with k = {k} ({how}), the best found: "
        f"{source}; optimality was not proven"
        + (f" (gap {gap:.3g} to the lower bound {bound:.6g})" if gap is not None else "")
    )


def _walks_plan(
    run: _Run,
    relaxation: RelaxationOutcome,
    walks: Walks,
    search: HorizonSearch | None = None,
    origin: str | None = None,
) -> Plan:
    """The Plan of ``walks``: the relaxation's, optimal for every horizon when the relaxation
    was solved to optimality; else (after a ``search``, or when ``origin`` names another source
    of walks) a feasible plan with its gap to the lower bound."""
    model, options = run.model, run.options
    agg_res = relaxation.result
    k = walks.runs.shape[1] - 1
    objective, distance, congestion = _walks_cost(model, options, walks.firings)
    proven = origin is None and agg_res.status == MilpStatus.OPTIMAL
    bound = agg_res.bound if proven else relaxation.lower_bound
    per_step = model.n_places + model.n_transitions
    sized = run.milp(k)[0].size() if k * per_step <= SIZE_REPORT_MAX else None
    trace = run.search_trace(
        k_cap=None if search is None else run.horizons.cap,
        lower_bound=bound,
        optimal_for_every_k=proven,
        refinement_stopped_by_budget=None if search is None else search.refine_stopped,
        total_seconds=time.perf_counter() - run.mission.t_start,
        relaxation=relaxation.problem.size(),
    )
    gap = None if bound is None else max(0.0, objective - bound) / max(1.0, abs(objective))
    stats = run.stats(
        milp=sized,
        k=k,
        solve_seconds=agg_res.solve_seconds,
        metrics=PlanMetrics(objective, distance, int(walks.firings.sum()), congestion),
        mip_gap=gap,
        nodes=agg_res.nodes,
        solved_by=_solved_by(origin),
        lp_seconds=agg_res.lp_seconds,
        weights=_weights(options),
        search=trace,
    )
    return Plan(
        PlanStatus.OPTIMAL if proven else PlanStatus.FEASIBLE,
        _walks_message(run, k, proven, gap, bound, origin),
        METHOD,
        k=k,
        markings=walks.markings,
        firings=walks.firings,
        runs=walks.runs,
        objective=objective,
        stats=stats,
        attempts=tuple(run.attempts),
    )


def _search_trace(run: _Run, lower_bound: float | None, search: HorizonSearch) -> BooleanSearch:
    return run.search_trace(
        k_cap=run.horizons.cap,
        lower_bound=lower_bound,
        optimal_for_every_k=search.all_k_optimal,
        refinement_stopped_by_budget=search.refine_stopped,
        total_seconds=time.perf_counter() - run.mission.t_start,
    )


def _infeasible_at_every_horizon(run: _Run) -> Plan:
    stats = run.stats(search=run.search_trace())
    return Plan(
        PlanStatus.INFEASIBLE,
        "no plan satisfies the mission at any horizon: even the relaxation that "
        "ignores time steps is infeasible",
        METHOD,
        stats=stats,
        attempts=tuple(run.attempts),
    )


def _no_plan(run: _Run, lower_bound: float | None, search: HorizonSearch) -> Plan:
    """The Plan of a search that found nothing: size cap, infeasible or a limit."""
    trace = _search_trace(run, lower_bound, search)
    k_star, k_cap, attempts = run.bounds.k_star, run.horizons.cap, tuple(run.attempts)
    if search.end == SearchEnd.NO_TIME:
        msg = (
            "the time limit ran out before the first k-step MILP (the horizon-free relaxation "
            "found no plan in time); raise `time_limit` or fix `k`"
        )
        return Plan(PlanStatus.LIMIT, msg, METHOD, stats=run.stats(search=trace), attempts=attempts)
    if search.end == SearchEnd.SIZE_CAPPED or search.last is None:
        tried = [a.k for a in attempts if a.k > 0]
        what = f"no plan up to k = {tried[-1]}; a larger" if tried else "the first"
        msg = (
            f"{what} horizon would exceed the model size cap of {run.options.max_variables} "
            f"variables (the proven bound is k* = {k_star}); fix `k` or raise `max_variables`"
        )
        stats = run.stats(search=trace)
        return Plan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=attempts)
    last = search.last
    k = last.k
    stats = run.stats(
        milp=last.problem.size(), k=k, solve_seconds=last.result.solve_seconds, search=trace
    )
    if search.end == SearchEnd.INFEASIBLE:
        if run.horizons.fixed:
            msg = f"no plan satisfies the mission within k = {k} steps (try a larger `k`)"
        elif k_cap >= k_star:
            msg = (
                f"no plan satisfies the mission: infeasible at k = {k}, and "
                f"k* = {k_star} steps provably suffice"
            )
        else:
            msg = f"no plan within the cap k_max = {k_cap} (the proven bound is {k_star})"
        return Plan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats, attempts=attempts)
    msg = (
        f"the solver stopped ({last.result.message}) at k = {k} before finding a plan; "
        "raise `time_limit` or fix `k`"
    )
    return Plan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=attempts)


def _milp_plan(run: _Run, lower_bound: float | None, search: HorizonSearch) -> Plan:
    """The Plan of the best k-step MILP solution."""
    model, best = run.model, search.best
    if best is None:
        raise InternalError("a plan from a search that found none")
    k, res, x = best.k, best.result, best.result.x
    if x is None:
        raise InternalError("the solver reports a solution but returned no point")
    markings, firings = extract_plan(model, best.layout, x)
    metrics = PlanMetrics(
        res.objective,
        float(model.w @ firings.sum(axis=0)),
        int(firings.sum()),
        int(round(float(x[best.layout.b]))),
    )
    stats = run.stats(
        milp=best.problem.size(),
        k=k,
        solve_seconds=res.solve_seconds,
        metrics=metrics,
        mip_gap=res.mip_gap,
        nodes=res.nodes,
        solved_by="LP relaxation (integral)" if res.method == "lp" else "MILP",
        lp_seconds=res.lp_seconds,
        weights=_weights(run.options),
        search=_search_trace(run, lower_bound, search),
    )
    status = PlanStatus.OPTIMAL if res.status == MilpStatus.OPTIMAL else PlanStatus.FEASIBLE
    how = "fixed" if run.horizons.fixed else "automatic"
    msg = f"{status.value} plan for '{run.mission.spec_text}' with k = {k} ({how})"
    if search.all_k_optimal:
        msg += (
            "; no longer horizon can do better (it meets the horizon-free lower bound, "
            "within the MIP gap)"
        )
    elif status == PlanStatus.OPTIMAL:
        msg += (
            f": the best plan of {k} steps in lambda x distance + mu x congestion; a longer "
            "horizon was not proven unable to do better"
        )
    if status == PlanStatus.FEASIBLE:
        msg += f"; a limit stopped the optimality proof (gap {res.mip_gap:.3g})"
    return Plan(
        status,
        msg,
        METHOD,
        k=k,
        markings=markings,
        firings=firings,
        runs=token_runs(model, markings, firings),
        objective=res.objective,
        stats=stats,
        attempts=tuple(run.attempts),
    )


# --------------------------------------------------------------------------------------------
# Planning


def plan_boolean(model: TeamModel, spec: Formula, options: BooleanOptions | None = None) -> Plan:
    """Plan the team for a Boolean mission (soft collisions: the seed's congestion term).

    Parameters
    ----------
    model : TeamModel
        The team net.
    spec : Formula
        The mission.
    options : BooleanOptions, optional
        Horizon, weights, formulation and solver options (defaults: :class:`BooleanOptions`).

    Returns
    -------
    Plan
        Its status tells whether a plan was found (``OPTIMAL``, ``FEASIBLE``), the mission is
        infeasible (``INFEASIBLE``, within the stated horizon) or a limit stopped the search
        (``LIMIT``); ``stats`` hold the model sizes and the search.

    Raises
    ------
    InputError
        When the mission names regions the model does not have.
    """
    options = options or BooleanOptions()
    mission = prepare_mission(model, spec, options.solver.time_limit_s)
    if isinstance(mission, InfeasibleMission):
        stats = BooleanStats(net=mission.net, mission=mission.size)
        return Plan(PlanStatus.INFEASIBLE, mission.message, METHOD, stats=stats)
    run = _Run(model, mission, options, _horizons(mission.bounds, options), [])
    built, built_origin = _built_first(run)
    relaxation = _relax(run, only_way=built is None)
    if (
        built is not None
        and relaxation.walks is None
        and relaxation.result.status != MilpStatus.INFEASIBLE
        and not run.mission.out_of_time()
    ):
        relaxation = _levels_after(run, built, relaxation)
    if relaxation.result.status == MilpStatus.INFEASIBLE:
        return _infeasible_at_every_horizon(run)
    if relaxation.walks is not None:
        return _walks_plan(run, relaxation, relaxation.walks)
    incumbent, origin = relaxation.incumbent, None
    if built is not None and (
        incumbent is None or _objective(run, built) < _objective(run, incumbent) - 1e-9
    ):
        incumbent, origin = built, built_origin
    if incumbent is None:
        incumbent = _greedy_incumbent(run)
        origin = None if incumbent is None else GREEDY_ORIGIN
    search = _search(run, relaxation.lower_bound)
    if incumbent is not None and (
        search.best is None or search.best.objective > _objective(run, incumbent) + 1e-9
    ):
        return _walks_plan(run, relaxation, incumbent, search, origin)
    if search.best is None:
        return _no_plan(run, relaxation.lower_bound, search)
    return _milp_plan(run, relaxation.lower_bound, search)
