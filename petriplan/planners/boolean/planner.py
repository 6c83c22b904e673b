"""Boolean-specification planning on the team Petri net (the seed's MILP, formulation (2)).

:func:`plan_boolean` first solves the horizon-free relaxation
(:mod:`petriplan.planners.boolean.relax`): a lower bound on every horizon, a fast
infeasibility proof and, when its optimum can be realised as robot walks, the plan itself.
Otherwise it searches the horizon k of the k-step MILP (:mod:`petriplan.planners.boolean.milp`,
whose docstring states the formulation).  The names of those two modules that other code uses
are re-exported here.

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
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components, shortest_path

from petriplan.errors import InputError
from petriplan.petri.runs import token_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.milp import (  # noqa: F401 - re-exported
    FORMULATIONS,
    BooleanLayout,
    build_boolean_milp,
    clause_columns,
    completion,
    extract_plan,
    symmetric_costs,
)
from petriplan.planners.boolean.relax import (  # noqa: F401 - re-exported
    solve_relaxation,
    walk_plan,
    with_reachability,
)
from petriplan.planners.result import Attempt, Plan, PlanStatus
from petriplan.solve.milp import MilpProblem, MilpResult, MilpStatus, SolveOptions, solve
from petriplan.spec.boolean import Const, Final, Formula, Visit, atoms, format_formula
from petriplan.spec.clauses import ClauseForm, simplify, to_clauses

__all__ = [
    "BooleanOptions",
    "plan_boolean",
    "build_boolean_milp",
    "BooleanLayout",
    "horizon_bounds",
]

METHOD = "boolean-milp"
#: time for the horizon-free relaxation (a lower bound and a fast infeasibility proof)
AGGREGATE_BUDGET_S = 3.0
#: relative MIP gap of the horizon-free relaxation (HiGHS's default is 1e-4)
AGGREGATE_GAP = 1e-6


@dataclass(frozen=True)
class BooleanOptions:
    #: fixed horizon; ``None`` chooses it automatically (see the module docstring)
    k: int | None = None
    #: cap on the automatic horizon (default: the proven bound K*)
    k_max: int | None = None
    lam: float = 1.0
    mu: float = 1000.0
    solver: SolveOptions = field(default_factory=SolveOptions)
    #: with automatic k, keep growing k while the optimum improves
    refine: bool = True
    #: "crossings" (default, tightest LP), "entries" or "seed" (the printed rows); see
    #: build_boolean_milp
    formulation: str = "crossings"
    #: time for each refinement solve (default: the first plan's solve time, 0.25 .. 10 s)
    refine_budget_s: float | None = None
    #: the automatic search never builds a MILP larger than this (memory guard)
    max_variables: int = 3_000_000
    #: first try to realise the horizon-free relaxation's optimum as robot walks (exact when it
    #: works: see plan_boolean); False always solves the k-step MILP
    flow_first: bool = True
    #: bound the relaxation's firing counts by the team size (valid for symmetric costs: see
    #: build_boolean_milp); False leaves them unbounded (for comparison, bench/relaxation.py)
    walk_bound: bool = True
    #: time for the horizon-free relaxation (each of its solves), seconds
    relaxation_budget_s: float = AGGREGATE_BUDGET_S

    def __post_init__(self) -> None:
        for name in ("k", "k_max"):
            v = getattr(self, name)
            if v is not None and (int(v) != v or v < 1):
                raise InputError(f"{name} must be a whole number >= 1, not {v}", field=name)
        if not (math.isfinite(self.relaxation_budget_s) and self.relaxation_budget_s > 0):
            raise InputError(
                f"relaxation_budget_s must be a positive number, not {self.relaxation_budget_s}",
                field="relaxation_budget_s",
            )
        for name in ("lam", "mu"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise InputError(f"{name} must be a finite number >= 0, not {v}", field=name)


# --------------------------------------------------------------------------------------------
# Horizon bounds


def _unit_literals(cf: ClauseForm) -> tuple[list[Formula], list[Formula]]:
    """Atoms forced true and forced false by unit clauses."""
    pos, neg = [], []
    for c in cf.clauses:
        if len(c) == 1 and abs(c[0]) <= len(cf.atoms):
            (pos if c[0] > 0 else neg).append(cf.atoms[abs(c[0]) - 1])
    return pos, neg


def _place_graph(model: TeamModel, allowed: np.ndarray) -> sp.csr_matrix:
    keep = allowed[model.src] & allowed[model.dst]
    return sp.csr_matrix(
        (np.ones(int(keep.sum())), (model.src[keep], model.dst[keep])),
        shape=(model.n_places, model.n_places),
    )


def horizon_bounds(model: TeamModel, cf: ClauseForm) -> tuple[int, int, np.ndarray, list[str]]:
    """``(k_lower, k_star, forbidden_places, reasons)``.

    ``forbidden_places`` are cells of regions whose visit the formula forbids by a unit clause;
    ``reasons`` explain a mission that is infeasible for structural reasons (then non-empty).
    """
    pos, neg = _unit_literals(cf)
    gidx = {g: i for i, g in enumerate(model.region_names)}
    V = model.V.toarray().astype(bool)
    forbidden = np.zeros(model.n_places, dtype=bool)
    for a in neg:
        if isinstance(a, Visit):
            forbidden |= V[gidx[a.region]]
    reasons: list[str] = []
    for a in pos:
        if a in neg:
            reasons.append(f"the mission both requires and forbids visiting {a.region}")
    for r, p in enumerate(model.robot_places):
        if forbidden[p]:
            bad = [a.region for a in neg if isinstance(a, Visit) and V[gidx[a.region], p]]
            reasons.append(f"robot {r} starts in {bad[0]}, which the mission forbids visiting")
    allowed = ~forbidden
    graph = _place_graph(model, allowed)
    starts = np.unique(model.robot_places[allowed[model.robot_places]])
    k_lower = 1
    if len(starts):
        dist = shortest_path(graph, unweighted=True, directed=True, indices=starts)
        best = dist.min(axis=0)
        for a in pos:
            if a in neg:
                continue
            region = V[gidx[a.region]]  # type: ignore[attr-defined]
            cells = np.flatnonzero(region & allowed)
            d = best[cells].min() if len(cells) else np.inf
            if not np.isfinite(d):
                kind = "end in" if isinstance(a, Final) else "visit"
                if not region.any():
                    why = "it has no free cell (it lies inside obstacles)"
                elif not len(cells):
                    why = "the mission forbids visiting every cell of it"
                else:
                    why = "no robot can reach it without entering a forbidden region"
                    if not forbidden.any():
                        why = "no robot can reach it (it is in another part of the free space)"
                reasons.append(
                    f"the mission requires a robot to {kind} {a.region}, but {why}"  # type: ignore[attr-defined]
                )
            else:
                k_lower = max(k_lower, int(d))
        _, comp = connected_components(graph, directed=False)
        sizes = np.bincount(comp[allowed])
        c = int(max(sizes[np.unique(comp[starts])]))
    else:
        c = 1
    n_regions = len({a.region for a in cf.atoms})  # type: ignore[attr-defined]
    k_star = max(1, (n_regions + 1) * (c - 1))
    return k_lower, k_star, np.flatnonzero(forbidden), reasons


# --------------------------------------------------------------------------------------------
# Planning


def _milp_for(
    model, cf, k, options: BooleanOptions, forbidden
) -> tuple[MilpProblem, BooleanLayout]:
    """The k-step MILP with the options' weights and formulation."""
    return build_boolean_milp(
        model,
        cf,
        k,
        lam=options.lam,
        mu=options.mu,
        forbidden_places=forbidden,
        formulation=options.formulation,
    )


