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
infeasibility).  This module holds the driver and the quotient check (whose quotient net and
realisation are in :mod:`petriplan.planners.temporal.common`); the options are in
:mod:`~petriplan.planners.temporal.options`.

**Guarantees.**  Every method is sound: a plan decodes to robot runs whose word the automaton
accepts (checked again before returning, and verified on the continuous trajectories by the
pipeline).  The composed MILP is complete up to its horizon: if a plan of at most k steps
exists, the k-step MILP finds the cheapest one; k is searched from a lower bound (hop distances
to the regions the automaton must see) and grown by half until the MILP is feasible, then while
the optimum improves.  ``stats.proof`` says why a mission is infeasible: "structural" (no
accepting run over the letters the team can show, after removing the cells no accepting run
can enter), "quotient" (the exact quotient check), or "horizon" (no plan within k_max steps:
not a proof).
"""

from __future__ import annotations

import time
from dataclasses import replace
from typing import Any, NamedTuple

from petriplan.errors import InputError, InternalError
from petriplan.petri.runs import firings_of_runs, markings_of_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.result import (
    Attempt,
    AttemptKind,
    AttemptStatus,
    NetSize,
    PlanMetrics,
    PlanStatus,
)
from petriplan.planners.temporal.common import (
    LtlPlan,
    Quotient,
    check_plan,
    cycle_fields,
    quotient,
    realise_quotient,
    suffix_lasso,
)
from petriplan.planners.temporal.composed import METHOD, LtlLayout, build_ltl_milp, plan_composed
from petriplan.planners.temporal.options import (
    COLLISIONS,
    METHODS,
    Collisions,
    LtlPetriOptions,
    Method,
)
from petriplan.planners.temporal.prepare import Prepared, prepare
from petriplan.planners.temporal.product import ProductOptions, plan_product
from petriplan.planners.temporal.stages import plan_stages
from petriplan.planners.temporal.stats import (
    AutomatonSize,
    PetriStats,
    Proof,
    QuotientSize,
    product_stats,
)
from petriplan.spec.automata import MAX_TABLE_PROPS, Automaton, count_proposition

__all__ = [
    "LtlPetriOptions",
    "plan_ltl_petri",
    "build_ltl_milp",
    "LtlLayout",
    "METHOD",
    "Collisions",
    "COLLISIONS",
    "Method",
    "METHODS",
]


class _Run:
    """One call of the planner: its inputs, clock and deadline, the attempts so far, the
    mission prepared for each ending (``first`` at once) and the statistics every plan
    carries."""

    def __init__(self, model: TeamModel, aut: Automaton, options: LtlPetriOptions, first: bool):
        self.model, self.aut, self.options = model, aut, options
        self.t_start = time.perf_counter()
        self.hard = options.collisions == "hard"
        self.attempts: list[Attempt] = []
        self.deadline: float | None = None
        if options.time_limit_s is not None:
            self.deadline = self.t_start + options.time_limit_s
        if options.solver.time_limit_s is not None:
            end = self.t_start + options.solver.time_limit_s
            self.deadline = end if self.deadline is None else min(self.deadline, end)
        self._prepared: dict[bool, Prepared] = {}
        self.first = self.prep(first)
        self.base = PetriStats(
            net=NetSize(model.n_places, model.n_transitions, model.n_robots),
            automaton=AutomatonSize(
                states=aut.n_states,
                edges=aut.n_edges,
                states_used=self.first.aut.n_states,
                edge_cubes=len(self.first.cubes),
            ),
            collisions=options.collisions,
            exact_reading=not aut.stutter_invariant,
        )

    def prep(self, lasso: bool) -> Prepared:
        """The mission prepared for a plan that stops or (``lasso``) ends in a cycle."""
        if lasso not in self._prepared:
            self._prepared[lasso] = prepare(self.model, self.aut, lasso)
        return self._prepared[lasso]

    def finish(self, plan: LtlPlan) -> LtlPlan:
        """``plan`` with every attempt and the planner's time."""
        attempts = tuple(self.attempts)
        seconds = time.perf_counter() - self.t_start
        if not isinstance(plan.stats, PetriStats):
            raise InternalError(f"a Petri-net plan with {type(plan.stats).__name__}")
        stats = replace(plan.stats, attempts=attempts, seconds=seconds)
        return replace(plan, stats=stats, attempts=attempts)

    def infeasible(self, msg: str, proof: Proof) -> LtlPlan:
        stats = replace(self.base, proof=proof)
        return self.finish(LtlPlan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats))


