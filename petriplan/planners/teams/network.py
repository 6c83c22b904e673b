"""The flow networks of :mod:`petriplan.planners.teams.tapf`: how they are built and how their flows
are read back as moves.

* The goal side (:class:`Goals`): anonymous goals (one unit arc a goal cell to the sink) or
  pairwise disjoint goal clauses (a node per clause, with its quota of robots, and a node for
  the robots free to end anywhere).
* The stage-expanded network (:func:`stage_network`): per stage and cell a node pair
  ``in -> out`` of the cell's capacity, move arcs within a stage, stop arcs into the next one;
  the same Stage II in Petri-net form as an LP (:func:`stage_lp`); reading a flow as the
  transitions fired per stage (:func:`stage_fired`), checking those against the Petri-net rows
  (:func:`check_stage_rows`), and carrying a flow into a network with more stages
  (:func:`extend_flow`, a warm start for the stage search).
* The time-expanded network (:func:`time_network`): a node pair per cell and unit step, waits
  and moves between consecutive steps; its flows as runs (:func:`time_runs`) and the distance
  lower bound on its horizon (:func:`distance_bound`).

Move costs are integers (:func:`_integer_costs`); a move in stage ``i`` of ``s`` costs
``4 w + floor(4 i / s)`` (:func:`_stage_costs`).  The searches over the number of stages or the
horizon, and the solvers, are in :mod:`petriplan.planners.teams.tapf`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InternalError
from petriplan.petri.team import TeamModel
from petriplan.solve import MilpProblem
from petriplan.solve.mincost import Network

__all__ = ["StageLayout", "stage_network", "stage_lp", "time_network"]


# --------------------------------------------------------------------------------------------
# Goal side of the networks


@dataclass(frozen=True, eq=False)
class Goals:
    """Where the flow may end: ``cells`` each taking at most one robot, grouped: group ``j`` of
    ``group_of`` (cells in no clause: -1) must receive exactly ``need[j]`` robots, and at most
    ``n_free`` robots end outside the groups' quota."""

    cells: np.ndarray
    group_of: np.ndarray
    need: np.ndarray
    n_free: int
    anonymous: bool


def anonymous_goals(goals: np.ndarray) -> Goals:
    g = np.asarray(goals, dtype=np.int64)
    return Goals(g, np.arange(len(g)), np.ones(len(g), dtype=np.int64), 0, True)


def grouped_goals(clauses: Sequence[np.ndarray], n_places: int, n_robots: int) -> Goals:
    group = np.full(n_places, -1, dtype=np.int64)
    for j, c in enumerate(clauses):
        group[np.asarray(c, dtype=np.int64)] = j
    return Goals(
        np.arange(n_places),
        group,
        np.ones(len(clauses), dtype=np.int64),
        n_robots - len(clauses),
        False,
    )


def _sink_arcs(goals: Goals, last_out: np.ndarray, first_extra: int):
    """Arcs from the last layer's out-nodes to the sink (through group nodes): returns
    ``(n_extra_nodes, sink, tails, heads, caps)``."""
    n_groups = 0 if goals.anonymous else len(goals.need)
    free_node = first_extra + n_groups
    sink = free_node + 1
    if goals.anonymous:
        tails = last_out[goals.cells]
        return 1, first_extra, tails, np.full(len(tails), first_extra), np.ones(len(tails))
    cells = goals.cells
    g = goals.group_of[cells]
    t = [
        last_out[cells[g >= 0]],
        last_out[cells],
        first_extra + np.arange(n_groups),
        np.array([free_node]),
    ]
    h = [
        first_extra + g[g >= 0],
        np.full(len(cells), free_node),
        np.full(n_groups, sink),
        np.array([sink]),
    ]
    c = [np.ones(int((g >= 0).sum())), np.ones(len(cells)), goals.need, np.array([goals.n_free])]
    return n_groups + 2, sink, np.concatenate(t), np.concatenate(h), np.concatenate(c)


# --------------------------------------------------------------------------------------------
# Stage-expanded network


@dataclass(frozen=True, eq=False)
class StageLayout:
    stages: int
    source: int
    sink: int
    #: first arc of each stage's move block (T arcs, in transition order)
    move_offsets: np.ndarray


