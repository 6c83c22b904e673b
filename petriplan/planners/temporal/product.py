"""The classical baseline: the team's transition system times the Büchi automaton, searched with
scipy.sparse graph algorithms (RMTool's ``rmt_path_planning_ltl_trsys``, LOMAP, P_MAS_TG).

1. **Robot transition systems** are the cells of the decomposition and their adjacency (the
   places and transitions of the team net); a robot stays or moves to an adjacent cell.
2. **The team product** is their synchronous product: a team state gives every robot a cell, a
   team move moves every robot at once, with at most one robot changing its letter (see
   :mod:`petriplan.planners.temporal.common`).  Identical robots are interchangeable: the
   observation, the cost and the moves of a team state do not change when robots are
   permuted, so with ``symmetric=True`` (default) team states are *multisets* of cells
   (sorted tuples).  This reduction is sound and complete for identical robots, which is every
   team petriplan plans for; ``symmetric=False`` builds the labelled product for comparison.
   A team state's letter holds a count ``count(Y)>=n`` when at least n of its robots are in Y
   (:meth:`~petriplan.planners.temporal.common.TeamLetters.team`).
   With ``collisions="avoid"``, team states hold distinct cells and a robot may only enter a
   cell that was empty at the step's start (the Petri net's ``m_{i-1} + Post sigma_i <= 1``).
3. **The product with the automaton** pairs a team state with an automaton state; a team move
   reads its word letters (the crossing letter, then the arrival letter, each skipped when it
   repeats the previous one), so the product's runs are exactly the words of plans.
4. **The cheapest accepting run** (Dijkstra from the initial product states,
   ``scipy.sparse.csgraph``): a *stay* target is a product state (q, s) from which the
   automaton accepts q's letter repeated forever (the robots stop there); for a formula that is
   not co-safe, also every accepting product state on a cycle that reads at least one letter,
   at the cost of its prefix plus its cheapest such cycle (searched in its strongly connected
   component, cheapest prefixes first).  The search is exact: its answer is the cheapest plan
   of all (total distance, prefix plus one period of the cycle), and "infeasible" is a proof.

The product grows exponentially with the team.  ``max_states`` (product states),
``max_memory_mb`` (estimated bytes of the arrays the search holds) and ``time_limit_s`` stop it
with :attr:`PlanStatus.LIMIT` and a message saying which cap was hit.
"""

from __future__ import annotations

import itertools
import math
import os
import time
from dataclasses import dataclass, replace
from typing import Any, Literal, NamedTuple, get_args

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components, dijkstra

from petriplan.errors import InputError, InternalError
from petriplan.petri.runs import firings_of_runs, markings_of_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.result import NetSize, PlanMetrics, PlanStatus
from petriplan.planners.temporal.common import (
    LtlPlan,
    TeamLetters,
    check_plan,
    cycle_fields,
    team_letters,
)
from petriplan.planners.temporal.stats import (
    AutomatonSize,
    ProductSize,
    ProductStats,
    ProductTimes,
)
from petriplan.spec.automata import Automaton, stay_states, step

__all__ = [
    "ProductOptions",
    "plan_product",
    "METHOD",
    "ProductCollisions",
    "PRODUCT_COLLISIONS",
    "TeamSystem",
    "TeamSystemCap",
    "team_system",
    "team_move",
]

METHOD = "product-baseline"
#: "ignore": robots may share cells; "avoid": at most one robot per cell, no swaps
ProductCollisions = Literal["ignore", "avoid"]
PRODUCT_COLLISIONS: tuple[ProductCollisions, ...] = get_args(ProductCollisions)
#: successors generated per chunk (bounds the temporary arrays)
CHUNK_ROWS = 500_000


@dataclass(frozen=True)
class ProductOptions:
    """Options of :func:`plan_product`.

    Parameters
    ----------
    max_states : int
        Cap on product states (team states x automaton states).
    max_memory_mb : float
        Cap on the estimated memory of the search's arrays.
    time_limit_s : float, optional
        Cap on the wall-clock time of the whole baseline (None: no cap).
    symmetric : bool
        Identical robots: team states are multisets of cells (sound; see the module
        docstring).
    collisions : {"ignore", "avoid"}
        Ignore: robots may share cells; avoid: at most one robot per cell, no swaps.
    lasso : bool, optional
        Also search suffix cycles (None: only for automata that are not co-safe).

    Raises
    ------
    InputError
        For a cap that is not positive or an unknown choice.
    """

    max_states: int = 5_000_000
    max_memory_mb: float = 2048.0
    time_limit_s: float | None = 300.0
    symmetric: bool = True
    collisions: ProductCollisions = "ignore"
    lasso: bool | None = None

    def __post_init__(self) -> None:
        if self.collisions not in PRODUCT_COLLISIONS:
            raise InputError(
                f"unknown collision mode '{self.collisions}' (choose ignore or avoid)",
                field="collisions",
            )
        if not self.max_states >= 1:
            raise InputError("`max_states` must be at least 1", field="max_states")
        if not self.max_memory_mb > 0:
            raise InputError("`max_memory_mb` must be positive", field="max_memory_mb")
        if self.time_limit_s is not None and not self.time_limit_s > 0:
            raise InputError("the time limit must be positive", field="time_limit")
        if not isinstance(self.symmetric, bool):
            raise InputError(f"`symmetric` must be true or false, not {self.symmetric!r}")
        if self.lasso is not None and not isinstance(self.lasso, bool):
            raise InputError(
                f"`lasso` must be None, true or false, not {self.lasso!r}", field="lasso"
            )