def _check_input(model: TeamModel, aut: Automaton, options: LtlPetriOptions) -> None:
    if options.collisions == "hard" and (model.cell_map @ model.m0 > 1).any():
        raise InputError(
            "hard collision avoidance needs the robots to start in distinct cells",
            field="robots",
        )
    if len(aut.propositions) > MAX_TABLE_PROPS:
        raise InputError(
            f"the mission names {len(aut.propositions)} regions; the Petri-net LTL planner "
            f"supports at most {MAX_TABLE_PROPS} (use the product baseline)"
        )


def _endings(options: LtlPetriOptions, aut: Automaton) -> list[bool]:
    """The endings to try, in order: False (the robots stop), True (a suffix cycle)."""
    modes = []
    if options.suffix in ("auto", "never"):
        modes.append(False)
    if options.suffix == "always" or (options.suffix == "auto" and not aut.cosafe):
        modes.append(True)
    return modes


def plan_ltl_petri(
    model: TeamModel, aut: Automaton, options: LtlPetriOptions | None = None
) -> LtlPlan:
    """Plan the team for the automaton ``aut`` on its Petri net.

    ``method="auto"`` (default): (1) stage MILPs along accepting runs of the automaton
    (:mod:`petriplan.planners.temporal.stages`; soft collisions); (2) if none works, the
    quotient check: the product search on the quotient net (cells of one letter merged), which
    decides feasibility exactly: "infeasible" there is a proof, and with soft collisions its
    plan is realised in the full net; (3) the composed k-step MILP (hard collisions, or when
    the quotient is too large).  ``"stages"`` and ``"composed"`` run one method alone.  A
    mission with counts (``count(Y)>=n``, at least n robots in Y at once) goes to the composed
    MILP at once: the stages and the quotient read letters place by place.

    Parameters
    ----------
    model : TeamModel
        The team's Petri net.
    aut : Automaton
        The mission's Büchi automaton, over regions of ``model``.
    options : LtlPetriOptions, optional
        The planner's options (default ones when None).

    Returns
    -------
    LtlPlan
        Its status says whether a plan was found; ``stats.proof`` why there is none.

    Raises
    ------
    InputError
        Hard collisions with robots sharing a cell, too many regions, or a region the model
        does not have.
    """
    options = options or LtlPetriOptions()
    _check_input(model, aut, options)
    if options.method == "stages" and any(count_proposition(p) for p in aut.propositions):
        raise InputError(
            "a mission with counts (count(...)) is planned by the composed MILP alone: the "
            "stage method reads letters place by place; use `method` 'auto' or 'composed'",
            field="method",
        )
    modes = _endings(options, aut)
    run = _Run(model, aut, options, modes[0])
    any_prep = run.first
    if all(run.prep(m).proof is not None for m in modes):
        return run.infeasible(f"no plan satisfies the mission: {any_prep.proof}", "structural")
    if any_prep.tl.counts:  # the stages and the quotient read letters place by place
        return _by_composed(run, modes)
    if options.method != "composed" and not run.hard:
        staged = _by_stages(run, modes)
        if staged is not None:
            return run.finish(staged)
        if options.method == "stages":
            return run.infeasible(
                "no stage plan along the automaton runs tried (the stage method is not "
                "complete: use method 'auto' or 'composed')",
                "none",
            )
    if options.method == "auto":
        decided = _by_quotient(run, any_prep)
        if decided is not None:
            return decided
    return _by_composed(run, modes)


def _by_stages(run: _Run, modes: list[bool]) -> LtlPlan | None:
    """(1) the stage MILPs, for each ending in turn."""
    options = run.options
    for lasso in modes:
        prep = run.prep(lasso)
        if prep.proof is not None:
            continue
        budget = options.stages
        if run.deadline is not None:
            left = max(run.deadline - time.perf_counter(), 1e-3)
            budget = replace(budget, time_limit_s=min(budget.time_limit_s, left))
        staged = plan_stages(
            run.model,
            prep,
            lasso=lasso,
            lam=options.lam,
            mu=options.mu,
            solver=options.solver,
            budget=budget,
            attempts=run.attempts,
            base=run.base,
        )
        if staged is not None:
            return staged
    return None


