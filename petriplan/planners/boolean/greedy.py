"""Constructive plans for conjunctions of literals, fast and congestion-aware.

The relaxation and the k-step MILPs of a large coloured net (a thousand cells, a dozen token
classes, robots' own tasks) can take minutes before HiGHS holds any solution, although the
mission is a conjunction of literals: ``R``, ``!R``, ``final(R)``, ``!final(R)``,
``count(final(R)) >= n`` over the net's rows (selectors ``R@r1``, ``R@ground`` and a task's
``#task:r1`` are rows too).  For those, :func:`greedy_walks` builds robot walks directly on the
net's place graph (a coloured net's places are (cell, class, memory) triples, so a walk of r1
through the layers of its task's memory *is* the task done):

1. **ends**: every ``final(R)`` needs one robot ending in R, a count ``n`` of them (distinct);
   robots are assigned to these slots by a minimum-cost assignment on shortest-path lengths;
2. **visits**: every ``R`` still to visit becomes a waypoint of the robot whose walk it
   lengthens least;
3. **negotiation** (with ``mu > 0``): the congestion of the seed's objective is the largest
   number of entries into one cell over the whole plan; the walks are re-routed one robot at a
   time with a price on the cells that others already fill to the target, which falls by one
   each time a round meets it (PathFinder's negotiated congestion, McMurchie & Ebeling 1995),
   until a round fails or the time budget is spent.  The walks with the best
   ``lam * distance + mu * congestion`` are kept.

Every other robot stays (or, starting in a region of a ``!final``, walks to the nearest cell
outside them).  The walks are returned only when they satisfy the mission (checked), as a
plan that :func:`petriplan.planners.boolean.plan_boolean` keeps as its incumbent: feasible, not
proven optimal.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from petriplan.errors import InternalError
from petriplan.petri.flows import runs_from_walks
from petriplan.petri.runs import firings_of_runs, markings_of_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.milp import markings_hold
from petriplan.planners.boolean.relax import Walks, detour_plan
from petriplan.spec.boolean import Count, Final, Formula, Visit
from petriplan.spec.clauses import ClauseForm

__all__ = ["Goals", "greedy_walks", "mission_goals"]

#: rounds of negotiation without meeting the target before it gives up
PATIENCE = 6


class Goals(NamedTuple):
    """What a conjunction of literals asks of the robots, by region row of the net."""

    #: rows some robot must visit
    visit: list[int]
    #: rows a robot must end in, one entry per robot (a count ``>= n`` gives n entries)
    slots: list[int]
    #: rows no robot may end in
    no_final: list[int]


def mission_goals(model: TeamModel, cf: ClauseForm) -> Goals | None:
    """The :class:`Goals` of ``cf`` when it is a conjunction of literals whose counts are
    ``>=`` counts of ends, else ``None`` (``!R`` is left to the forbidden places)."""
    if cf.n_aux or any(len(c) != 1 for c in cf.clauses):
        return None
    gidx = {g: i for i, g in enumerate(model.region_names)}
    visit: list[int] = []
    need: dict[int, int] = {}
    no_final: list[int] = []
    for (lit,) in cf.clauses:
        atom = cf.atoms[abs(lit) - 1]
        if isinstance(atom, Count):
            if lit < 0 or atom.op != ">=" or not isinstance(atom.atom, Final):
                return None
            g = gidx[atom.atom.region]
            need[g] = max(need.get(g, 0), int(atom.n))
        elif isinstance(atom, Final):
            if lit > 0:
                need[gidx[atom.region]] = max(need.get(gidx[atom.region], 0), 1)
            else:
                no_final.append(gidx[atom.region])
        elif isinstance(atom, Visit):
            if lit > 0:
                visit.append(gidx[atom.region])
        else:  # pragma: no cover - atoms are visits, finals and counts
            return None
    slots = [g for g in sorted(need) for _ in range(need[g])]
    return Goals(sorted(set(visit)), slots, sorted(set(no_final)))


@dataclass
class _Graph:
    """The place graph of the allowed places, with a price on entering each cell."""

    model: TeamModel
    allowed: np.ndarray
    end_ok: np.ndarray
    lam: float
    keep: np.ndarray = field(init=False)
    cell_of_dst: np.ndarray = field(init=False)
    base: np.ndarray = field(init=False)
    indptr: np.ndarray = field(init=False)
    graph: sp.csr_matrix = field(init=False)
    masks: dict[int, np.ndarray] = field(init=False, default_factory=dict)

    def __post_init__(self) -> None:
        m = self.model
        keep = np.flatnonzero(self.allowed[m.src] & self.allowed[m.dst])
        # in CSR order, so that a price only replaces the data of one fixed structure
        self.keep = keep[np.lexsort((m.dst[keep], m.src[keep]))]
        self.cell_of_dst = m.cell_of(m.dst[self.keep])
        self.base = np.maximum(self.lam * m.w[self.keep], 1e-9)
        P = m.n_places
        self.indptr = np.concatenate([[0], np.cumsum(np.bincount(m.src[self.keep], minlength=P))])
        self.graph = self.priced(np.zeros(m.cells))

    def priced(self, price: np.ndarray) -> sp.csr_matrix:
        """The graph whose move into a cell costs ``lam * w`` plus the cell's ``price``."""
        m, P = self.model, self.model.n_places
        data = self.base + price[self.cell_of_dst]
        return sp.csr_matrix((data, m.dst[self.keep], self.indptr), shape=(P, P))

    def region(self, row: int) -> np.ndarray:
        """(P,) bool: the places of the net's region ``row`` (computed once)."""
        if row not in self.masks:
            self.masks[row] = np.asarray(self.model.V[row].todense()).ravel() > 0
        return self.masks[row]

    def leg(self, graph: sp.csr_matrix, source: int, targets: np.ndarray) -> list[int] | None:
        """The cheapest walk from ``source`` to one of ``targets`` (places), or ``None``."""
        if (targets == source).any():
            return [source]
        dist, pred = dijkstra(graph, indices=source, return_predecessors=True)
        reach = targets[np.isfinite(dist[targets])]
        if not len(reach):
            return None
        out = [int(reach[np.argmin(dist[reach])])]
        while out[-1] != source:
            out.append(int(pred[out[-1]]))
            if out[-1] < 0:  # pragma: no cover - dijkstra's tree reaches its own targets
                raise InternalError("a broken shortest-path tree")
        return out[::-1]