class _Cap(Exception):
    """A cap stopped the search: ``what`` says which, ``size`` what was built by then."""

    def __init__(self, what: str, size: ProductSize | None = None):
        super().__init__(what)
        self.what = what
        self.size = size


def _rss_bytes() -> int:
    """The process's resident memory now (Linux), else its peak so far."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):  # pragma: no cover - not Linux
        import resource

        return int(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss) * 1024


class _Budget:
    """Time, state and memory caps.  Memory is the larger of the estimated bytes of the arrays
    the search keeps and the growth of the process's resident memory since it started, plus
    the estimate of what is about to be allocated."""

    def __init__(self, options: ProductOptions, n_aut: int):
        self.t0 = time.perf_counter()
        self.opts = options
        self.n_aut = n_aut
        self.held: float = 0  # bytes of arrays kept
        self.peak: float = 0
        self.rss0 = _rss_bytes()

    def time(self) -> None:
        lim = self.opts.time_limit_s
        if lim is not None and time.perf_counter() - self.t0 > lim:
            raise _Cap(f"the time limit of {lim:g} s")

    def memory(self, extra_bytes: float) -> None:
        used = max(self.held, _rss_bytes() - self.rss0)
        self.peak = max(self.peak, used + extra_bytes)
        if used + extra_bytes > self.opts.max_memory_mb * 2**20:
            raise _Cap(f"the memory cap of {self.opts.max_memory_mb:g} MB")

    def keep(self, nbytes: float) -> None:
        self.held += nbytes
        self.peak = max(self.peak, self.held)

    def states(self, n_team: int) -> None:
        if n_team * self.n_aut > self.opts.max_states:
            raise _Cap(
                f"the cap of {self.opts.max_states} product states ({n_team} team states x "
                f"{self.n_aut} automaton states)"
            )


@dataclass
class _Options:
    """Per-cell move options: staying or moving without changing letter, and changing."""

    same: np.ndarray  # (P, Ds) cells, -1 padded; column 0 = stay
    same_cost: np.ndarray
    chg: np.ndarray  # (P, Dc) cells, -1 padded
    chg_cost: np.ndarray
    #: (P,) the cell of every place (a coloured net's places are copies of cells)
    cell: np.ndarray


def _move_options(model: TeamModel, tl: TeamLetters) -> _Options:
    P = model.n_places
    same: list[list[tuple[int, float]]] = [[(p, 0.0)] for p in range(P)]
    chg: list[list[tuple[int, float]]] = [[] for _ in range(P)]
    for t in range(model.n_transitions):
        a, b = int(model.src[t]), int(model.dst[t])
        (chg if tl.changes[t] else same)[a].append((b, float(model.w[t])))
    ds = max(len(x) for x in same)
    dc = max((len(x) for x in chg), default=0)

    def pad(lists, width):
        cells = np.full((P, max(width, 1)), -1, dtype=np.int64)
        cost = np.zeros((P, max(width, 1)))
        for p, lst in enumerate(lists):
            for j, (c, w) in enumerate(lst):
                cells[p, j], cost[p, j] = c, w
        return cells, cost

    s, sc = pad(same, ds)
    c, cc = pad(chg, dc)
    if dc == 0:
        c = c[:, :0]
        cc = cc[:, :0]
    return _Options(s, sc, c, cc, np.asarray(model.cell_of(np.arange(P)), dtype=np.int64))


def _combos(n: int, ds: int, dc: int) -> list[tuple[np.ndarray, int]]:
    """Index grids of the team moves: ``(grid, changer)`` where ``grid`` (C, n) gives every
    robot's option (into ``same`` for all robots, except into ``chg`` for robot ``changer``;
    changer = -1 for moves where nobody changes letter)."""
    out = []
    grid = np.array(list(itertools.product(range(ds), repeat=n)), dtype=np.int64).reshape(-1, n)
    grid = grid[1:]  # drop "everyone stays"
    out.append((grid, -1))
    if dc:
        for j in range(n):
            others = list(itertools.product(range(ds), repeat=n - 1))
            g = np.empty((dc * len(others), n), dtype=np.int64)
            row = 0
            for c in range(dc):
                for o in others:
                    g[row, :j] = o[:j]
                    g[row, j] = c
                    g[row, j + 1 :] = o[j:]
                    row += 1
            out.append((g, j))
    return out


def _encode(states: np.ndarray, P: int) -> np.ndarray:
    n = states.shape[1]
    mult = P ** np.arange(n - 1, -1, -1, dtype=np.int64)
    return states @ mult


def _successors(states, opts: _Options, tl: TeamLetters, combos, symmetric, avoid):
    """All team moves from ``states`` (B, n): (src row, successor cells (M, n), cost (M,),
    crossing letter (M,)); the successor cells are sorted when ``symmetric``, otherwise they
    keep the order of the robots in ``states``."""
    B, n = states.shape
    out_src, out_cells, out_cost, out_x = [], [], [], []
    rows = np.arange(B)[:, None]
    for grid, changer in combos:
        C = grid.shape[0]
        cells = np.empty((B, C, n), dtype=np.int64)
        cost = np.zeros((B, C))
        for j in range(n):
            table, tcost = (
                (opts.chg, opts.chg_cost) if j == changer else (opts.same, opts.same_cost)
            )
            cur = states[:, j]
            cells[:, :, j] = table[cur][:, grid[:, j]]
            cost += tcost[cur][:, grid[:, j]]
        ok = (cells >= 0).all(axis=2)
        if avoid:  # in cells, whatever the robots' classes
            moving = cells != states[:, None, :]
            at, was = opts.cell[cells], opts.cell[states]
            # a moving robot's target must be empty at the step's start ...
            hit = (at[:, :, :, None] == was[:, None, None, :]).any(axis=3) & moving
            ok &= ~hit.any(axis=2)
            # ... and the robots' cells distinct afterwards
            srt = np.sort(at, axis=2)
            ok &= (np.diff(srt, axis=2) != 0).all(axis=2)
        b_idx, c_idx = np.nonzero(ok)
        if not len(b_idx):
            continue
        succ = cells[b_idx, c_idx]
        lb = tl.cell[states[b_idx]]
        la = tl.cell[succ]
        cross = np.where(lb != la, lb & la, lb)
        x = tl.team(cross)
        if symmetric:
            succ = np.sort(succ, axis=1)
        out_src.append(rows[b_idx, 0])
        out_cells.append(succ)
        out_cost.append(cost[b_idx, c_idx])
        out_x.append(x)
    if not out_src:
        return (
            np.zeros(0, dtype=np.int64),
            np.zeros((0, n), dtype=np.int64),
            np.zeros(0),
            np.zeros(0, dtype=np.int64),
        )
    return (
        np.concatenate(out_src),
        np.concatenate(out_cells),
        np.concatenate(out_cost),
        np.concatenate(out_x),
    )


def _team_system(model, tl, options, budget):
    """Reachable team states (S, n) and team moves (src, dst, cost, crossing letter)."""
    P, n = model.n_places, model.n_robots
    if n * math.log2(max(P, 2)) > 62:
        raise _Cap(f"the team-state encoding ({P} cells ^ {n} robots exceeds 64 bits)")
    start = np.asarray(model.robot_places, dtype=np.int64)
    if options.symmetric:
        start = np.sort(start)
    avoid = options.collisions == "avoid"
    opts = _move_options(model, tl)
    combos = _combos(n, opts.same.shape[1], opts.chg.shape[1])
    per_state = sum(g.shape[0] for g, _ in combos)
    states = [start[None, :]]
    keys_sorted = _encode(start[None, :], P)
    idx_sorted = np.array([0], dtype=np.int64)
    count = 1
    frontier = start[None, :]
    frontier_ids = np.array([0], dtype=np.int64)
    e_src, e_dstkey, e_cost, e_x = [], [], [], []
    n_edges = 0
    batch = max(1, CHUNK_ROWS // max(per_state, 1))
    while len(frontier):
        new_keys_all = []
        new_cells_all = []
        for lo in range(0, len(frontier), batch):
            budget.time()
            chunk = frontier[lo : lo + batch]
            budget.memory(len(chunk) * per_state * (n * 8 * 6 + 64))
            src, succ, cost, x = _successors(chunk, opts, tl, combos, options.symmetric, avoid)
            keys = _encode(succ, P)
            # one edge per (src, dst, crossing letter), the cheapest
            order = np.lexsort((cost, x, keys, src))
            src, keys, cost, x, succ = src[order], keys[order], cost[order], x[order], succ[order]
            first = np.ones(len(src), dtype=bool)  # (a chunk with no move at all: empty)
            first[1:] = (np.diff(src) != 0) | (np.diff(keys) != 0) | (np.diff(x) != 0)
            src, keys, cost, x, succ = src[first], keys[first], cost[first], x[first], succ[first]
            e_src.append(frontier_ids[lo : lo + batch][src])
            e_dstkey.append(keys)
            e_cost.append(cost)
            e_x.append(x)
            n_edges += len(src)
            budget.keep(len(src) * 32)
            budget.memory(0)
            # keep only successors not seen before (per chunk, to bound memory)
            uk, first = np.unique(keys, return_index=True)
            pos = np.minimum(np.searchsorted(keys_sorted, uk), len(keys_sorted) - 1)
            fresh = keys_sorted[pos] != uk
            new_keys_all.append(uk[fresh])
            new_cells_all.append(succ[first[fresh]])
        keys = np.concatenate(new_keys_all) if new_keys_all else np.zeros(0, dtype=np.int64)
        cells = np.concatenate(new_cells_all) if new_cells_all else np.zeros((0, n), np.int64)
        uk, first = np.unique(keys, return_index=True)
        pos = np.searchsorted(keys_sorted, uk)
        pos = np.minimum(pos, len(keys_sorted) - 1)
        fresh = keys_sorted[pos] != uk
        uk, first = uk[fresh], first[fresh]
        new_states = cells[first]
        ids = np.arange(count, count + len(uk), dtype=np.int64)
        count += len(uk)
        budget.states(count)
        budget.keep(len(uk) * (n * 8 + 16))
        states.append(new_states)
        merged = np.concatenate([keys_sorted, uk])
        midx = np.concatenate([idx_sorted, ids])
        o = np.argsort(merged, kind="stable")
        keys_sorted, idx_sorted = merged[o], midx[o]
        frontier, frontier_ids = new_states, ids
    budget.memory(n_edges * 48)  # the concatenated copies
    all_states = np.concatenate(states)

    def cat(parts, dtype):
        out = np.concatenate(parts) if parts else np.zeros(0, dtype=dtype)
        parts.clear()  # drop the pieces as soon as they are copied
        return out

    src = cat(e_src, np.int64)
    dkey = cat(e_dstkey, np.int64)
    dst = idx_sorted[np.searchsorted(keys_sorted, dkey)]
    del dkey
    cost = cat(e_cost, float)
    x = cat(e_x, np.int64)
    budget.memory(0)
    return all_states, src, dst, cost, x, opts


class TeamSystem(NamedTuple):
    """The team's transition system (:func:`team_system`): reachable team states and moves.

    ``states`` (S, n) holds every team state's cells (places), sorted for a symmetric system;
    state 0 is the robots' start.  A move ``src[i] -> dst[i]`` costs ``cost[i]`` and shows the
    team letter ``crossing[i]`` while its one letter-changing robot is on the shared edge (the
    start's letter when nobody changes).  Staying is not a move.  ``letters`` (S,) is every
    state's team letter.
    """

    states: np.ndarray
    src: np.ndarray
    dst: np.ndarray
    cost: np.ndarray
    crossing: np.ndarray
    letters: np.ndarray


class TeamSystemCap(Exception):
    """A cap (:class:`ProductOptions`: states, memory, time) stopped :func:`team_system`; the
    message says which."""


def team_system(
    model: TeamModel, tl: TeamLetters, options: ProductOptions | None = None
) -> TeamSystem:
    """The team's transition system of the product baseline (the module docstring, step 2).

    Parameters
    ----------
    model : TeamModel
        The team's net.
    tl : TeamLetters
        The letters of its cells for the propositions that matter (a move changes a robot's
        letter over these only).
    options : ProductOptions, optional
        ``symmetric``, ``collisions`` and the caps; ``max_states`` caps the team states.

    Raises
    ------
    TeamSystemCap
        When a cap stops the construction.
    """
    options = options or ProductOptions()
    budget = _Budget(options, 1)
    try:
        states, src, dst, cost, x, _ = _team_system(model, tl, options, budget)
    except _Cap as cap:
        raise TeamSystemCap(cap.what) from None
    return TeamSystem(states, src, dst, cost, x, np.asarray(tl.team(tl.cell[states])))


def team_move(
    model: TeamModel,
    tl: TeamLetters,
    options: ProductOptions,
    here: np.ndarray,
    target: np.ndarray,
    crossing: int,
) -> np.ndarray:
    """The robots' places after a team move from ``here`` (N,) (each robot's place) to the team
    state ``target`` that shows ``crossing`` (the cheapest such move).

    Raises
    ------
    InternalError
        When no team move leads there.
    """
    n = model.n_robots
    here = np.asarray(here, dtype=np.int64)
    opts = _move_options(model, tl)
    combos = _combos(n, opts.same.shape[1], opts.chg.shape[1])
    avoid = options.collisions == "avoid"
    _, succ, cost, xs = _successors(here[None, :], opts, tl, combos, False, avoid)
    got = np.sort(succ, axis=1) if options.symmetric else succ
    match = np.flatnonzero((got == np.asarray(target)).all(axis=1) & (xs == int(crossing)))
    if not len(match):
        raise InternalError("no team move leads to the team state asked for")
    return np.asarray(succ[match[np.argmin(cost[match])]], dtype=np.int64)


def _relation(aut: Automaton, tmat: dict, seq: tuple[int, ...]) -> np.ndarray:
    S = aut.n_states
    r = np.eye(S, dtype=bool)
    for letter in seq:
        m = tmat.get(letter)
        if m is None:
            m = tmat[letter] = aut.transition_matrix(letter)
        r = (r.astype(np.int64) @ m.astype(np.int64)) > 0
    return r


def _reduced(prev: int, x: int, y: int) -> tuple[int, ...]:
    seq = []
    last = prev
    for letter in (x, y):
        if letter != last:
            seq.append(letter)
            last = letter
    return tuple(seq)


class _Ended(NamedTuple):
    """When a search ended: its phases' times, the planner's seconds and the memory peak."""

    times: ProductTimes | None
    seconds: float
    memory_mb: float


class _Searched(NamedTuple):
    """The team system, its product with the automaton and the cheapest accepting run."""

    states: np.ndarray
    #: the product graph and its edges' team moves: (G, edge_tid, e_src, e_dst, e_x)
    edges: tuple[sp.csr_matrix, np.ndarray, np.ndarray, np.ndarray, np.ndarray]
    pred: np.ndarray
    sources: np.ndarray
    #: the cheapest plan's cost (inf: none) and its last product state
    best: float
    best_node: int
    #: the product path of its suffix cycle, for a lasso
    best_cycle: list[int] | None
    #: why the search for a cheaper suffix cycle stopped, when a cap stopped it
    lasso_stopped: str | None
    size: ProductSize
    ended: _Ended


class _Violated(NamedTuple):
    """The team's first observation already violates the mission (the product's size and the
    search's times)."""

    size: ProductSize
    ended: _Ended


