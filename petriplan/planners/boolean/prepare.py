"""What the soft and the hard Boolean planners do before their first solve.

:func:`prepare_mission` checks the mission's regions (and, for hard collisions, that no two
robots share a start cell), puts the mission in clause form, recognises a contradiction and the
missions that are infeasible for structural reasons (:func:`horizon_bounds`), and starts the
clock: a :class:`PreparedMission`, or an :class:`InfeasibleMission` that needs no solve.
:class:`SearchEnd` says how either planner's search (horizons, stages) ended.

:func:`horizon_bounds` also gives the bounds of the horizon search
(:mod:`petriplan.planners.boolean.planner` states why ``K*`` suffices) and the cells the mission
forbids visiting.
"""

from __future__ import annotations

import dataclasses
import enum
import time
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components, shortest_path

from petriplan.errors import InputError
from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.milp import atom_region
from petriplan.planners.boolean.stats import MissionSize
from petriplan.planners.result import NetSize
from petriplan.spec.boolean import (
    Const,
    Count,
    Final,
    Formula,
    Visit,
    format_formula,
    regions_used,
)
from petriplan.spec.clauses import ClauseForm, simplify, to_clauses

__all__ = [
    "HorizonBounds",
    "InfeasibleMission",
    "PreparedMission",
    "SearchEnd",
    "horizon_bounds",
    "prepare_mission",
]


class HorizonBounds(NamedTuple):
    """The bounds of the horizon search and the cells a mission forbids.

    Attributes
    ----------
    k_lower : int
        The largest hop distance from the team to a region the mission requires.
    k_star : int
        A horizon that provably suffices: ``(|R_phi| + 1) (c - 1)``.
    forbidden : int array
        The cells of regions whose visit the mission forbids by a unit clause.
    reasons : list of str
        Why the mission is infeasible for structural reasons (empty when it is not).
    """

    k_lower: int
    k_star: int
    forbidden: np.ndarray
    reasons: list[str]


def _unit_literals(cf: ClauseForm) -> tuple[list[Formula], list[Formula]]:
    """Atoms forced true and forced false by unit clauses."""
    pos: list[Formula] = []
    neg: list[Formula] = []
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


def _unreachable(a: Formula, region: np.ndarray, cells: np.ndarray, forbidden: np.ndarray) -> str:
    """Why no robot can reach the region of the required atom ``a``."""
    kind = "end in" if isinstance(a, Final) else "visit"
    if not region.any():
        why = "it has no free cell (it lies inside obstacles)"
    elif not len(cells):
        why = "the mission forbids visiting every cell of it"
    else:
        why = "no robot can reach it without entering a forbidden region"
        if not forbidden.any():
            why = "no robot can reach it (it is in another part of the free space)"
    return f"the mission requires a robot to {kind} {atom_region(a)}, but {why}"


def horizon_bounds(model: TeamModel, cf: ClauseForm) -> HorizonBounds:
    """The bounds of the horizon search, the forbidden cells and the structural reasons.

    Parameters
    ----------
    model : TeamModel
        The team net.
    cf : ClauseForm
        The mission in clause form.

    Returns
    -------
    HorizonBounds
        ``(k_lower, k_star, forbidden_places, reasons)``: ``forbidden_places`` are cells of
        regions whose visit the formula forbids by a unit clause; ``reasons`` explain a mission
        that is infeasible for structural reasons (then non-empty).
    """
    pos, neg = _unit_literals(cf)
    # counts bound nothing here (the MILP reads them); visits and ends do
    pos = [a for a in pos if not isinstance(a, Count)]
    neg = [a for a in neg if not isinstance(a, Count)]
    gidx = {g: i for i, g in enumerate(model.region_names)}
    V = model.V.toarray().astype(bool)
    forbidden = np.zeros(model.n_places, dtype=bool)
    for a in neg:
        if isinstance(a, Visit):
            forbidden |= V[gidx[a.region]]
    reasons: list[str] = []
    for a in pos:
        if a in neg:
            reasons.append(f"the mission both requires and forbids visiting {atom_region(a)}")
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
            region = V[gidx[atom_region(a)]]
            cells = np.flatnonzero(region & allowed)
            d = best[cells].min() if len(cells) else np.inf
            if not np.isfinite(d):
                reasons.append(_unreachable(a, region, cells, forbidden))
            else:
                k_lower = max(k_lower, int(d))
        _, comp = connected_components(graph, directed=False)
        sizes = np.bincount(comp[allowed])
        c = int(max(sizes[np.unique(comp[starts])]))
    else:
        c = 1
    n_regions = len({atom_region(a) for a in cf.atoms})
    k_star = max(1, (n_regions + 1) * (c - 1))
    return HorizonBounds(k_lower, k_star, np.flatnonzero(forbidden), reasons)