def solve_at_horizon(model, cf, k, options, forbidden=None, deadline=None, budget=None):
    """Build and solve the MILP for one horizon ``k``: ``(problem, layout, result)``."""
    problem, layout = _milp_for(model, cf, k, options, forbidden)
    solver = replace(options.solver, label=f"k = {k}")
    limits = [
        x
        for x in (budget, None if deadline is None else deadline - time.perf_counter())
        if x is not None
    ]
    if limits:
        solver = replace(solver, time_limit_s=max(min(limits), 1e-3))
    return problem, layout, solve(problem, solver, completion(model, cf, layout))


def _walks_cost(model, options, firings) -> tuple[float, float, int]:
    """``(objective, distance, congestion)`` of robot walks' ``firings``, as the k-step MILP
    counts them (objective = lambda distance + mu congestion)."""
    total = firings.sum(axis=0)
    distance = float(model.w @ total)
    congestion = int((model.post @ total).max(initial=0))
    return options.lam * distance + options.mu * congestion, distance, congestion


def _grow(k: int) -> int:
    return max(k + 1, math.ceil(1.5 * k))


def _finish_flow(
    model,
    cf,
    spec_text,
    options,
    fast,
    *,
    agg,
    agg_res,
    base_stats,
    attempts,
    k_lower,
    k_star,
    t_start,
    schedule_fixed,
    forbidden,
    lower_bound=None,
    search_extra=None,
    origin=None,
):
    """The Plan of the walks ``fast``: the relaxation's, optimal for every horizon when the
    relaxation was solved to optimality; else (or when ``origin`` names another source of
    walks) a feasible plan with its gap to ``lower_bound``."""
    runs, markings, firings = fast
    k = runs.shape[1] - 1
    objective, distance, congestion = _walks_cost(model, options, firings)
    proven = origin is None and agg_res.status == MilpStatus.OPTIMAL
    bound = agg_res.bound if proven else lower_bound
    sized, _ = _milp_for(model, cf, k, options, forbidden)
    search = {
        "k_lower": k_lower,
        "k_star": k_star,
        "lower_bound": bound,
        "optimal_for_every_k": proven,
        **(search_extra or {}),
        "total_seconds": time.perf_counter() - t_start,
        "attempts": [a.__dict__ for a in attempts],
        "relaxation": agg.statistics(),
    }
    stats = {
        **base_stats,
        **sized.statistics(),
        "k": k,
        "solve_seconds": agg_res.solve_seconds,
        "objective": objective,
        "congestion": congestion,
        "distance": distance,
        "moves": int(firings.sum()),
        "mip_gap": (
            None if bound is None else max(0.0, objective - bound) / max(1.0, abs(objective))
        ),
        "nodes": agg_res.nodes,
        "solved_by": "horizon-free relaxation + flow decomposition"
        if origin is None
        else "walks built on the cell graph",
        "lp_seconds": agg_res.lp_seconds,
        "lambda": options.lam,
        "mu": options.mu,
        "formulation": options.formulation,
        "search": search,
    }
    how = "fixed" if schedule_fixed else "automatic: the longest walk"
    if proven:
        status = PlanStatus.OPTIMAL
        msg = (
            f"optimal plan for '{spec_text}' with k = {k} ({how}); it meets the horizon-free "
            "lower bound, so no horizon can do better (within the MIP gap)"
        )
    else:
        status = PlanStatus.FEASIBLE
        gap = stats["mip_gap"]
        source = origin or (
            "the horizon-free relaxation's solution realised as robot walks (with detours "
            "where its visits needed them)"
        )
        msg = (
            f"feasible plan for '{spec_text}' with k = {k} ({how}), the best found: "
            f"{source}; optimality was not proven"
            + (f" (gap {gap:.3g} to the lower bound {bound:.6g})" if gap is not None else "")
        )
    return Plan(
        status,
        msg,
        METHOD,
        k=k,
        markings=markings,
        firings=firings,
        runs=runs,
        objective=objective,
        stats=stats,
        attempts=tuple(attempts),
    )