def _search(
    model: TeamModel,
    aut: Automaton,
    tl: TeamLetters,
    options: ProductOptions,
    budget: _Budget,
    lasso: bool,
    t0: float,
) -> _Searched | _Violated:
    """Build the team system and the product, search the cheapest accepting run.  Raises
    :class:`_Cap` (with what was built by then)."""
    S = aut.n_states
    size = None
    try:
        states, e_src, e_dst, e_cost, e_x, _ = _team_system(model, tl, options, budget)
        t_team = time.perf_counter()
        n_team = len(states)
        size = ProductSize(team_states=n_team, team_moves=len(e_src))
        budget.memory(len(e_src) * 40)
        y = tl.team(tl.cell[states])
        G, edge_tid, edge_read = _product_graph(aut, y, e_src, e_dst, e_cost, e_x, budget)
        size = replace(size, product_states=n_team * S, product_edges=int(G.nnz))
        t_prod = time.perf_counter()
        budget.time()

        letters, lid = np.unique(y, return_inverse=True)
        lid = np.asarray(lid).reshape(-1)
        stay = np.array([stay_states(aut, int(a)) for a in letters]).reshape(len(letters), S)
        init_states = sorted(step(aut, [aut.initial], int(y[0])))
        if not init_states:
            return _Violated(size, _ended(t0, t_team, t_prod, time.perf_counter(), budget))
        sources = np.array(init_states, dtype=np.int64)  # team state 0
        dist, pred, _src = dijkstra(
            G, directed=True, indices=sources, return_predecessors=True, min_only=True
        )
        budget.time()
        stay_mask = stay[lid][:, :].reshape(-1)  # node u*S + s
        stay_cost = np.where(stay_mask, dist, np.inf)
        best_node = int(np.argmin(stay_cost)) if len(stay_cost) else -1
        best = float(stay_cost[best_node]) if best_node >= 0 else math.inf
        best_cycle = None
        lasso_stopped = None
        if lasso:
            try:
                found = _best_lasso(G, dist, aut, S, edge_read, best, budget)
            except _Cap as cap:  # keep a plan that stops, if there is one
                if not math.isfinite(best):
                    raise
                found, lasso_stopped = None, cap.what
            if found is not None and found[0] < best - 1e-9:
                best, best_node, best_cycle = found
    except _Cap as cap:
        raise _Cap(cap.what, size) from None
    ended = _ended(t0, t_team, t_prod, time.perf_counter(), budget)
    edges = (G, edge_tid, e_src, e_dst, e_x)
    return _Searched(
        states, edges, pred, sources, best, best_node, best_cycle, lasso_stopped, size, ended
    )


