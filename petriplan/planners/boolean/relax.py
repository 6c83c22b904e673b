"""The horizon-free relaxation of Boolean planning and its realisation as robot walks.

``build_boolean_milp(model, cf, 1, aggregate=True)`` (:mod:`petriplan.planners.boolean.milp`)
is a relaxation valid for *every* horizon: sigma is the total firing count of a whole plan.
Its optimum is a lower bound on the cost of any plan, and its infeasibility proves the mission
infeasible at every horizon.  Often its optimal sigma already is a plan:
:func:`walk_plan` decomposes it into one walk per robot, dropping firings on cycles that no
robot reaches (they only cost).  When the dropped cycles faked the visit of some region,
:func:`with_reachability` adds flow rows that tie the visit to fired transitions reachable
from the robots' starts, and :func:`solve_relaxation` solves again, until the walks carry
the mission or no new region is faked.  Walks found this way meet the lower bound, so
:func:`petriplan.planners.boolean.plan_boolean` returns them as optimal for every horizon.
"""

from __future__ import annotations

import time
from collections.abc import Collection, Sequence
from dataclasses import replace
from typing import NamedTuple

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from petriplan.errors import InternalError
from petriplan.petri.flows import robot_walks, runs_from_walks
from petriplan.petri.runs import firings_of_runs, markings_of_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.milp import BooleanLayout, markings_hold
from petriplan.solve import MilpProblem, MilpResult, MilpStatus, SolveOptions, solve
from petriplan.spec.boolean import Formula

__all__ = [
    "Walks",
    "WalkAttempt",
    "detour_plan",
    "solve_relaxation",
    "walk_plan",
    "with_reachability",
]


class Walks(NamedTuple):
    """Robot walks as a plan: (N, k+1) cells, (k+1, P) markings, (k, T) firing counts."""

    runs: np.ndarray
    markings: np.ndarray
    firings: np.ndarray


class WalkAttempt(NamedTuple):
    """The walks of a relaxation's firing counts and the regions whose visit they miss."""

    plan: Walks
    #: regions whose visit only the dropped firings made (``[-1]``: none identified)
    faked: list[int]
    #: every robot's cells, one walk a robot
    walks: list[list[int]]


def walk_plan(
    model: TeamModel, spec: Formula, sigma: np.ndarray, k_fixed: int | None
) -> WalkAttempt | None:
    """Robot walks that make every firing of ``sigma`` some robot can make (firings on empty
    cycles are dropped: they only cost); ``faked`` are the regions whose visit the dropped
    firings were needed for (the mission fails without them).  ``None`` when the walks do not
    fit in ``k_fixed`` steps."""
    walks, empty = robot_walks(model, sigma)
    longest = max(len(w) - 1 for w in walks)
    if k_fixed is not None and longest > k_fixed:
        return None
    runs = runs_from_walks(walks, k_fixed)
    markings = markings_of_runs(runs, model.n_places)
    firings = firings_of_runs(model, runs)
    holds, visited = markings_hold(model, spec, markings)
    faked: list[int] = []
    if not holds:
        V = model.V.toarray().astype(bool)
        names = model.region_names
        touched = np.zeros(model.n_places, dtype=bool)
        for comp in empty:
            touched[comp] = True
        faked = [
            g for g in range(model.n_regions) if names[g] not in visited and (V[g] & touched).any()
        ]
        if not faked:  # pragma: no cover - the relaxation's x agree with its real visits
            faked = [-1]
    return WalkAttempt(Walks(runs, markings, firings), faked, walks)