def _integer_costs(w: np.ndarray) -> np.ndarray:
    """Integer move costs: 1 when all moves cost the same (grids), else w scaled so the
    median move costs 100 (rounded)."""
    w = np.asarray(w, dtype=float)
    if np.allclose(w, w[0]):
        return np.ones(len(w), dtype=np.int64)
    return np.maximum(1, np.rint(100.0 * w / np.median(w))).astype(np.int64)


def _stage_costs(wi: np.ndarray, s: int, i: int) -> np.ndarray:
    """Integer cost of the moves of stage ``i`` (0-based) of ``s``: ``4 w + floor(4 i / s)``.
    An extra move costs at least 4 and moving one later at most 3 more, so the flow minimises
    the travelled distance first and then prefers early stages (which shortens the retimed
    plan)."""
    return 4 * wi + (4 * i) // s


def stage_network(
    model: TeamModel, s: int, goals: Goals, *, node_capacity: int = 1, tie_break: bool = True
) -> tuple[Network, StageLayout]:
    """The stage-expanded network with ``s`` stages (``node_capacity`` > 1 with ``s = 1`` is
    Stage I's network with cell capacity ``node_capacity``)."""
    P, T, N = model.n_places, model.n_transitions, model.n_robots
    wi = _integer_costs(model.w)
    tails, heads, caps, costs = [], [], [], []
    offsets = np.empty(s, dtype=np.int64)
    n_arcs = 0
    cells = np.arange(P, dtype=np.int64)
    move_cap = 1 if node_capacity == 1 else N
    for i in range(s):
        base = 2 * P * i
        tails += [base + cells, base + P + model.src]
        heads += [base + P + cells, base + model.dst]
        caps += [np.full(P, node_capacity), np.full(T, move_cap)]
        costs += [np.zeros(P, dtype=np.int64), _stage_costs(wi, s, i) if tie_break else wi]
        offsets[i] = n_arcs + P
        n_arcs += P + T
        if i < s - 1:
            tails.append(base + P + cells)
            heads.append(base + 2 * P + cells)
            caps.append(np.ones(P))
            costs.append(np.zeros(P, dtype=np.int64))
            n_arcs += P
    source = 2 * P * s
    starts = np.asarray(model.robot_places, dtype=np.int64)
    tails.append(np.full(N, source))
    heads.append(starts)
    caps.append(np.ones(N))
    costs.append(np.zeros(N, dtype=np.int64))
    n_extra, sink, st, sh, sc = _sink_arcs(goals, 2 * P * (s - 1) + P + cells, source + 1)
    tails.append(st)
    heads.append(sh)
    caps.append(sc)
    costs.append(np.zeros(len(st), dtype=np.int64))
    net = Network(
        source + 1 + n_extra,
        np.concatenate(tails).astype(np.int64),
        np.concatenate(heads).astype(np.int64),
        np.concatenate(caps).astype(np.int64),
        np.concatenate(costs).astype(np.int64),
    )
    return net, StageLayout(s, source, sink, offsets)


def stage_fired(model: TeamModel, flow: np.ndarray, layout: StageLayout) -> list[np.ndarray]:
    T = model.n_transitions
    out = []
    for off in layout.move_offsets:
        f = flow[off : off + T]
        if (f > 1).any():
            raise InternalError("a transition fires twice in one stage")
        out.append(np.flatnonzero(f > 0))
    return out


def check_stage_rows(model: TeamModel, fired: list[np.ndarray], goals: Goals) -> None:
    """Check the Petri-net rows of Stage II on the solution: ``m_i = m_{i-1} + C sigma_i >= 0``,
    ``m_{i-1} + Post sigma_i <= 1`` and the goal rows (independently of the solver)."""
    m = model.m0.astype(np.int64)
    C, post, T = model.C, model.post, model.n_transitions
    for i, f in enumerate(fired):
        sigma = np.zeros(T)
        sigma[f] = 1
        if ((m + post @ sigma) > 1 + 1e-9).any():
            raise InternalError(f"stage {i + 1} violates m_(i-1) + Post sigma_i <= 1")
        m = m + np.rint(C @ sigma).astype(np.int64)
        if (m < 0).any():
            raise InternalError(f"stage {i + 1} leaves a negative marking")
    if goals.anonymous:
        want = np.zeros(model.n_places, dtype=np.int64)
        want[goals.cells] = 1
        if not np.array_equal(m, want):
            raise InternalError("the last marking is not the goal marking")
    else:
        got = np.bincount(
            goals.group_of[m > 0][goals.group_of[m > 0] >= 0], minlength=len(goals.need)
        )
        if (got < goals.need).any():
            raise InternalError("a goal clause holds no robot at the end")