def _plan_of(
    model: TeamModel,
    aut: Automaton,
    tl: TeamLetters,
    options: ProductOptions,
    found: _Searched,
    stats: ProductStats,
) -> LtlPlan:
    """The robots' plan of the cheapest accepting run, its word checked (``stats``: the
    search's, the plan's added)."""
    best, edges, states = found.best, found.edges, found.states
    path = _path(found.pred, found.best_node, set(found.sources.tolist()))
    runs = _robot_runs(model, tl, options, states, path, *edges)
    cycle_runs = None
    if found.best_cycle is not None:
        cyc = found.best_cycle
        cycle_runs = _robot_runs(model, tl, options, states, cyc, *edges, start=runs[:, -1])
        cycle_runs = _close(model, tl, options, states, *edges, cyc, cycle_runs)
    word, cyc_word = check_plan(aut, tl, runs, cycle_runs)
    markings = markings_of_runs(runs, model.n_places)
    firings = firings_of_runs(model, runs)
    distance = float(model.w @ firings.sum(axis=0))
    kw: dict[str, Any] = {}
    cycle = None
    if cycle_runs is not None:
        kw, cycle = cycle_fields(model, cycle_runs)
    k = runs.shape[1] - 1
    stats = replace(
        stats,
        cycle=cycle,
        k=k,
        metrics=PlanMetrics(distance=distance, objective=best, moves=int(firings.sum())),
        lasso_search=None if found.lasso_stopped is None else f"stopped at {found.lasso_stopped}",
    )
    shape = "a prefix and a suffix cycle" if cycle_runs is not None else "robots stop at the end"
    if found.lasso_stopped is not None:
        status = PlanStatus.FEASIBLE
        msg = (
            f"feasible plan ({shape}) of cost {best:.6g}: the cheapest that stops; the search "
            f"for a cheaper suffix cycle stopped at {found.lasso_stopped}"
        )
    else:
        status = PlanStatus.OPTIMAL
        msg = (
            f"optimal plan ({shape}) of cost {best:.6g} over all plans: an exact search of "
            f"{found.size.product_states} product states"
        )
    return LtlPlan(
        status,
        msg,
        METHOD,
        k=k,
        markings=markings,
        firings=firings,
        runs=runs,
        objective=best,
        stats=stats,
        propositions=tl.propositions,
        word=tuple(word),
        cycle_word=tuple(cyc_word),
        **kw,
    )