def _by_quotient(run: _Run, prep: Prepared) -> LtlPlan | None:
    """(2) the quotient decides feasibility: an infeasible plan (a proof) or, with soft
    collisions, a quotient plan realised in the full net; None when undecided."""
    found = _quotient_plan(run.model, prep, run.options, run.attempts, run.deadline)
    if isinstance(found, _NoQuotientRun):
        return run.infeasible(
            "no plan satisfies the mission: the product of the quotient net (cells of one "
            f"letter merged, {found.states} states) with the automaton has no accepting run",
            "quotient",
        )
    if isinstance(found, _QuotientPlan) and not run.hard:
        plan = _realised(run.model, prep, found.quotient, found.plan, run.options, run.base)
        return run.finish(plan)
    return None


def _by_composed(run: _Run, modes: list[bool]) -> LtlPlan:
    """(3) the composed MILP, for each ending in turn."""
    last = None
    for lasso in modes:
        prep = run.prep(lasso)
        if prep.proof is not None:
            continue
        result = plan_composed(
            run.model,
            prep,
            run.options,
            lasso,
            run.hard,
            run.attempts,
            run.deadline,
            run.base,
            run.t_start,
        )
        if result.status.has_plan or result.status == PlanStatus.LIMIT:
            return run.finish(result)
        last = result
    stats = replace(run.base, proof="horizon")
    msg = last.message if last is not None else "no plan"
    return run.finish(LtlPlan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats))


class _NoQuotientRun(NamedTuple):
    """The quotient's product has no accepting run: a proof of infeasibility."""

    states: int


class _QuotientPlan(NamedTuple):
    quotient: Quotient
    plan: LtlPlan


def _quotient_plan(
    model: TeamModel,
    prep: Prepared,
    options: LtlPetriOptions,
    attempts: list[Attempt],
    deadline: float | None,
) -> _NoQuotientRun | _QuotientPlan | None:
    """The product search on the quotient net; None when it hit a cap."""
    t0 = time.perf_counter()
    q = quotient(model, prep.tl)
    left = options.quotient_time_limit_s
    if deadline is not None:
        left = min(left, max(deadline - time.perf_counter(), 1e-3))
    res = plan_product(
        q.model,
        prep.aut,
        ProductOptions(
            max_states=options.quotient_max_states,
            max_memory_mb=options.quotient_max_memory_mb,
            time_limit_s=left,
            lasso=suffix_lasso(options.suffix),
        ),
    )
    attempts.append(
        Attempt(
            0,
            AttemptStatus.of(res.status),
            time.perf_counter() - t0,
            res.objective,
            AttemptKind.QUOTIENT,
        )
    )
    if res.status == PlanStatus.INFEASIBLE:
        size = product_stats(res).size
        return _NoQuotientRun((size.product_states or 0) if size is not None else 0)
    if res.status.has_plan:
        return _QuotientPlan(q, res)
    return None


def _realised(
    model: TeamModel,
    prep: Prepared,
    q: Quotient,
    qplan: LtlPlan,
    options: LtlPetriOptions,
    base: PetriStats,
) -> LtlPlan:
    if qplan.runs is None:
        raise InternalError("a quotient plan without runs")
    runs, cycle_runs = realise_quotient(model, q, qplan.runs, qplan.cycle_runs)
    word, cyc = check_plan(prep.aut, prep.tl, runs, cycle_runs)
    firings = firings_of_runs(model, runs)
    kw: dict[str, Any] = {}
    cycle = None
    total = firings.sum(axis=0)
    if cycle_runs is not None:
        kw, cycle = cycle_fields(model, cycle_runs)
        total = total + kw["cycle_firings"].sum(axis=0)
    distance = float(model.w @ firings.sum(axis=0))
    congestion = int((model.cell_post @ total).max(initial=0))
    objective = options.lam * float(model.w @ total) + options.mu * congestion
    k = runs.shape[1] - 1
    qsize = product_stats(qplan).size
    stats = replace(
        base,
        cycle=cycle,
        k=k,
        metrics=PlanMetrics(
            distance=distance, congestion=congestion, objective=objective, moves=int(firings.sum())
        ),
        quotient=QuotientSize(
            places=q.model.n_places,
            product_states=qsize.product_states if qsize is not None else None,
        ),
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