def stage_lp(model: TeamModel, s: int, goals: Goals) -> tuple[MilpProblem, int]:
    """The paper's Stage II in Petri-net form, as an LP (no integrality: TU): columns
    ``m_1..m_s`` then ``sigma_1..sigma_s``; rows state equation and unit capacity; anonymous
    goals fix ``m_s``, clauses add ``sum_{v in G_j} m_s[v] >= 1``.  Same costs as the network.
    Returns ``(problem, sigma offset)``."""
    P, T = model.n_places, model.n_transitions
    wi = _integer_costs(model.w)
    Is = sp.identity(s, format="csr")
    Ss = sp.eye(s, s, -1, format="csr")
    IP = sp.identity(P, format="csr")
    m0 = model.m0.astype(float)
    A_eq = sp.hstack([sp.kron(Is - Ss, IP), -sp.kron(Is, model.C)])
    A_cap = sp.hstack([sp.kron(Ss, IP), sp.kron(Is, model.post)])
    rhs = np.zeros(s * P)
    rhs[:P] = m0
    cap = np.ones(s * P)
    cap[:P] -= m0
    blocks = [A_eq, A_cap]
    lo = [rhs, np.full(s * P, -np.inf)]
    hi = [rhs, cap]
    n = s * (P + T)
    col_lo, col_hi = np.zeros(n), np.ones(n)
    last = slice((s - 1) * P, s * P)
    if goals.anonymous:
        g = np.zeros(P)
        g[goals.cells] = 1
        col_lo[last], col_hi[last] = g, g
    else:
        rows = goals.group_of[goals.cells]
        keep = rows >= 0
        G = sp.csr_matrix(
            (np.ones(int(keep.sum())), (rows[keep], goals.cells[keep])), shape=(len(goals.need), P)
        )
        blocks.append(
            sp.hstack(
                [
                    sp.csr_matrix((len(goals.need), (s - 1) * P)),
                    G,
                    sp.csr_matrix((len(goals.need), s * T)),
                ]
            )
        )
        lo.append(goals.need.astype(float))
        hi.append(np.full(len(goals.need), np.inf))
    c = np.zeros(n)
    c[s * P :] = np.concatenate([_stage_costs(wi, s, i) for i in range(s)]).astype(float)
    A = sp.vstack(blocks, format="csr")
    prob = MilpProblem(
        c, A, np.concatenate(lo), np.concatenate(hi), col_lo, col_hi, np.zeros(n, dtype=bool)
    )
    return prob, s * P


def extend_flow(
    model: TeamModel, flow: np.ndarray, s_old: int, s_new: int, goals: Goals
) -> np.ndarray:
    """An ``s_old``-stage flow as an ``s_new``-stage flow (``s_new > s_old``): the robots that
    reached the goal side wait in their cells through the added stages."""
    P, T, N = model.n_places, model.n_transitions, model.n_robots
    body_old = s_old * (2 * P + T) - P  # arcs of the stages (no stop arcs after the last)
    out = np.zeros(s_new * (2 * P + T) - P + (len(flow) - body_old), dtype=np.int64)
    out[:body_old] = flow[:body_old]
    tail = flow[body_old:]  # source arcs, then the goal side
    src_arcs, goal_side = tail[:N], tail[N:]
    # flow leaving the last old stage's out-node of every cell towards the goal side
    ending = np.zeros(P, dtype=np.int64)
    if goals.anonymous:
        np.add.at(ending, goals.cells, goal_side[: len(goals.cells)])
    else:
        g = goals.group_of[goals.cells]
        in_group = goals.cells[g >= 0]
        k = len(in_group)
        np.add.at(ending, in_group, goal_side[:k])
        np.add.at(ending, goals.cells, goal_side[k : k + len(goals.cells)])
    per = 2 * P + T
    for i in range(s_old - 1, s_new - 1):  # stop arcs after stage i, then stage i + 1 through
        base = i * per
        out[base + P + T : base + 2 * P + T] = ending
        out[(i + 1) * per : (i + 1) * per + P] = ending
    body_new = s_new * per - P
    out[body_new : body_new + N] = src_arcs
    out[body_new + N :] = goal_side
    return out