def plan_product(
    model: TeamModel, aut: Automaton, options: ProductOptions | None = None
) -> LtlPlan:
    """The cheapest plan for ``aut`` by product search (see the module docstring).

    Parameters
    ----------
    model : TeamModel
        The team's net (its places and transitions are the robots' transition systems).
    aut : Automaton
        The mission's Büchi automaton, over regions of ``model``.
    options : ProductOptions, optional
        Caps and the product's variant (default ones when None).

    Returns
    -------
    LtlPlan
        Optimal (the cheapest of all plans), feasible (a cap stopped the search for a cheaper
        suffix cycle), infeasible (a proof) or a limit (a cap was hit: the message says which).

    Raises
    ------
    InputError
        Collision avoidance with robots sharing a cell, or a region the model does not have.
    """
    options = options or ProductOptions()
    t0 = time.perf_counter()
    tl = team_letters(model, aut)
    lasso = (not aut.cosafe) if options.lasso is None else bool(options.lasso)
    budget = _Budget(options, aut.n_states)
    starts = model.cell_of(model.robot_places).tolist()
    if options.collisions == "avoid" and len(set(starts)) < model.n_robots:
        raise InputError(
            "collision avoidance needs the robots to start in distinct cells", field="robots"
        )

    def stats(size: ProductSize | None, ended: _Ended) -> ProductStats:
        return ProductStats(
            net=NetSize(model.n_places, model.n_transitions, model.n_robots),
            automaton=AutomatonSize(states=aut.n_states, edges=aut.n_edges),
            symmetric=options.symmetric,
            collisions=options.collisions,
            size=size,
            times=ended.times,
            seconds=ended.seconds,
            memory_mb_estimated=ended.memory_mb,
        )

    try:
        found = _search(model, aut, tl, options, budget, lasso, t0)
    except _Cap as cap:
        ended = _Ended(None, time.perf_counter() - t0, budget.peak / 2**20)
        return LtlPlan(
            PlanStatus.LIMIT,
            f"the product baseline stopped at {cap.what}; raise the cap or use the Petri-net "
            "planner",
            METHOD,
            stats=stats(cap.size, ended),
            propositions=tl.propositions,
        )
    if isinstance(found, _Violated):
        return LtlPlan(
            PlanStatus.INFEASIBLE,
            "no plan satisfies the mission: the team's first observation already violates it",
            METHOD,
            stats=stats(found.size, found.ended),
            propositions=tl.propositions,
        )
    if not math.isfinite(found.best):
        why = "with the robots stopping at the end" + (" or repeating a cycle" if lasso else "")
        return LtlPlan(
            PlanStatus.INFEASIBLE,
            f"no plan satisfies the mission ({why}): the product has no accepting run",
            METHOD,
            stats=stats(found.size, found.ended),
            propositions=tl.propositions,
        )
    return _plan_of(model, aut, tl, options, found, stats(found.size, found.ended))