def detour_plan(
    model: TeamModel,
    spec: Formula,
    walks: Sequence[Sequence[int]],
    faked: Sequence[int],
    forbidden: np.ndarray | None,
    k_fixed: int | None,
) -> Walks | None:
    """Walks repaired with detours: for every region of ``faked`` (whose visit only dropped
    cycles made), the robot whose walk passes nearest to one of its cells (through cells the
    mission does not forbid) goes there and comes back, so that no end changes.  Returns
    ``(runs, markings, firings)`` when the mission then holds, else ``None``.  A plan, not an
    optimal one: plan_boolean keeps it as its incumbent."""
    if not faked or min(faked) < 0:
        return None
    allowed = np.ones(model.n_places, dtype=bool)
    if forbidden is not None:
        allowed[np.asarray(forbidden, dtype=np.int64)] = False  # the forbidden places' indices
    keep = allowed[model.src] & allowed[model.dst]
    graph = sp.csr_matrix(
        (np.maximum(model.w[keep], 1e-12), (model.src[keep], model.dst[keep])),
        shape=(model.n_places, model.n_places),
    )
    V = model.V.toarray().astype(bool)
    paths = [list(w) for w in walks]
    for g in faked:
        targets = np.flatnonzero(V[g] & allowed)
        if len(targets) == 0:
            return None
        # the net has both directions of every move: a path target -> c read backwards is c ->
        # target
        dist, pred = dijkstra(graph, indices=targets, min_only=True, return_predecessors=True)[:2]
        best = min(
            ((dist[c], r, t) for r, w in enumerate(paths) for t, c in enumerate(w)),
            default=(np.inf, -1, -1),
        )
        if not np.isfinite(best[0]):
            return None
        _, r, t = best
        go = [paths[r][t]]
        while pred[go[-1]] >= 0:
            go.append(int(pred[go[-1]]))
        paths[r] = paths[r][:t] + go + go[-2::-1] + paths[r][t + 1 :]
    longest = max(len(w) - 1 for w in paths)
    if k_fixed is not None and longest > k_fixed:
        return None
    runs = runs_from_walks(paths, k_fixed)
    markings = markings_of_runs(runs, model.n_places)
    if not markings_hold(model, spec, markings)[0]:
        return None
    return Walks(runs, markings, firings_of_runs(model, runs))


def with_reachability(
    model: TeamModel, problem: MilpProblem, layout: BooleanLayout, regions_wanted: Collection[int]
) -> MilpProblem:
    """Add to the horizon-free relaxation, for every region g of ``regions_wanted`` (where no
    robot starts), a unit of flow ``f^g`` from the robots' start places to the
    cells of g along fired transitions only (``f^g_t <= sigma_t``), with at least ``x_g`` of it
    arriving.  A visit then needs fired transitions that connect a start to g, so cycles that
    no robot reaches cannot fake it; every plan satisfies these rows (the robot that visits g
    walks such a path)."""
    V = model.V.toarray().astype(bool)
    regions = [g for g in sorted(regions_wanted) if not (V[g] & (model.m0 > 0)).any()]
    if not regions:
        return problem
    P, T = model.n_places, model.n_transitions
    starts = np.flatnonzero(model.m0 > 0)
    n0 = problem.n_vars
    blocks_r, blocks_c, blocks_v = [], [], []
    row_lo, row_hi = [], []
    col_count = 0
    n_rows = problem.n_rows
    extra_rows = 0
    for g in regions:
        cells = np.flatnonzero(V[g])
        f0 = n0 + col_count  # f^g_t
        s0 = f0 + T  # supply at start places
        d0 = s0 + len(starts)  # demand at the cells of g
        col_count += T + len(starts) + len(cells)
        # conservation at every place: in - out + supply - demand = 0
        r = n_rows + extra_rows
        blocks_r += [r + model.dst, r + model.src]
        blocks_c += [f0 + np.arange(T), f0 + np.arange(T)]
        blocks_v += [np.ones(T), -np.ones(T)]
        blocks_r += [r + starts, r + cells]
        blocks_c += [s0 + np.arange(len(starts)), d0 + np.arange(len(cells))]
        blocks_v += [np.ones(len(starts)), -np.ones(len(cells))]
        row_lo.append(np.zeros(P))
        row_hi.append(np.zeros(P))
        extra_rows += P
        # capacity: f^g_t - sigma_t <= 0
        r = n_rows + extra_rows
        blocks_r += [r + np.arange(T), r + np.arange(T)]
        blocks_c += [f0 + np.arange(T), layout.sigma + np.arange(T)]
        blocks_v += [np.ones(T), -np.ones(T)]
        row_lo.append(np.full(T, -np.inf))
        row_hi.append(np.zeros(T))
        extra_rows += T
        # arrival: sum demand - x_g >= 0
        r = n_rows + extra_rows
        blocks_r += [np.full(len(cells), r), np.array([r])]
        blocks_c += [d0 + np.arange(len(cells)), np.array([layout.x_traj + g])]
        blocks_v += [np.ones(len(cells)), -np.ones(1)]
        row_lo.append(np.zeros(1))
        row_hi.append(np.full(1, np.inf))
        extra_rows += 1
    n = n0 + col_count
    extra = sp.csr_matrix(
        (np.concatenate(blocks_v), (np.concatenate(blocks_r) - n_rows, np.concatenate(blocks_c))),
        shape=(extra_rows, n),
    )
    A = sp.vstack([sp.hstack([problem.A, sp.csr_matrix((n_rows, col_count))]), extra], format="csr")
    return MilpProblem(
        np.concatenate([problem.c, np.zeros(col_count)]),
        A,
        np.concatenate([problem.row_lower, *row_lo]),
        np.concatenate([problem.row_upper, *row_hi]),
        np.concatenate([problem.col_lower, np.zeros(col_count)]),
        np.concatenate([problem.col_upper, np.ones(col_count)]),
        np.concatenate([problem.integrality, np.zeros(col_count, dtype=bool)]),
        {**problem.blocks, "reach": (n0, n)},
    )


