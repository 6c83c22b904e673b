"""LTL (co-safe and general) missions on the team Petri net.

:func:`plan_ltl_petri` tries, in order (``method="auto"``):

1. **stage MILPs along accepting runs of the automaton** (:mod:`petriplan.planners.temporal.stages`,
   after Kloetzer & Mahulea, DEDS 2020): horizon-free, a few milliseconds each; sound, not
   complete, not proven optimal; soft collisions;
2. **the quotient check**: the product search (:mod:`~petriplan.planners.temporal.product`)
   on the quotient
   net, whose places are the connected sets of cells of one letter (RMTool's reduced system).
   A robot moving inside a merged place keeps its letter, so the quotient has exactly the
   feasible missions of the full net (with soft collisions): "infeasible" there is a proof, and
   a quotient plan is walked out in the full net (sound, not optimal).  It is small when the
   regions are few, but it is a product: it grows with the team, and it is capped;
3. **the net composed with the Büchi automaton** in one MILP over a horizon of k steps
   (:mod:`petriplan.planners.temporal.composed`, after Hustiu, Mahulea, Kloetzer, Lesage, TAC 2024,
   "Büchi included"): exact for its horizon and the only method for hard collisions.

All three start from the mission prepared by :func:`~petriplan.planners.temporal.prepare.prepare`
(the automaton pruned to what the team can show, horizon bounds, a structural proof of
infeasibility).  This module holds the options, the driver and the quotient check (whose
quotient net and realisation are in :mod:`petriplan.planners.temporal.common`).

**Guarantees.**  Every method is sound: a plan decodes to robot runs whose word the automaton
accepts (checked again before returning, and verified on the continuous trajectories by the
pipeline).  The composed MILP is complete up to its horizon: if a plan of at most k steps
exists, the k-step MILP finds the cheapest one; k is searched from a lower bound (hop distances
to the regions the automaton must see) and grown by half until the MILP is feasible, then while
the optimum improves.  ``stats['proof']`` says why a mission is infeasible: "structural" (no
accepting run over the letters the team can show, after removing the cells no accepting run
can enter), "quotient" (the exact quotient check), or "horizon" (no plan within k_max steps:
not a proof).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

from petriplan.errors import InputError
from petriplan.petri.runs import firings_of_runs, markings_of_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.result import Attempt, PlanStatus
from petriplan.planners.temporal.common import (
    LtlPlan,
    check_plan,
    cycle_fields,
    quotient,
    realise_quotient,
)
from petriplan.planners.temporal.composed import METHOD, LtlLayout, build_ltl_milp, plan_composed
from petriplan.planners.temporal.prepare import Prepared, prepare
from petriplan.planners.temporal.prepare import replace_edges as replace_edges
from petriplan.planners.temporal.product import ProductOptions, plan_product
from petriplan.planners.temporal.stages import StageBudget, plan_stages
from petriplan.solve.milp import SolveOptions
from petriplan.spec.automata import MAX_TABLE_PROPS, Automaton

__all__ = ["LtlPetriOptions", "plan_ltl_petri", "build_ltl_milp", "LtlLayout", "METHOD"]

COLLISIONS = ("soft", "hard")
SUFFIX = ("auto", "never", "always")
METHODS = ("auto", "stages", "composed")


@dataclass(frozen=True)
class LtlPetriOptions:
    #: fixed horizon (steps; for a lasso, of the prefix and of the cycle each); None: search
    k: int | None = None
    #: cap on the automatic horizon (default: (automaton states + 1) x the hop diameter)
    k_max: int | None = None
    lam: float = 1.0
    mu: float = 1000.0
    #: "soft" (congestion cost mu b) or "hard" (at most one robot per cell, no swaps)
    collisions: str = "soft"
    #: "auto": stop if possible, else (formulas that are not co-safe) a suffix cycle;
    #: "never": stop only; "always": a suffix cycle
    suffix: str = "auto"
    solver: SolveOptions = field(default_factory=SolveOptions)
    #: keep growing k while the optimum improves
    refine: bool = True
    #: never build a MILP larger than this
    max_variables: int = 2_000_000
    #: "auto": stage MILPs along automaton runs first (fast, soft collisions), then the
    #: composed k-step MILP; "stages" or "composed" alone
    method: str = "auto"
    stages: StageBudget = field(default_factory=StageBudget)
    #: wall-clock cap of the whole planner (None: no cap)
    time_limit_s: float | None = 300.0
    #: caps of the quotient check
    quotient_max_states: int = 2_000_000
    quotient_max_memory_mb: float = 1024.0
    quotient_time_limit_s: float = 60.0

    def __post_init__(self) -> None:
        for name in ("k", "k_max"):
            v = getattr(self, name)
            if v is not None and (int(v) != v or v < 1):
                raise InputError(f"{name} must be a whole number >= 1, not {v}", field=name)
        for name in ("lam", "mu"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise InputError(f"{name} must be a finite number >= 0, not {v}", field=name)
        if self.collisions not in COLLISIONS:
            raise InputError(
                f"unknown collision mode '{self.collisions}' (choose soft or hard)",
                field="collisions",
            )
        if self.method not in METHODS:
            raise InputError(
                f"unknown method '{self.method}' (choose auto, stages or composed)",
                field="method",
            )
        if self.suffix not in SUFFIX:
            raise InputError(
                f"unknown suffix mode '{self.suffix}' (choose auto, never or always)",
                field="suffix",
            )


def plan_ltl_petri(
    model: TeamModel, aut: Automaton, options: LtlPetriOptions | None = None
) -> LtlPlan:
    """Plan the team for the automaton ``aut`` on its Petri net.

    ``method="auto"`` (default): (1) stage MILPs along accepting runs of the automaton
    (:mod:`petriplan.planners.temporal.stages`; soft collisions); (2) if none works, the quotient
    check: the product search on the quotient net (cells of one letter merged), which decides
    feasibility exactly: "infeasible" there is a proof, and with soft collisions its plan is
    realised in the full net; (3) the composed k-step MILP (hard collisions, or when the
    quotient is too large).  ``"stages"`` and ``"composed"`` run one method alone."""
    options = options or LtlPetriOptions()
    t_start = time.perf_counter()
    hard = options.collisions == "hard"
    if hard and (model.m0 > 1).any():
        raise InputError(
            "hard collision avoidance needs the robots to start in distinct cells",
            field="robots",
        )
    if len(aut.propositions) > MAX_TABLE_PROPS:
        raise InputError(
            f"the mission names {len(aut.propositions)} regions; the Petri-net LTL planner "
            f"supports at most {MAX_TABLE_PROPS} (use the product baseline)"
        )
    modes = []
    if options.suffix in ("auto", "never"):
        modes.append(False)
    if options.suffix == "always" or (options.suffix == "auto" and not aut.cosafe):
        modes.append(True)
    base = {
        "places": model.n_places,
        "transitions": model.n_transitions,
        "robots": model.n_robots,
        "automaton_states": aut.n_states,
        "automaton_edges": aut.n_edges,
        "collisions": options.collisions,
        "exact_reading": not aut.stutter_invariant,
    }
    attempts: list[Attempt] = []
    deadline = None
    if options.time_limit_s is not None:
        deadline = t_start + options.time_limit_s
    if options.solver.time_limit_s is not None:
        end = t_start + options.solver.time_limit_s
        deadline = end if deadline is None else min(deadline, end)

    def finish(plan: LtlPlan) -> LtlPlan:
        plan.stats["attempts"] = [a.__dict__ for a in attempts]
        plan.stats["seconds"] = time.perf_counter() - t_start
        return replace(plan, attempts=tuple(attempts))

    def infeasible(msg: str, proof: str) -> LtlPlan:
        stats = {**base, "proof": proof}
        return finish(LtlPlan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats))

    cache: dict[bool, Prepared] = {}

    def prep_of(lasso: bool) -> Prepared:
        if lasso not in cache:
            cache[lasso] = prepare(model, aut, lasso)
        return cache[lasso]

    any_prep = prep_of(modes[0])
    base.update(
        automaton_states_used=any_prep.aut.n_states, automaton_edge_cubes=len(any_prep.cubes)
    )
    if all(prep_of(m).proof is not None for m in modes):
        return infeasible(f"no plan satisfies the mission: {any_prep.proof}", "structural")
    # (1) stages
    if options.method != "composed" and not hard:
        for lasso in modes:
            prep = prep_of(lasso)
            if prep.proof is not None:
                continue
            budget = options.stages
            if deadline is not None:
                left = max(deadline - time.perf_counter(), 1e-3)
                budget = replace(budget, time_limit_s=min(budget.time_limit_s, left))
            staged = plan_stages(
                model,
                prep,
                lasso=lasso,
                lam=options.lam,
                mu=options.mu,
                solver=options.solver,
                budget=budget,
                attempts=attempts,
                base_stats=dict(base),
            )
            if staged is not None:
                return finish(staged)
        if options.method == "stages":
            return infeasible(
                "no stage plan along the automaton runs tried (the stage method is not "
                "complete: use method 'auto' or 'composed')",
                "none",
            )
    # (2) the quotient decides feasibility
    if options.method == "auto":
        found = _quotient_plan(model, any_prep, options, attempts, deadline)
        if found is not None and found[0] == "infeasible":
            return infeasible(
                "no plan satisfies the mission: the product of the quotient net (cells of one "
                f"letter merged, {found[1]} states) with the automaton has no accepting run",
                "quotient",
            )
        if found is not None and found[0] == "plan" and not hard:
            plan = _realised(model, any_prep, found[1], found[2], options, base)
            return finish(plan)
    # (3) the composed MILP
    last = None
    for lasso in modes:
        prep = prep_of(lasso)
        if prep.proof is not None:
            continue
        result = plan_composed(model, prep, options, lasso, hard, attempts, deadline, base, t_start)
        if result.status.has_plan or result.status == PlanStatus.LIMIT:
            return finish(result)
        last = result
    stats = {**base, "proof": "horizon"}
    msg = last.message if last is not None else "no plan"
    return finish(LtlPlan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats))


def _quotient_plan(model, prep, options, attempts, deadline):
    """("infeasible", states) | ("plan", quotient, plan) | None (the search hit a cap)."""
    t0 = time.perf_counter()
    q = quotient(model, prep.tl)
    left = options.quotient_time_limit_s
    if deadline is not None:
        left = min(left, max(deadline - time.perf_counter(), 1e-3))
    lasso = {"auto": None, "never": False, "always": True}[options.suffix]
    res = plan_product(
        q.model,
        prep.aut,
        ProductOptions(
            max_states=options.quotient_max_states,
            max_memory_mb=options.quotient_max_memory_mb,
            time_limit_s=left,
            lasso=lasso,
        ),
    )
    attempts.append(
        Attempt(0, f"quotient-{res.status.value}", time.perf_counter() - t0, res.objective)
    )
    if res.status == PlanStatus.INFEASIBLE:
        return ("infeasible", res.stats.get("product_states", 0))
    if res.status.has_plan:
        return ("plan", q, res)
    return None


def _realised(model, prep, q, qplan, options, base) -> LtlPlan:
    runs, cycle_runs = realise_quotient(model, q, qplan.runs, qplan.cycle_runs)
    word, cyc = check_plan(prep.aut, prep.tl, runs, cycle_runs)
    firings = firings_of_runs(model, runs)
    kw = {}
    stats = dict(base)
    total = firings.sum(axis=0)
    if cycle_runs is not None:
        kw = cycle_fields(model, cycle_runs, stats)
        total = total + kw["cycle_firings"].sum(axis=0)
    distance = float(model.w @ firings.sum(axis=0))
    congestion = int((model.post @ total).max(initial=0))
    objective = options.lam * float(model.w @ total) + options.mu * congestion
    k = runs.shape[1] - 1
    stats.update(
        k=k,
        distance=distance,
        congestion=congestion,
        objective=objective,
        moves=int(firings.sum()),
        quotient_places=q.model.n_places,
        quotient_product_states=qplan.stats.get("product_states"),
        solved_by="quotient product, realised in the full net",
    )
    shape = "a suffix cycle" if cycle_runs is not None else "the robots stopping"
    msg = (
        f"feasible plan ending with {shape}, k = {k}: a plan of the quotient net "
        f"({q.model.n_places} merged places) walked out in the full net (sound, not optimal)"
    )
    return LtlPlan(
        PlanStatus.FEASIBLE,
        msg,
        "ltl-petri-quotient",
        k=k,
        markings=markings_of_runs(runs, model.n_places),
        firings=firings,
        runs=runs,
        objective=objective,
        stats=stats,
        propositions=prep.tl.propositions,
        word=tuple(word),
        cycle_word=tuple(cyc),
        **kw,
    )