def plan_boolean(model: TeamModel, spec: Formula, options: BooleanOptions | None = None) -> Plan:
    """Plan the team for a Boolean ``spec``; the status tells whether a plan was found."""
    options = options or BooleanOptions()
    t_start = time.perf_counter()
    spec_text = format_formula(spec)
    unknown = {a.region for a in atoms(spec)} - set(model.region_names)
    if unknown:
        raise InputError(f"unknown region(s) in the mission: {', '.join(sorted(unknown))}")
    cf = to_clauses(spec)
    base_stats = {
        "places": model.n_places,
        "transitions": model.n_transitions,
        "regions": model.n_regions,
        "robots": model.n_robots,
        "clauses": len(cf.clauses),
        "auxiliary_variables": cf.n_aux,
        "cnf": cf.is_cnf,
    }

    if isinstance(simplify(spec), Const) and not simplify(spec).value or cf.trivially_false:
        return Plan(
            PlanStatus.INFEASIBLE,
            "the mission is a contradiction (always false)",
            METHOD,
            stats=base_stats,
        )
    k_lower, k_star, forbidden, reasons = horizon_bounds(model, cf)
    if reasons:
        return Plan(PlanStatus.INFEASIBLE, "; ".join(reasons), METHOD, stats=base_stats)

    deadline = None
    if options.solver.time_limit_s is not None:
        deadline = t_start + options.solver.time_limit_s
    if options.k is not None:
        schedule_fixed = True
        k = int(options.k)
        k_cap = k
    else:
        schedule_fixed = False
        k_cap = min(k_star, options.k_max) if options.k_max is not None else k_star
        k = min(k_lower, k_cap)

    attempts: list[Attempt] = []
    best: tuple[int, MilpProblem, BooleanLayout, MilpResult] | None = None
    lower_bound = None
    all_k_optimal = False

    def relaxation(walk_bound: bool, opts):
        """Build and solve the horizon-free relaxation: ``(result, problem, plan or None)``."""
        problem, layout = build_boolean_milp(
            model,
            cf,
            1,
            lam=options.lam,
            mu=options.mu,
            forbidden_places=forbidden,
            aggregate=True,
            walk_bound=walk_bound,
        )
        return solve_relaxation(
            model,
            cf,
            spec,
            problem,
            layout,
            opts,
            options.flow_first,
            int(options.k) if schedule_fixed else None,
            forbidden,
        )

    # the horizon-free relaxation: a bound, an infeasibility proof and, often, the plan itself;
    # it never gets more than a few seconds
    agg_opts = replace(
        options.solver,
        label="horizon-free relaxation",
        time_limit_s=min(
            options.relaxation_budget_s, options.solver.time_limit_s or options.relaxation_budget_s
        ),
        # its plan is claimed optimal for every horizon: solve it to a tight gap
        mip_rel_gap=AGGREGATE_GAP
        if options.solver.mip_rel_gap is None
        else options.solver.mip_rel_gap,
    )
    agg_res, agg, fast = relaxation(options.walk_bound, agg_opts)
    attempts.append(
        Attempt(0, f"relaxation-{agg_res.status.value}", agg_res.solve_seconds, agg_res.objective)
    )
    bounds = [agg_res.bound] if agg_res.bound is not None else []
    if (
        fast is None
        and agg_res.status not in (MilpStatus.OPTIMAL, MilpStatus.INFEASIBLE)
        and options.walk_bound
        and symmetric_costs(model)
        and (deadline is None or deadline - time.perf_counter() > 0.5)
    ):
        # HiGHS's search on the bounded relaxation missed its budget; the unbounded one is a
        # different (weaker, but sometimes luckier) model: try it once, keep the better bound
        free_opts = agg_opts
        if deadline is not None:
            left = max(0.1, deadline - time.perf_counter())
            free_opts = replace(agg_opts, time_limit_s=min(agg_opts.time_limit_s, left))
        res2, free, fast2 = relaxation(False, free_opts)
        attempts.append(
            Attempt(
                0, f"relaxation-unbounded-{res2.status.value}", res2.solve_seconds, res2.objective
            )
        )
        if res2.bound is not None:
            bounds.append(res2.bound)
        if fast2 is not None or res2.status == MilpStatus.INFEASIBLE:
            total = agg_res.solve_seconds + res2.solve_seconds
            agg_res, agg, fast = replace(res2, solve_seconds=total), free, fast2
    if agg_res.status == MilpStatus.INFEASIBLE:
        stats = {
            **base_stats,
            "search": {
                "k_lower": k_lower,
                "k_star": k_star,
                "attempts": [a.__dict__ for a in attempts],
            },
        }
        return Plan(
            PlanStatus.INFEASIBLE,
            "no plan satisfies the mission at any horizon: even the relaxation that "
            "ignores time steps is infeasible",
            METHOD,
            stats=stats,
            attempts=tuple(attempts),
        )
    if bounds:
        lower_bound = max(bounds)  # both relaxations bound every plan from below
    if fast is not None and fast[0].shape[1] - 1 > k_cap:
        # the relaxation's walks need more steps than the cap k_max allows: the k-step search
        # below looks for the best plan within the cap instead
        attempts.append(Attempt(0, "relaxation-walks-exceed-k-max", 0.0, None))
        fast = None
    incumbent = None
    if fast is not None and agg_res.status != MilpStatus.OPTIMAL:
        # walks of a relaxation that a limit stopped: a plan, not a proven one; the k-step
        # search below may do better, and this one is kept if it does not
        incumbent, fast = fast, None
    flow_args = dict(
        agg=agg,
        agg_res=agg_res,
        base_stats=base_stats,
        attempts=attempts,
        k_lower=k_lower,
        k_star=k_star,
        t_start=t_start,
        schedule_fixed=schedule_fixed,
        forbidden=forbidden,
        lower_bound=lower_bound,
    )
    if fast is not None:
        return _finish_flow(model, cf, spec_text, options, fast, **flow_args)
    origin = None
    if incumbent is None:  # walks built directly, kept in case HiGHS finds nothing in time
        from petriplan.planners.boolean.greedy import greedy_walks

        built = greedy_walks(model, spec, cf, forbidden, int(options.k) if schedule_fixed else None)
        if built is not None and built[0].shape[1] - 1 <= k_cap:
            incumbent = built
            origin = (
                "walks built on the cell graph (robots assigned to the final regions, detours "
                "for the visits)"
            )
            objective = _walks_cost(model, options, built[2])[0]
            attempts.append(Attempt(0, "greedy-walks", 0.0, objective))
    refine_stopped = False
    size_capped = False
    per_step = model.n_places + model.n_transitions
    while True:
        if (
            not schedule_fixed
            and k * per_step > options.max_variables
            and attempts
            and best is None
        ):
            size_capped = True
            break
        budget = None
        if best is not None:  # refining: an optional improvement gets a bounded time budget
            budget = options.refine_budget_s
            if budget is None:
                budget = min(max(0.25, best[3].solve_seconds), 10.0)
        problem, layout, res = solve_at_horizon(model, cf, k, options, forbidden, deadline, budget)
        attempts.append(Attempt(k, res.status.value, res.solve_seconds, res.objective))
        if best is not None and res.status != MilpStatus.OPTIMAL:
            refine_stopped = True  # the refinement hit its budget: keep the proven plan
            break
        if res.status.has_solution:
            improved = best is None or res.objective < best[3].objective - 1e-9 * max(
                1.0, abs(best[3].objective)
            )
            if improved:
                best = (k, problem, layout, res)
            if (
                lower_bound is not None
                and res.status == MilpStatus.OPTIMAL
                and res.objective <= lower_bound + 1e-7 * max(1.0, abs(lower_bound))
            ):
                all_k_optimal = True  # no horizon can beat the horizon-free lower bound
                break
            if schedule_fixed or not options.refine or not improved or k >= k_cap:
                break
            if res.status != MilpStatus.OPTIMAL:
                break  # a limit was hit: stop searching
        elif res.status == MilpStatus.INFEASIBLE:
            if best is not None or schedule_fixed or k >= k_cap:
                break
        else:  # limit without a solution, unbounded or error
            break
        if deadline is not None and time.perf_counter() >= deadline:
            break
        k = min(_grow(k), k_cap)

    if incumbent is not None and (
        best is None or best[3].objective > _walks_cost(model, options, incumbent[2])[0] + 1e-9
    ):
        extra = {"k_cap": k_cap, "refinement_stopped_by_budget": refine_stopped}
        return _finish_flow(
            model, cf, spec_text, options, incumbent, **flow_args, search_extra=extra, origin=origin
        )
    total = time.perf_counter() - t_start
    search = {
        "k_lower": k_lower,
        "k_star": k_star,
        "k_cap": k_cap,
        "lower_bound": lower_bound,
        "optimal_for_every_k": all_k_optimal,
        "refinement_stopped_by_budget": refine_stopped,
        "total_seconds": total,
        "attempts": [a.__dict__ for a in attempts],
    }
    if best is None and size_capped:
        stats = {**base_stats, "search": search}
        tried = [a.k for a in attempts if a.k > 0]
        what = f"no plan up to k = {tried[-1]}; a larger" if tried else "the first"
        msg = (
            f"{what} horizon would exceed the model size cap of {options.max_variables} "
            f"variables (the proven bound is k* = {k_star}); fix --k or raise the cap"
        )
        return Plan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=tuple(attempts))
    if best is None:
        last = attempts[-1]
        stats = {
            **base_stats,
            **problem.statistics(),
            "k": k,
            "solve_seconds": res.solve_seconds,
            "search": search,
        }
        if res.status == MilpStatus.INFEASIBLE:
            if schedule_fixed:
                msg = f"no plan satisfies the mission within k = {k} steps (try a larger --k)"
            elif k_cap >= k_star:
                msg = (
                    f"no plan satisfies the mission: infeasible at k = {k}, and "
                    f"k* = {k_star} steps provably suffice"
                )
            else:
                msg = f"no plan within the cap k_max = {k_cap} (the proven bound is {k_star})"
            return Plan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats, attempts=tuple(attempts))
        msg = (
            f"the solver stopped ({res.message}) at k = {last.k} before finding a plan; "
            "raise --time-limit or fix --k"
        )
        return Plan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=tuple(attempts))

    k, problem, layout, res = best
    markings, firings = extract_plan(model, layout, res.x)
    runs = token_runs(model, markings, firings)
    b = float(res.x[layout.b])
    stats = {
        **base_stats,
        **problem.statistics(),
        "k": k,
        "solve_seconds": res.solve_seconds,
        "objective": res.objective,
        "congestion": int(round(b)),
        "distance": float(model.w @ firings.sum(axis=0)),
        "moves": int(firings.sum()),
        "mip_gap": res.mip_gap,
        "nodes": res.nodes,
        "solved_by": "LP relaxation (integral)" if res.method == "lp" else "MILP",
        "lp_seconds": res.lp_seconds,
        "lambda": options.lam,
        "mu": options.mu,
        "formulation": options.formulation,
        "search": search,
    }
    status = PlanStatus.OPTIMAL if res.status == MilpStatus.OPTIMAL else PlanStatus.FEASIBLE
    how = "fixed" if schedule_fixed else "automatic"
    msg = f"{status.value} plan for '{spec_text}' with k = {k} ({how})"
    if all_k_optimal:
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
        runs=runs,
        objective=res.objective,
        stats=stats,
        attempts=tuple(attempts),
    )