def _product_graph(aut, y, e_src, e_dst, e_cost, e_x, budget):
    """The product graph (CSR, weights = move costs, sorted indices), the team move of every
    product edge (aligned with the CSR data) and whether the edge reads a letter."""
    S = aut.n_states
    n_team = len(y)
    N = n_team * S
    E = len(e_src)
    letters = np.unique(np.concatenate([y, e_x]))
    L = len(letters)
    yi = np.searchsorted(letters, y)
    xi = np.searchsorted(letters, e_x)
    code = (yi[e_src] * L + xi) * L + yi[e_dst]
    uniq, inv = np.unique(code, return_inverse=True)
    inv = np.asarray(inv).reshape(-1)
    tmat: dict[int, np.ndarray] = {}
    pairs_of, reads = [], np.zeros(len(uniq), dtype=bool)
    for i, cd in enumerate(uniq.tolist()):
        a, rest = divmod(cd, L * L)
        b, c = divmod(rest, L)
        seq = _reduced(int(letters[a]), int(letters[b]), int(letters[c]))
        pairs_of.append(np.argwhere(_relation(aut, tmat, seq)))
        reads[i] = bool(seq)
    counts = np.bincount(inv, minlength=len(uniq))
    n_pairs = np.array([len(p) for p in pairs_of], dtype=np.int64)
    budget.memory(int((counts * n_pairs).sum()) * 120)
    budget.time()
    # team moves sharing (src, dst) (different crossing letters) may give the same product
    # edge: those few are de-duplicated (cheapest kept); the others cannot collide
    pk = e_src * n_team + e_dst
    o = np.argsort(pk, kind="stable")
    sk = pk[o]
    same = np.zeros(E, dtype=bool)
    if E > 1:
        eq = sk[1:] == sk[:-1]
        same[o[1:][eq]] = True
        same[o[:-1][eq]] = True
    order = np.argsort(inv, kind="stable")
    bounds = np.r_[0, np.cumsum(counts)]
    rows, cols, wts, tids, dups = [], [], [], [], []
    for i, pairs in enumerate(pairs_of):
        if not len(pairs):
            continue
        te = order[bounds[i] : bounds[i + 1]]
        rows.append((e_src[te][:, None] * S + pairs[None, :, 0]).ravel())
        cols.append((e_dst[te][:, None] * S + pairs[None, :, 1]).ravel())
        wts.append(np.repeat(e_cost[te], len(pairs)))
        tids.append(np.repeat(te, len(pairs)))
        dups.append(np.repeat(same[te], len(pairs)))
    if rows:
        r, c, w, t, d = (np.concatenate(x) for x in (rows, cols, wts, tids, dups))
    else:
        r = c = t = np.zeros(0, dtype=np.int64)
        w = np.zeros(0)
        d = np.zeros(0, dtype=bool)
    if d.any():
        dr, dc, dw, dt = r[d], c[d], w[d], t[d]
        o = np.lexsort((dw, dc, dr))
        dr, dc, dw, dt = dr[o], dc[o], dw[o], dt[o]
        first = np.r_[True, (np.diff(dr) != 0) | (np.diff(dc) != 0)]
        keep = ~d
        r = np.concatenate([r[keep], dr[first]])
        c = np.concatenate([c[keep], dc[first]])
        w = np.concatenate([w[keep], dw[first]])
        t = np.concatenate([t[keep], dt[first]])
    G = sp.csr_matrix((w, (r, c)), shape=(N, N))
    H = sp.csr_matrix((t.astype(np.float64) + 1.0, (r, c)), shape=(N, N))
    G.sort_indices()
    H.sort_indices()
    if G.nnz != len(r) or H.nnz != len(r) or not np.array_equal(G.indices, H.indices):
        raise InternalError("the product graph lost or reordered edges")
    budget.keep(G.nnz * 28)
    edge_tid = H.data.astype(np.int64) - 1
    return G, edge_tid, reads[inv[edge_tid]]