@dataclass
class _Robot:
    """One robot's errand: its start, the rows it visits in order and the row it ends in."""

    start: int
    waypoints: list[int]
    end: int | None  # a slot's row; None: end anywhere allowed (stay when it may)


def _targets(g: _Graph, row: int | None, final: bool) -> np.ndarray:
    """The places of region ``row`` (every allowed end place when ``row`` is None)."""
    if row is None:
        return np.flatnonzero(g.end_ok)
    return np.flatnonzero(g.region(row) & (g.end_ok if final else g.allowed))


def _walk(g: _Graph, graph: sp.csr_matrix, robot: _Robot) -> list[int] | None:
    """The robot's walk through its waypoints to its end, leg by leg on ``graph``."""
    walk = [robot.start]
    for row in robot.waypoints:
        leg = g.leg(graph, walk[-1], _targets(g, row, final=False))
        if leg is None:
            return None
        walk += leg[1:]
    if robot.end is None and not robot.waypoints and g.end_ok[robot.start]:
        return walk  # nothing to do: it stays
    leg = g.leg(graph, walk[-1], _targets(g, robot.end, final=True))
    if leg is None:
        return None
    return walk + leg[1:]


def _assign(g: _Graph, starts: Sequence[int], goals: Goals) -> list[_Robot] | None:
    """Robots assigned to the slots (minimum total shortest-path length), then every visit a
    waypoint of the robot it lengthens least."""
    from scipy.optimize import linear_sum_assignment  # scipy.optimize is slow to import

    n = len(starts)
    if len(goals.slots) > n:
        return None
    dist = dijkstra(g.graph, indices=list(starts))
    robots = [_Robot(int(s), [], None) for s in starts]
    if goals.slots:
        cost = np.full((n, len(goals.slots)), np.inf)
        for j, row in enumerate(goals.slots):
            cells = _targets(g, row, final=True)
            if len(cells):
                cost[:, j] = dist[:, cells].min(axis=1)
        finite = np.isfinite(cost)
        big = 1e6 * (1.0 + float(np.max(np.where(finite, cost, 0.0))))
        rows, cols = linear_sum_assignment(np.where(finite, cost, big))
        if len(rows) < len(goals.slots) or not finite[rows, cols].all():
            return None
        for r, j in zip(rows, cols, strict=True):
            robots[r].end = goals.slots[j]
    for row in goals.visit:
        cells = _targets(g, row, final=False)
        if not len(cells):
            return None
        from_row = dijkstra(g.graph, indices=cells, min_only=True)
        # what the visit adds to a robot's walk: start -> row -> its end, less start -> end
        extra = np.full(n, np.inf)
        for r, robot in enumerate(robots):
            there = float(dist[r, cells].min())
            if robot.end is None:
                extra[r] = there
                continue
            ends = _targets(g, robot.end, final=True)
            extra[r] = there + float(from_row[ends].min()) - float(dist[r, ends].min())
        r = int(np.argmin(extra))
        if not np.isfinite(extra[r]):
            return None
        robots[r].waypoints.append(row)
    return robots


class _Walked(NamedTuple):
    walks: list[list[int]]
    entries: np.ndarray  # (cells,) entries into every cell
    distance: float

    def cost(self, lam: float, mu: float) -> float:
        """``lam * distance + mu * congestion``, as the planner's MILPs count them."""
        return lam * self.distance + mu * int(self.entries.max(initial=0))