# --------------------------------------------------------------------------------------------
# Time-expanded network


def time_network(model: TeamModel, horizon: int, goals: Goals) -> tuple[Network, int, int]:
    """Node pair per cell and step 0..horizon; waits and moves between consecutive steps.
    Returns ``(network, source, sink)``.  Arcs per step t: through (P), then for t < horizon
    waits (P) and moves (T, in transition order), so step t's moves start at (2P + T) t + 2P."""
    P, T, N = model.n_places, model.n_transitions, model.n_robots
    wi = _integer_costs(model.w)
    cells = np.arange(P, dtype=np.int64)
    tails, heads, caps, costs = [], [], [], []
    for t in range(horizon + 1):
        base = 2 * P * t
        tails.append(base + cells)
        heads.append(base + P + cells)
        caps.append(np.ones(P))
        costs.append(np.zeros(P, dtype=np.int64))
        if t < horizon:
            nxt = base + 2 * P
            tails += [base + P + cells, base + P + model.src]
            heads += [nxt + cells, nxt + model.dst]
            caps += [np.ones(P), np.ones(T)]
            costs += [np.zeros(P, dtype=np.int64), wi]
    source = 2 * P * (horizon + 1)
    tails.append(np.full(N, source))
    heads.append(np.asarray(model.robot_places, dtype=np.int64))
    caps.append(np.ones(N))
    costs.append(np.zeros(N, dtype=np.int64))
    n_extra, sink, st, sh, sc = _sink_arcs(goals, 2 * P * horizon + P + cells, source + 1)
    tails.append(st)
    heads.append(sh)
    caps.append(sc)
    costs.append(np.zeros(len(st), dtype=np.int64))
    net = Network(
        source + 1 + n_extra,
        np.concatenate(tails).astype(np.int64),
        np.concatenate(heads).astype(np.int64),
        np.concatenate(caps).astype(np.int64),
        np.concatenate(costs).astype(np.int64),
    )
    return net, source, sink


def time_runs(model: TeamModel, flow: np.ndarray, horizon: int) -> np.ndarray:
    """Runs from a time-expanded flow; swaps (u -> v and v -> u in one step) become waits."""
    P, T = model.n_places, model.n_transitions
    per = 2 * P + T
    cur = np.asarray(model.robot_places, dtype=np.int64).copy()
    cols = [cur.copy()]
    key_base = np.int64(P)
    for t in range(horizon):
        off = per * t + 2 * P
        f = np.flatnonzero(flow[off : off + T] > 0)
        a, b = model.src[f], model.dst[f]
        k, rk = a * key_base + b, b * key_base + a
        swapped = np.isin(k, rk)
        a, b = a[~swapped], b[~swapped]
        succ = np.full(P, -1, dtype=np.int64)
        succ[a] = b
        nxt = succ[cur]
        cur = np.where(nxt >= 0, nxt, cur)
        cols.append(cur.copy())
    return np.stack(cols, axis=1)


def distance_bound(model: TeamModel, goals: Goals) -> int:
    """Every robot needs at least its distance to the nearest goal, and every goal the
    distance to its nearest robot (unit steps)."""
    from scipy.sparse.csgraph import dijkstra

    P = model.n_places
    adj = sp.csr_matrix((np.ones(model.n_transitions), (model.src, model.dst)), shape=(P, P))
    starts = np.asarray(model.robot_places, dtype=np.int64)
    d1 = dijkstra(adj, unweighted=True, indices=starts, min_only=True)
    bound = 0
    if goals.anonymous:
        d2 = dijkstra(adj, unweighted=True, indices=goals.cells, min_only=True)
        vals = np.concatenate([d1[goals.cells], d2[starts]])
    else:
        vals = np.array(
            [
                d1[goals.cells[goals.group_of[goals.cells] == j]].min()
                for j in range(len(goals.need))
            ]
        )
    vals = vals[np.isfinite(vals)]
    if len(vals):
        bound = int(vals.max())
    return max(bound, 1)