def _ended(t0: float, t_team: float, t_prod: float, t_end: float, budget: _Budget) -> _Ended:
    times = ProductTimes(
        team_seconds=t_team - t0, product_seconds=t_prod - t_team, search_seconds=t_end - t_prod
    )
    return _Ended(times, t_end - t0, budget.peak / 2**20)


def _path(pred: np.ndarray, node: int, sources: set[int]) -> list[int]:
    out = [node]
    while out[-1] not in sources:
        p = int(pred[out[-1]])
        if p < 0:
            raise InternalError("broken predecessor chain in the product search")
        out.append(p)
    return out[::-1]


def _best_lasso(G, dist, aut, S, edge_read, bound, budget):
    """Cheapest (prefix + cycle) over accepting product states on a cycle that reads a letter:
    ``(total, node, cycle_path)`` or None.  Cycles stay in a strongly connected component, so
    each candidate is searched in its component only, cheapest prefixes first, until the
    prefix alone costs more than the best plan so far."""
    N = G.shape[0]
    budget.memory(G.nnz * 40 + N * 24)
    accmask = aut.accepting_mask[np.arange(N) % S]
    cand = np.flatnonzero(accmask & np.isfinite(dist))
    if not len(cand):
        return None
    ncomp, comp = connected_components(G, directed=True, connection="strong")
    coo = G.tocoo()
    inside = comp[coo.row] == comp[coo.col]
    read_in = np.zeros(ncomp, dtype=bool)
    read_in[comp[coo.row[inside & edge_read]]] = True
    cand = cand[read_in[comp[cand]]]
    cand = cand[np.argsort(dist[cand], kind="stable")]
    best = None
    cached: tuple | None = None
    for c in cand:
        if dist[c] >= bound - 1e-12:
            break
        budget.time()
        k = int(comp[c])
        if cached is None or cached[0] != k:
            nodes = np.flatnonzero(comp == k)
            local = np.full(N, -1, dtype=np.int64)
            local[nodes] = np.arange(len(nodes))
            m = inside & (comp[coo.row] == k)
            lr, lc, lw, lrd = local[coo.row[m]], local[coo.col[m]], coo.data[m], edge_read[m]
            sub = sp.csr_matrix((lw, (lr, lc)), shape=(len(nodes), len(nodes)))
            cached = (k, nodes, local, sub, sub.T.tocsr(), lr, lc, lw, lrd)
        _, nodes, local, sub, subT, lr, lc, lw, lrd = cached
        i = int(local[c])
        d_from, p_from = dijkstra(sub, directed=True, indices=i, return_predecessors=True)
        d_to, p_to = dijkstra(subT, directed=True, indices=i, return_predecessors=True)
        total = np.where(lrd, d_from[lr] + lw + d_to[lc], np.inf)
        j = int(np.argmin(total))
        cyc = float(total[j])
        if not math.isfinite(cyc) or dist[c] + cyc >= bound - 1e-12:
            continue
        bound = float(dist[c] + cyc)
        a, b = int(lr[j]), int(lc[j])
        first = _path(p_from, a, {i}) if a != i else [i]
        second = [b]
        while second[-1] != i:
            nxt = int(p_to[second[-1]])
            if nxt < 0:
                raise InternalError("broken cycle in the product search")
            second.append(nxt)
        best = (bound, int(c), [int(nodes[v]) for v in first + second])
    return best