def _entries(g: _Graph, walk: Sequence[int]) -> np.ndarray:
    return np.bincount(
        g.model.cell_of(np.asarray(walk[1:], dtype=np.int64)), minlength=g.model.cells
    )


def _length(g: _Graph, walk: Sequence[int]) -> float:
    m, w = g.model, np.asarray(walk, dtype=np.int64)
    if len(w) < 2:
        return 0.0  # a robot that stays
    moves = np.asarray(m.adjacency[w[:-1], w[1:]]).ravel().astype(np.int64) - 1
    return float(m.w[moves].sum())


def _all_walks(g: _Graph, robots: Sequence[_Robot]) -> _Walked | None:
    walks = []
    for robot in robots:
        w = _walk(g, g.graph, robot)
        if w is None:
            return None
        walks.append(w)
    entries = sum((_entries(g, w) for w in walks), np.zeros(g.model.cells, dtype=np.int64))
    return _Walked(walks, entries, sum(_length(g, w) for w in walks))


def _negotiate(
    g: _Graph, robots: Sequence[_Robot], first: _Walked, mu: float, deadline: float
) -> _Walked:
    """Re-route robot by robot with a price on the cells others fill to the target; the
    target falls by one each time a round meets it (see the module)."""
    best, cur = first, first
    target = int(first.entries.max(initial=0)) - 1
    history = np.zeros(g.model.cells)
    present, failed = 0.5, 0
    moving = [r for r, w in enumerate(first.walks) if len(w) > 1]
    while target >= 1 and failed < PATIENCE and time.perf_counter() < deadline:
        walks, entries = list(cur.walks), cur.entries.copy()
        for r in moving:
            entries -= _entries(g, walks[r])
            over = np.maximum(entries + 1 - target, 0)
            price = mu * (present * over + history)
            w = _walk(g, g.priced(price), robots[r])
            if w is None:  # pragma: no cover - a priced graph has the same moves
                raise InternalError("a robot's walk vanished under prices")
            walks[r] = w
            entries += _entries(g, w)
        cur = _Walked(walks, entries, sum(_length(g, w) for w in walks))
        peak = int(entries.max(initial=0))
        if cur.cost(g.lam, mu) < best.cost(g.lam, mu):
            best = cur
        if peak <= target:
            target, failed, present = peak - 1, 0, 0.5
            history[:] = 0.0
        else:
            failed += 1
            present *= 2.0
            history += entries > target
    return best


def greedy_walks(
    model: TeamModel,
    spec: Formula,
    cf: ClauseForm,
    forbidden: np.ndarray | None,
    k_fixed: int | None = None,
    *,
    lam: float = 1.0,
    mu: float = 0.0,
    budget_s: float = 1.0,
) -> Walks | None:
    """Robot walks that satisfy ``spec`` (see the module), or ``None`` when ``spec`` is not a
    conjunction of literals or the construction fails.

    Parameters
    ----------
    model : TeamModel
        The team net (plain or coloured).
    spec, cf : Formula, ClauseForm
        The mission on the net's rows and its clause form.
    forbidden : int array, optional
        Places no robot may enter.
    k_fixed : int, optional
        The walks must fit this many steps.
    lam, mu : float
        The objective's weights; ``mu > 0`` negotiates the congestion.
    budget_s : float
        Time for the negotiation.
    """
    goals = mission_goals(model, cf)
    if goals is None:
        return None
    deadline = time.perf_counter() + budget_s
    allowed = np.ones(model.n_places, dtype=bool)
    if forbidden is not None:
        allowed[np.asarray(forbidden, dtype=np.int64)] = False
    starts = [int(p) for p in model.robot_places]
    if not all(allowed[p] for p in starts):
        return None
    g = _Graph(model, allowed, allowed.copy(), lam)
    for row in goals.no_final:
        g.end_ok &= ~g.region(row)
    robots = _assign(g, starts, goals)
    if robots is None:
        return None
    walked = _all_walks(g, robots)
    if walked is None:
        return None
    if mu > 0:
        walked = _negotiate(g, robots, walked, mu, deadline)
    return _checked(model, spec, walked.walks, forbidden, k_fixed, goals.visit)


def _checked(
    model: TeamModel,
    spec: Formula,
    walks: list[list[int]],
    forbidden: np.ndarray | None,
    k_fixed: int | None,
    visit: Sequence[int],
) -> Walks | None:
    """The walks as a plan when they fit ``k_fixed`` and satisfy ``spec`` (visits they miss
    get detours first)."""
    if k_fixed is not None and max(len(w) - 1 for w in walks) > k_fixed:
        return None
    runs = runs_from_walks(walks, k_fixed)
    markings = markings_of_runs(runs, model.n_places)
    holds, seen = markings_hold(model, spec, markings)
    if holds:
        return Walks(runs, markings, firings_of_runs(model, runs))
    missing = [g for g in visit if model.region_names[g] not in seen]
    return detour_plan(model, spec, walks, missing, forbidden, k_fixed)