def solve_relaxation(
    model: TeamModel,
    spec: Formula,
    problem: MilpProblem,
    layout: BooleanLayout,
    opts: SolveOptions,
    realise: bool,
    k_fixed: int | None,
    forbidden: np.ndarray | None,
) -> tuple[MilpResult, MilpProblem, Walks | None]:
    """Solve the horizon-free relaxation and, with ``realise``, try to turn its optimum into
    robot walks.  Firings on cycles that no robot reaches only cost and are dropped; when the
    mission then fails, those cycles faked the visit of some regions, and the relaxation is
    solved again with reachability flows for them (:func:`with_reachability`), until the walks
    carry the mission or no new region is faked.  Returns ``(result, problem, plan or None)``."""
    t0 = time.perf_counter()
    budget = opts.time_limit_s
    base = problem
    res = solve(problem, opts)
    plan: Walks | None = None
    flows: set[int] = set()
    repair = None  # the last walks whose visits dropped cycles faked, to repair with detours
    # an optimal relaxation realised is a plan optimal for every horizon; a feasible one (a limit
    # stopped HiGHS) realised is still a plan, kept by plan_boolean as its incumbent
    while realise and res.status in (MilpStatus.OPTIMAL, MilpStatus.FEASIBLE):
        if res.x is None:
            raise InternalError("the solver reports a solution but returned no point")
        sig = res.x[layout.sigma : layout.x_traj]
        s = np.rint(sig)
        if np.abs(sig - s).max(initial=0.0) > 1e-7:
            break
        attempt = walk_plan(model, spec, s.astype(np.int64), k_fixed)
        if attempt is None:
            break
        if not attempt.faked:
            plan = attempt.plan
            repair = None
            break
        repair = attempt
        new = {g for g in attempt.faked if g >= 0} - flows
        if not new:
            break
        flows |= new
        problem = with_reachability(model, base, layout, flows)
        left = None if budget is None else budget - (time.perf_counter() - t0)
        if left is not None and left <= 0:
            break
        res = solve(problem, replace(opts, time_limit_s=left))
    if plan is None and repair is not None:
        plan = detour_plan(model, spec, repair.walks, repair.faked, forbidden, k_fixed)
        if plan is not None and res.status == MilpStatus.OPTIMAL:
            res = replace(res, status=MilpStatus.FEASIBLE)  # a plan, no longer the optimum
    res = replace(res, solve_seconds=time.perf_counter() - t0)
    return res, problem, plan