def _edge_position(G, r: int, c: int) -> int:
    lo, hi = G.indptr[r], G.indptr[r + 1]
    pos = lo + int(np.searchsorted(G.indices[lo:hi], c))
    if pos >= hi or G.indices[pos] != c:
        raise InternalError("a product path uses an edge the product does not have")
    return pos


def _robot_runs(model, tl, options, states, path, G, edge_tid, e_src, e_dst, e_x, start=None):
    """Robot runs (N, len(path)) of a product path: every team move is re-enumerated to find
    the robots' individual moves (the product keeps only team states)."""
    n = model.n_robots
    here = np.asarray(model.robot_places if start is None else start, dtype=np.int64).copy()
    runs = [here.copy()]
    opts = _move_options(model, tl)
    combos = _combos(n, opts.same.shape[1], opts.chg.shape[1])
    avoid = options.collisions == "avoid"
    for a, b in zip(path[:-1], path[1:], strict=True):
        te = int(edge_tid[_edge_position(G, a, b)])
        u, v, x = int(e_src[te]), int(e_dst[te]), int(e_x[te])
        cur = states[u]
        _, succ, cost, xs = _successors(cur[None, :], opts, tl, combos, False, avoid)
        got = np.sort(succ, axis=1) if options.symmetric else succ
        match = np.flatnonzero((got == states[v]).all(axis=1) & (xs == x))
        if not len(match):
            raise InternalError("cannot recover the robots' moves of a team move")
        targets = succ[match[np.argmin(cost[match])]]
        nxt = here.copy()
        free = list(range(n))
        for pos in range(n):  # give position pos's move to a robot standing in its cell
            r = next(r for r in free if here[r] == cur[pos])
            nxt[r] = targets[pos]
            free.remove(r)
        here = nxt
        runs.append(here.copy())
    return np.stack(runs, axis=1)


def _close(model, tl, options, states, G, edge_tid, e_src, e_dst, e_x, cyc_path, cycle_runs):
    """Repeat the cycle until every robot is back in its own cell (identical robots may come
    back permuted)."""
    start = cycle_runs[:, 0]
    parts = [cycle_runs]
    here = cycle_runs[:, -1]
    for _ in range(8 * max(1, model.n_robots)):
        if np.array_equal(here, start):
            return np.concatenate([parts[0]] + [p[:, 1:] for p in parts[1:]], axis=1)
        more = _robot_runs(
            model, tl, options, states, cyc_path, G, edge_tid, e_src, e_dst, e_x, start=here
        )
        parts.append(more)
        here = more[:, -1]
    raise InternalError("the cycle does not bring the robots back")  # pragma: no cover