@dataclass(frozen=True, eq=False)
class PreparedMission:
    """A Boolean mission ready for the first solve.

    Attributes
    ----------
    spec : Formula
        The mission.
    spec_text : str
        The mission as the messages quote it.
    clauses : ClauseForm
        Its clause form.
    bounds : HorizonBounds
        The horizon bounds and the forbidden cells (no structural reasons).
    net : NetSize
        The model's size (every plan's statistics start with it and ``size``).
    size : MissionSize
        The mission's clause form.
    t_start : float
        ``time.perf_counter()`` when the planner started.
    deadline : float, optional
        When the planner's time limit runs out (a ``time.perf_counter()`` value).
    """

    spec: Formula
    spec_text: str
    clauses: ClauseForm
    bounds: HorizonBounds
    net: NetSize
    size: MissionSize
    t_start: float
    deadline: float | None

    def left(self) -> float | None:
        """Seconds until the deadline (``None`` without a time limit)."""
        return None if self.deadline is None else self.deadline - time.perf_counter()

    def out_of_time(self) -> bool:
        """Whether the deadline has passed."""
        return self.deadline is not None and time.perf_counter() >= self.deadline


class SearchEnd(enum.Enum):
    """How a planner's search over horizons (or numbers of stages) ended."""

    FOUND = "found"  # a plan: the best solution found
    SIZE_CAPPED = "size-capped"  # the next MILP would exceed `max_variables`
    INFEASIBLE = "infeasible"  # the last MILP tried is infeasible
    STOPPED = "stopped"  # a limit (or a solver error) before any plan
    NO_TIME = "no-time"  # the time limit ran out before the first MILP


@dataclass(frozen=True)
class InfeasibleMission:
    """A mission that no plan satisfies, known before any solve: ``message`` says why; ``net``
    and ``size`` are the model's and the mission's sizes."""

    message: str
    net: NetSize
    size: MissionSize


def _check_shared_starts(model: TeamModel) -> None:
    per_cell = model.cell_map @ model.m0
    if (per_cell > 1).any():
        p = int(np.flatnonzero(per_cell > 1)[0])
        who = np.flatnonzero(model.cell_of(model.robot_places) == p)
        raise InputError(
            f"robots {who[0]} and {who[1]} start in the same cell {p}: hard collision avoidance "
            "needs one robot a cell: use smaller cells, e.g. `decomposition` rectangular or "
            "grid with a small `cell_size`",
            field="robots",
        )


def prepare_mission(
    model: TeamModel, spec: Formula, time_limit_s: float | None, *, hard: bool = False
) -> PreparedMission | InfeasibleMission:
    """The steps both Boolean planners take before their first solve.

    Parameters
    ----------
    model : TeamModel
        The team net.
    spec : Formula
        The mission.
    time_limit_s : float, optional
        The planner's time limit, counted from this call.
    hard : bool
        For hard collision avoidance: robots must start in distinct cells, and the statistics
        say ``collisions: hard`` (instead of the clause form's auxiliaries).

    Returns
    -------
    PreparedMission or InfeasibleMission
        The mission ready to solve, or why it is infeasible (a contradiction, or a structural
        reason of :func:`horizon_bounds`).

    Raises
    ------
    InputError
        When the mission names unknown regions, or (``hard``) two robots start in one cell.
    """
    t_start = time.perf_counter()
    spec_text = format_formula(spec)
    unknown = regions_used(spec) - set(model.region_names)
    if unknown:
        raise InputError(f"unknown region(s) in the mission: {', '.join(sorted(unknown))}")
    if hard:
        _check_shared_starts(model)
    cf = to_clauses(spec)
    net = NetSize(model.n_places, model.n_transitions, model.n_robots, model.n_regions)
    if model.coloured:
        net = dataclasses.replace(net, cells=model.cells, token_classes=model.class_names)
    if hard:
        size = MissionSize(len(cf.clauses), collisions="hard")
    else:
        size = MissionSize(len(cf.clauses), auxiliary_variables=cf.n_aux, cnf=cf.is_cnf)
    simple = simplify(spec)
    if (isinstance(simple, Const) and not simple.value) or cf.trivially_false:
        return InfeasibleMission("the mission is a contradiction (always false)", net, size)
    bounds = horizon_bounds(model, cf)
    if bounds.reasons:
        return InfeasibleMission("; ".join(bounds.reasons), net, size)
    deadline = None if time_limit_s is None else t_start + time_limit_s
    return PreparedMission(spec, spec_text, cf, bounds, net, size, t_start, deadline)
