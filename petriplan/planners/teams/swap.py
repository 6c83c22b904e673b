"""Target swapping for anonymous teams on grids (TSWAP, Okumura & Défago, ICAPS-22 / AIJ-23).

Robots that may take any goal (unlabeled MAPF) on a graph of unit-capacity cells: every goal
has a breadth-first search over the cells that goes only as far as the questions asked of it
(lazy, resumable), the goals are assigned to the robots (greedy by distance with stealing,
then swaps that lower the longest distance, as TSWAP's ``greedy-swap`` mode; then augmenting
paths among the pairs nearer than the bottleneck: the bottleneck-optimal assignment), and the
robots move
one step at a time towards their goals, a robot blocked by another that already sits at its
goal taking that robot's goal (the swap), a cycle of robots waiting on each other rotating
their goals (the deadlock rule).  The moves avoid vertex and swap conflicts (following is
allowed) and every robot reaches a goal (complete on connected graphs; Okumura & Défago,
Theorem 1).  The kernels are compiled with numba.

The plans are checked by :func:`petriplan.petri.conflicts.check_runs` like every other plan.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numba as nb
import numpy as np

from petriplan.errors import InputError, InternalError
from petriplan.petri.conflicts import check_runs
from petriplan.planners.result import Collisions, Plan, PlanMetrics, PlanStats, PlanStatus

__all__ = [
    "GRID_METHODS",
    "SwapResult",
    "SwapStats",
    "csr_of",
    "plan_swap",
    "tswap",
]

#: every method that plans anonymous goals on a grid: the flows of plan_tapf, then TSWAP
GRID_METHODS = ("stages", "time-expanded", "tswap")
#: a distance that means "unreachable"
UNREACHABLE = np.iinfo(np.int32).max // 2


@nb.njit(cache=True)
def _bfs(indptr, indices, source, out):  # pragma: no cover - compiled
    n = out.shape[0]
    for v in range(n):
        out[v] = UNREACHABLE
    queue = np.empty(n, dtype=np.int32)
    head = 0
    tail = 1
    queue[0] = source
    out[source] = 0
    while head < tail:
        v = queue[head]
        head += 1
        d = out[v] + 1
        for k in range(indptr[v], indptr[v + 1]):
            m = indices[k]
            if out[m] > d:
                out[m] = d
                queue[tail] = m
                tail += 1


#: the bottleneck assignment's augmenting paths look at most this many pairs a robot
PAIRS_PER_ROBOT = 500
#: one augmenting-path search looks at most this many pairs a robot
SEARCH_PAIRS_PER_ROBOT = 50
#: one goal's search keeps at most this many cells in its queue before it is finished by a
#: plain breadth-first search (its distances are then all known)
QUEUE_CELLS = 4096


# A lazy search's field holds distance + 1 (0: not discovered yet), so that a zeroed array
# (whose pages the system maps only when they are written) is an empty field.


@nb.njit(cache=True)
def _lazy_init(field, queue, head, tail, done, goals):  # pragma: no cover - compiled
    for g in range(goals.shape[0]):
        field[g, goals[g]] = 1
        queue[g, 0] = goals[g]
        head[g] = 0
        tail[g] = 1
        done[g] = False


@nb.njit(cache=True)
def _finish_search(field, g, indptr, indices, goal):  # pragma: no cover - compiled
    """Goal ``g``'s distances to every cell (its queue overflowed)."""
    n = field.shape[1]
    order = np.empty(n, dtype=np.int64)
    for v in range(n):
        field[g, v] = 0
    field[g, goal] = 1
    order[0] = goal
    h = 0
    t = 1
    while h < t:
        v = order[h]
        h += 1
        d = field[g, v] + 1
        for k in range(indptr[v], indptr[v + 1]):
            m = indices[k]
            if field[g, m] == 0:
                field[g, m] = d
                order[t] = m
                t += 1


@nb.njit(cache=True)
def _expand(field, queue, head, tail, done, g, indptr, indices, goals):  # pragma: no cover
    """Goal ``g``'s search discovers the neighbours of its next cell; False when it has
    nothing left to discover."""
    if done[g] or head[g] == tail[g]:
        done[g] = True
        return False
    v = queue[g, head[g]]
    if tail[g] + (indptr[v + 1] - indptr[v]) > queue.shape[1]:
        _finish_search(field, g, indptr, indices, goals[g])
        done[g] = True
        return False
    head[g] += 1
    d = field[g, v] + 1
    for k in range(indptr[v], indptr[v + 1]):
        m = indices[k]
        if field[g, m] == 0:
            field[g, m] = d
            queue[g, tail[g]] = m
            tail[g] += 1
    return True


@nb.njit(cache=True)
def _dist(field, queue, head, tail, done, g, v, limit, indptr, indices, goals):  # pragma: no cover
    """The distance from cell ``v`` to goal ``g``, searched no further than ``limit`` moves
    (``limit + 1`` when it is farther; :data:`UNREACHABLE` when it cannot reach)."""
    while field[g, v] == 0:
        if done[g]:
            return UNREACHABLE
        if head[g] < tail[g] and field[g, queue[g, head[g]]] > limit:
            return limit + 1
        grew = _expand(field, queue, head, tail, done, g, indptr, indices, goals)
        if not grew and field[g, v] == 0:
            return UNREACHABLE
    return field[g, v] - 1


@nb.njit(cache=True)
def _greedy_swap(
    field, queue, head, tail, done, starts, indptr, indices, goals
):  # pragma: no cover
    """TSWAP's greedy assignment: every goal meets the cells in breadth-first order and takes
    the first start that is free or held by a goal farther from it (which then looks further).
    Goal -> start index, -1 where a goal reaches no start."""
    n = goals.shape[0]
    owner = np.full(field.shape[1], -2, dtype=np.int64)  # cell -> goal; -1 free start
    index_of = np.full(field.shape[1], -1, dtype=np.int64)
    for i in range(starts.shape[0]):
        owner[starts[i]] = -1
        index_of[starts[i]] = i
    scan = np.zeros(n, dtype=np.int64)
    at = -np.ones(n, dtype=np.int64)  # goal -> its start cell
    stack = np.empty(n, dtype=np.int64)
    top = 0
    for g in range(n - 1, -1, -1):
        stack[top] = g
        top += 1
    while top > 0:
        top -= 1
        g = stack[top]
        while True:
            while scan[g] >= tail[g] and not done[g]:
                _expand(field, queue, head, tail, done, g, indptr, indices, goals)
            if done[g] and (scan[g] >= tail[g] or tail[g] == 0):
                break  # the search was finished wholesale: fall back to the field
            c = queue[g, scan[g]]
            j = owner[c]
            if j == -1:
                owner[c] = g
                at[g] = c
                break
            if j >= 0 and field[g, c] < field[j, c]:
                owner[c] = g
                at[g] = c
                at[j] = -1
                stack[top] = j
                top += 1
                break
            scan[g] += 1
        if at[g] == -1 and done[g] and (scan[g] >= tail[g]):
            best = -1
            for v in range(field.shape[1]):  # a finished search: the nearest start it can hold
                j = owner[v]
                holds = field[g, v] > 0 and (j == -1 or (j >= 0 and field[g, v] < field[j, v]))
                if holds and (best == -1 or field[g, v] < field[g, best]):
                    best = v
            if best != -1:
                j = owner[best]
                owner[best] = g
                at[g] = best
                if j >= 0:
                    at[j] = -1
                    stack[top] = j
                    top += 1
    start_of = -np.ones(n, dtype=np.int64)
    for g in range(n):
        if at[g] >= 0:
            start_of[g] = index_of[at[g]]
    return start_of


@nb.njit(cache=True)
def _refine(field, queue, head, tail, done, starts, start_of, rows, cols, indptr, indices,
            goals):  # fmt: skip  # pragma: no cover - compiled
    """Swap the starts of the bottleneck goal and another while that lowers the larger of the
    two distances below the bottleneck (TSWAP's ``greedyRefine``; Manhattan distances, a lower
    bound on a grid, skip most pairs)."""
    n = goals.shape[0]
    inf = UNREACHABLE
    cost = np.empty(n, dtype=np.int64)
    sr = np.empty(n, dtype=np.int64)  # every goal's start: row, column
    sc = np.empty(n, dtype=np.int64)
    gr = np.empty(n, dtype=np.int64)
    gc = np.empty(n, dtype=np.int64)
    for k in range(n):
        s = starts[start_of[k]]
        cost[k] = _dist(field, queue, head, tail, done, k, s, inf, indptr, indices, goals)
        sr[k], sc[k] = rows[s], cols[s]
        gr[k], gc[k] = rows[goals[k]], cols[goals[k]]
    while True:
        i = np.argmax(cost)
        c_now = cost[i]
        s_i = starts[start_of[i]]
        lim = c_now - 1
        updated = False
        for j in range(n):
            if j == i:
                continue
            if abs(sr[i] - gr[j]) + abs(sc[i] - gc[j]) >= c_now:
                continue
            if abs(sr[j] - gr[i]) + abs(sc[j] - gc[i]) >= c_now:
                continue
            s_j = starts[start_of[j]]
            d_ji = _dist(field, queue, head, tail, done, j, s_i, lim, indptr, indices, goals)
            if d_ji > lim:
                continue
            d_ij = _dist(field, queue, head, tail, done, i, s_j, lim, indptr, indices, goals)
            if d_ij > lim:
                continue
            start_of[i], start_of[j] = start_of[j], start_of[i]
            cost[i], cost[j] = d_ij, d_ji
            sr[i], sr[j] = sr[j], sr[i]
            sc[i], sc[j] = sc[j], sc[i]
            updated = True
            break
        if not updated:
            return start_of


@nb.njit(cache=True)
def _grow(field, queue, head, tail, done, g, radius, indptr, indices, goals):  # pragma: no cover
    """Discover every cell within ``radius`` moves of goal ``g`` (its queue then lists them in
    order of distance, unless the search was finished wholesale)."""
    while not done[g] and head[g] < tail[g] and field[g, queue[g, head[g]]] - 1 < radius:
        _expand(field, queue, head, tail, done, g, indptr, indices, goals)


@nb.njit(cache=True)
def _candidate(field, queue, tail, done, g, k, c, starts, index_of):  # pragma: no cover
    """The next start (index) from position ``k`` that goal ``g`` reaches in fewer than ``c``
    moves, and the position after it; (-1, k) when there is none."""
    if not done[g]:
        while k < tail[g]:
            v = queue[g, k]
            k += 1
            if field[g, v] - 1 >= c:
                return -1, k
            if index_of[v] >= 0:
                return index_of[v], k
        return -1, k
    while k < starts.shape[0]:  # a search finished wholesale: every start, in index order
        s = k
        k += 1
        if 0 < field[g, starts[s]] <= c:
            return s, k
    return -1, k


@nb.njit(cache=True)
def _augment(field, queue, head, tail, done, starts, start_of, cost, indptr, indices, goals,
             budget, per_search):  # fmt: skip  # pragma: no cover - compiled
    """Lower the assignment's bottleneck to the optimum: for each goal at the bottleneck c, an
    alternating path of goal -> start pairs nearer than c that ends at the start it leaves (a
    matching's augmenting path in the graph of pairs nearer than c); none for some goal means
    no assignment has a bottleneck below c (Berge).  ``budget`` bounds the pairs looked at,
    ``per_search`` those of one search (a search that fails proves the bottleneck optimal, but
    may look at every pair: capping it trades that proof for time)."""
    n = goals.shape[0]
    index_of = -np.ones(field.shape[1], dtype=np.int64)
    for i in range(starts.shape[0]):
        index_of[starts[i]] = i
    owner = np.empty(n, dtype=np.int64)
    for g in range(n):
        owner[start_of[g]] = g
    seen = np.zeros(n, dtype=np.int64)
    stamp = 0
    sg = np.empty(n + 1, dtype=np.int64)  # the path: goals, their scan positions and starts
    sk = np.empty(n + 1, dtype=np.int64)
    ss = np.empty(n + 1, dtype=np.int64)
    looked = 0
    while looked < budget:
        c = cost.max()
        i = int(np.argmax(cost))
        if c <= 0:
            break
        freed = start_of[i]
        owner[freed] = -1
        stamp += 1
        seen[i] = stamp
        _grow(field, queue, head, tail, done, i, c - 1, indptr, indices, goals)
        top, sg[0], sk[0] = 0, i, 0
        found = False
        stop = min(budget, looked + per_search)
        while top >= 0 and looked < stop:
            g = sg[top]
            s, sk[top] = _candidate(field, queue, tail, done, g, sk[top], c, starts, index_of)
            looked += 1
            if s < 0:
                top -= 1
                continue
            h = owner[s]
            ss[top] = s
            if h == -1:
                found = True
                break
            if seen[h] == stamp:
                continue
            seen[h] = stamp
            _grow(field, queue, head, tail, done, h, c - 1, indptr, indices, goals)
            top += 1
            sg[top], sk[top] = h, 0
        if not found:
            owner[freed] = i
            break
        for lvl in range(top + 1):
            g, s = sg[lvl], ss[lvl]
            start_of[g] = s
            owner[s] = g
            cost[g] = _dist(field, queue, head, tail, done, g, starts[s], c, indptr, indices,
                            goals)  # fmt: skip
    return start_of


@nb.njit(cache=True)
def _next(field, queue, head, tail, done, g, v, indptr, indices, goals):  # pragma: no cover
    """The first neighbour of ``v`` nearer to goal ``g`` (``v`` itself when none is)."""
    inf = UNREACHABLE
    base = _dist(field, queue, head, tail, done, g, v, inf, indptr, indices, goals)
    for k in range(indptr[v], indptr[v + 1]):
        m = indices[k]
        if _dist(field, queue, head, tail, done, g, m, base, indptr, indices, goals) < base:
            return m
    return v


@nb.njit(cache=True)
def _deadlock(a, v_now, v_next, goal, goal_cell, occ_now, lazy, indptr, indices, chain, mark,
              stamp):  # fmt: skip  # pragma: no cover - compiled
    """TSWAP's rule 4: a cycle of robots each waiting on the next rotates their goals."""
    size = 0
    b = a
    while True:
        if v_now[b] == goal_cell[goal[b]] or v_next[b] != -1:
            return False
        field, queue, head, tail, done = lazy
        c = occ_now[_next(field, queue, head, tail, done, goal[b], v_now[b], indptr, indices,
                          goal_cell)]  # fmt: skip
        if c == -1:
            return False
        chain[size] = b
        mark[b] = stamp
        size += 1
        b = c
        if size > 1:
            if b == a:
                break
            if mark[b] == stamp:
                return False
    last = goal[chain[size - 1]]
    for i in range(size - 1, 0, -1):
        goal[chain[i]] = goal[chain[i - 1]]
    goal[chain[0]] = last
    return True


#: a robot's priority as one integer: times called (bits 40+), at its goal (bit 39), then the
#: higher index first (TSWAP's queue order); the low bits hold n - 1 - index
_ID_MASK = (1 << 39) - 1


@nb.njit(cache=True, inline="always")
def _key(called, at_goal, a, n):  # pragma: no cover - compiled
    return (called << 40) | (np.int64(1) << 39 if at_goal else 0) | (n - 1 - a)


@nb.njit(cache=True)
def _push(heap, size, key):  # pragma: no cover - compiled
    """Add ``key`` to the binary min-heap ``heap[:size]`` (grown when full)."""
    if size == heap.shape[0]:
        bigger = np.empty(2 * heap.shape[0], dtype=heap.dtype)
        bigger[:size] = heap[:size]
        heap = bigger
    i = size
    heap[i] = key
    while i > 0:
        parent = (i - 1) // 2
        if heap[parent] <= heap[i]:
            break
        heap[parent], heap[i] = heap[i], heap[parent]
        i = parent
    return heap, size + 1


@nb.njit(cache=True)
def _pop(heap, size):  # pragma: no cover - compiled
    """The smallest key of ``heap[:size]``, removed."""
    top = heap[0]
    size -= 1
    heap[0] = heap[size]
    i = 0
    while True:
        left = 2 * i + 1
        if left >= size:
            break
        child = left
        if left + 1 < size and heap[left + 1] < heap[left]:
            child = left + 1
        if heap[i] <= heap[child]:
            break
        heap[i], heap[child] = heap[child], heap[i]
        i = child
    return top, size


@nb.njit(cache=True)
def _tswap(lazy, goal_cell, starts, goal, indptr, indices, max_steps):  # pragma: no cover
    """The moves (TSWAP with its priority queue of robots): runs (N, T+1) and whether every
    robot reached a goal within ``max_steps``."""
    field, queue, head, tail, done = lazy
    n = starts.shape[0]
    n_cells = indptr.shape[0] - 1
    v_now = starts.copy()
    v_next = -np.ones(n, dtype=np.int64)
    called = np.zeros(n, dtype=np.int64)
    occ_now = -np.ones(n_cells, dtype=np.int64)
    occ_next = -np.ones(n_cells, dtype=np.int64)
    for i in range(n):
        occ_now[v_now[i]] = i
    chain = np.empty(n, dtype=np.int64)
    mark = np.zeros(n, dtype=np.int64)
    heap = np.empty(2 * n + 8, dtype=np.int64)
    stamp = 0
    steps = [starts.copy()]
    solved = True
    for i in range(n):
        solved = solved and v_now[i] == goal_cell[goal[i]]
    for _ in range(0 if solved else max_steps):
        size = 0
        for i in range(n):
            heap, size = _push(heap, size, _key(0, v_now[i] == goal_cell[goal[i]], i, n))
        while size > 0:
            entry, size = _pop(heap, size)
            a = n - 1 - (entry & _ID_MASK)
            if v_next[a] != -1:
                continue
            called[a] += 1
            if v_now[a] == goal_cell[goal[a]]:
                v_next[a] = v_now[a]
                occ_next[v_now[a]] = a
                continue
            u = _next(field, queue, head, tail, done, goal[a], v_now[a], indptr, indices,
                      goal_cell)  # fmt: skip
            b = occ_next[u]
            if b != -1:
                if v_next[b] == goal_cell[goal[b]]:
                    goal[a], goal[b] = goal[b], goal[a]
                v_next[a] = v_now[a]
                occ_next[v_now[a]] = a
                continue
            b = occ_now[u]
            if b == -1 or (v_now[b] == u and v_next[b] != -1):
                v_next[a] = u
                occ_next[u] = a
                continue
            if called[a] > n + 2:  # a guard: never loop forever on one step
                v_next[a] = v_now[a]
                occ_next[v_now[a]] = a
                continue
            heap, size = _push(heap, size, _key(called[a], v_now[a] == goal_cell[goal[a]], a, n))
            if b != -1 and v_now[b] == goal_cell[goal[b]]:
                goal[a], goal[b] = goal[b], goal[a]
            stamp += 1
            _deadlock(a, v_now, v_next, goal, goal_cell, occ_now, lazy, indptr, indices,
                      chain, mark, stamp)  # fmt: skip
        arrived = True
        for i in range(n):
            occ_next[v_next[i]] = -1
            if occ_now[v_now[i]] == i:
                occ_now[v_now[i]] = -1
            occ_now[v_next[i]] = i
            arrived = arrived and v_next[i] == goal_cell[goal[i]]
            v_now[i] = v_next[i]
            v_next[i] = -1
            called[i] = 0
        steps.append(v_now.copy())
        if arrived:
            solved = True
            break
    runs = np.empty((n, len(steps)), dtype=np.int64)
    for t in range(len(steps)):
        runs[:, t] = steps[t]
    return runs, solved


@dataclass(frozen=True)
class SwapResult:
    """A TSWAP plan: ``runs`` (N, T+1) cell numbers, whether every robot reached a goal, the
    assignment's bottleneck and sum (lower bounds of the makespan and of the sum of costs
    for the goals as assigned), and the phases' seconds."""

    runs: np.ndarray
    solved: bool
    assignment: str
    bottleneck: int
    assigned_sum: int
    seconds: dict[str, float]


@nb.njit(cache=True)
def _assigned(
    field, queue, head, tail, done, starts, start_of, indptr, indices, goals
):  # pragma: no cover  # noqa: E501
    out = np.empty(goals.shape[0], dtype=np.int64)
    for g in range(goals.shape[0]):
        s = starts[start_of[g]]
        out[g] = _dist(field, queue, head, tail, done, g, s, UNREACHABLE, indptr, indices, goals)
    return out


def _field_type(indptr: np.ndarray, indices: np.ndarray, goals: np.ndarray) -> Any:
    """int16 when every distance fits (twice one goal's eccentricity bounds the diameter of
    its part of the graph), else int32: half the memory the fields touch."""
    if len(goals) == 0:
        return np.int32
    probe = np.empty(int(indptr.shape[0] - 1), dtype=np.int32)
    _bfs(indptr, indices, int(goals[0]), probe)
    reach = probe[probe < UNREACHABLE]
    return np.int16 if 2 * int(reach.max()) + 2 < np.iinfo(np.int16).max else np.int32


def _lazy_state(
    n_cells: int, goals: np.ndarray, dtype: Any, queue_cells: int = QUEUE_CELLS
) -> tuple[np.ndarray, ...]:
    width = int(min(n_cells, max(queue_cells, 16)))
    field = np.zeros((len(goals), n_cells), dtype=dtype)  # calloc: pages mapped when touched
    queue = np.empty((len(goals), width), dtype=np.int32)
    head = np.zeros(len(goals), dtype=np.int64)
    tail = np.zeros(len(goals), dtype=np.int64)
    done = np.zeros(len(goals), dtype=np.bool_)
    _lazy_init(field, queue, head, tail, done, goals)
    return field, queue, head, tail, done


def _checked(starts: Any, goals: Any, assignment: str) -> tuple[np.ndarray, np.ndarray]:
    starts = np.asarray(starts, dtype=np.int64)
    goals = np.asarray(goals, dtype=np.int64)
    if len(np.unique(starts)) != len(starts) or len(np.unique(goals)) != len(goals):
        raise InputError("starts and goals must be distinct cells")
    if len(starts) != len(goals):
        raise InputError(f"{len(starts)} starts but {len(goals)} goals")
    if assignment not in ("greedy-swap", "bottleneck"):
        raise InputError(
            f"unknown assignment '{assignment}' (choose greedy-swap or bottleneck)",
            field="assignment",
        )
    return starts, goals


def tswap(
    indptr: np.ndarray,
    indices: np.ndarray,
    starts: np.ndarray,
    goals: np.ndarray,
    *,
    coords: np.ndarray | None = None,
    assignment: str = "greedy-swap",
    orders: int = 3,
    max_steps: int | None = None,
    queue_cells: int = QUEUE_CELLS,
    budget: int | None = None,
    field_type: Any = None,
) -> SwapResult:
    """Plan anonymous robots from ``starts`` to ``goals`` (cells of the graph in CSR form).

    Parameters
    ----------
    indptr, indices
        The cells' neighbours (CSR).
    starts, goals
        (N,) distinct cells each.
    coords
        (V, 2) integer grid coordinates (row, column) of the cells: their Manhattan distances
        skip most swaps the assignment's refinement tries (default: no such bound).
    assignment : {"greedy-swap", "bottleneck"}
        TSWAP's greedy assignment with its bottleneck refinement (``-m 5``), or that followed by
        augmenting paths among the pairs nearer than the bottleneck until none exists: the
        bottleneck-optimal assignment, unless ``budget`` pairs were looked at first (default
        :data:`PAIRS_PER_ROBOT` a robot); never a longer bottleneck than greedy-swap's.
    orders
        Move the team this many times, each time with the cells' neighbours in another order
        (which decides among equally short next cells), and keep the shortest makespan (then
        the smallest sum of costs): the moves are cheap next to the assignment.
    max_steps
        Give up after this many steps (default: 4 x the cells).
    field_type
        The distances' integer type (default: int16 when they fit, else int32).
    queue_cells
        The cells a goal's lazy search may hold before it is finished as a plain search (a
        memory bound: N x this many cells).

    Raises
    ------
    InputError
        For starts or goals that are not distinct, or a robot that can reach no goal.
    """
    starts, goals = _checked(starts, goals, assignment)
    n_cells = int(indptr.shape[0] - 1)
    ip, ix = indptr.astype(np.int64), indices.astype(np.int64)
    if coords is None:
        coords = np.zeros((n_cells, 2), dtype=np.int64)
    rows, cols = (np.ascontiguousarray(coords[:, k], dtype=np.int64) for k in (0, 1))
    times: dict[str, float] = {}
    t0 = time.perf_counter()
    dtype = _field_type(ip, ix, goals) if field_type is None else field_type
    lazy = _lazy_state(n_cells, goals, dtype, queue_cells)
    fd, qu, hd, tl, dn = lazy
    start_of = _greedy_swap(fd, qu, hd, tl, dn, starts, ip, ix, goals)
    if (start_of < 0).any():
        raise InputError("some goal can reach no robot (the grid is not connected)")
    start_of = _refine(fd, qu, hd, tl, dn, starts, start_of, rows, cols, ip, ix, goals)
    if assignment == "bottleneck":
        cost = _assigned(fd, qu, hd, tl, dn, starts, start_of, ip, ix, goals)
        looks = PAIRS_PER_ROBOT * len(goals) if budget is None else int(budget)
        per = SEARCH_PAIRS_PER_ROBOT * len(goals)
        start_of = _augment(fd, qu, hd, tl, dn, starts, start_of, cost, ip, ix, goals, looks, per)
    t1 = time.perf_counter()
    times["assignment_seconds"] = t1 - t0
    assigned = _assigned(fd, qu, hd, tl, dn, starts, start_of, ip, ix, goals)
    goal_of = np.empty(len(starts), dtype=np.int64)
    goal_of[start_of] = np.arange(len(goals))
    steps = 4 * n_cells if max_steps is None else int(max_steps)
    best_key: tuple[int, int, int] | None = None
    runs, solved = np.empty((0, 0), dtype=np.int64), False
    for k in range(max(1, orders)):
        r, ok = _tswap(lazy, goals, starts, goal_of.copy(), ip, _rotated(ip, ix, k), steps)
        key = (0 if ok else 1, int(r.shape[1]), _sum_of_costs(r))
        if best_key is None or key < best_key:
            best_key, runs, solved = key, np.asarray(r), bool(ok)
        if solved and runs.shape[1] - 1 <= int(assigned.max(initial=0)):
            break  # as short as the assignment allows: no order can do better
    times["moves_seconds"] = time.perf_counter() - t1
    return SwapResult(
        runs=runs,
        solved=solved,
        assignment=assignment,
        bottleneck=int(assigned.max()) if len(goals) else 0,
        assigned_sum=int(assigned.sum()),
        seconds=times,
    )


def _rotated(indptr: np.ndarray, indices: np.ndarray, k: int) -> np.ndarray:
    """The neighbour lists with each list rotated by ``k`` (k = 0: as given)."""
    if k == 0:
        return indices
    deg = np.diff(indptr)
    row = np.repeat(np.arange(len(deg)), deg)
    offset = np.arange(len(indices)) - indptr[row]
    out = np.empty_like(indices)
    out[indptr[row] + (offset - k) % deg[row]] = indices
    return out


def _sum_of_costs(runs: np.ndarray) -> int:
    """Every robot's last step off its final cell, summed (the MAPF sum of costs)."""
    moved = runs != runs[:, -1:]
    last = np.where(moved.any(axis=1), runs.shape[1] - np.argmax(moved[:, ::-1], axis=1), 0)
    return int(last.sum())


def csr_of(model: Any) -> tuple[np.ndarray, np.ndarray]:
    """The cells' neighbours of a team model (its transitions ``src -> dst``) in CSR form."""
    src = np.asarray(model.src, dtype=np.int64)
    dst = np.asarray(model.dst, dtype=np.int64)
    order = np.lexsort((dst, src))
    counts = np.bincount(src, minlength=model.n_places)
    indptr = np.concatenate(([0], np.cumsum(counts))).astype(np.int64)
    return indptr, dst[order]


@dataclass(frozen=True, kw_only=True)
class SwapStats(PlanStats):
    """The statistics of :func:`plan_swap` (besides the base blocks: ``net``, ``metrics`` with
    the moves and the makespan, ``seconds``, ``peak_memory_mb``).

    Parameters
    ----------
    collisions : str
        ``"hard"``: at most one robot a cell, no swaps (following allowed).
    assignment : str
        How the goals were assigned (``greedy-swap``, ``bottleneck``).
    assigned_bottleneck : int
        The longest distance from a robot to its assigned goal: no plan of these goals as
        assigned has a shorter makespan.
    assigned_sum : int
        The sum of those distances: a lower bound of the sum of costs, as assigned.
    sum_of_costs : int
        Every robot's last step off its goal, summed.
    orders : int
        The neighbour orders the moves were tried with.
    assignment_seconds, moves_seconds, check_seconds : float
        The phases' times.
    kernels_seconds : float
        Loading (or, the first time, compiling) the numba kernels, before the planner's clock
        starts (``seconds`` leaves it out, as a compiled program's start-up).
    verified : bool
        The conflict checker accepted the runs.
    """

    collisions: Collisions = "hard"
    assignment: str
    assigned_bottleneck: int
    assigned_sum: int
    sum_of_costs: int
    orders: int
    assignment_seconds: float
    moves_seconds: float
    check_seconds: float
    kernels_seconds: float
    verified: bool


_KERNELS_LOADED: set[tuple[str, str]] = set()


def load_kernels(field_type: Any = np.int16, assignment: str = "bottleneck") -> float:
    """Load the compiled kernels a plan with ``field_type`` distances and ``assignment`` runs
    (numba's cache; compiled the first time) by planning two robots on a tiny grid; the seconds
    it took (0 once loaded in this process)."""
    key = (np.dtype(field_type).name, assignment)
    if key in _KERNELS_LOADED:
        return 0.0
    from petriplan.petri.grid import Grid

    t0 = time.perf_counter()
    grid = Grid(np.ones((3, 3), dtype=bool))
    starts = np.array([0, 1])
    indptr, indices = csr_of(grid.team_model(starts))
    tswap(indptr, indices, starts, np.array([8, 7]), coords=grid.rows_cols, orders=2,
          assignment=assignment, field_type=field_type)  # fmt: skip
    _KERNELS_LOADED.add(key)
    return time.perf_counter() - t0


def plan_swap(
    model: Any,
    goals: np.ndarray,
    *,
    coords: np.ndarray | None = None,
    assignment: str = "bottleneck",
    orders: int = 3,
) -> Plan:
    """Plan a team model's robots (its ``robot_places``) to anonymous ``goals`` (cells) with
    :func:`tswap`, and check the runs (:func:`~petriplan.petri.conflicts.check_runs`).

    Returns
    -------
    Plan
        ``feasible`` (TSWAP proves no optimality) with the runs, or ``limit`` when the robots
        did not all arrive within the step cap.

    Raises
    ------
    InputError
        For goals that are not distinct or a graph in which some robot reaches no goal.
    InternalError
        When the checker finds a conflict (a bug).
    """
    from petriplan.planners.boolean.hard import peak_memory_mb
    from petriplan.planners.result import NetSize

    starts = np.asarray(model.robot_places, dtype=np.int64)
    goals = np.asarray(goals, dtype=np.int64)
    indptr, indices = csr_of(model)
    dtype = _field_type(indptr, indices, goals)
    kernels_seconds = load_kernels(dtype, assignment)
    t0 = time.perf_counter()
    res = tswap(
        indptr, indices, starts, goals, coords=coords, assignment=assignment, orders=orders,
        field_type=dtype,
    )  # fmt: skip
    t1 = time.perf_counter()
    verdict = check_runs(
        res.runs, n_cells=model.n_places, src=model.src, dst=model.dst, starts=starts,
        goals=goals if res.solved else None,
    )  # fmt: skip
    if not verdict.ok:
        raise InternalError(f"the TSWAP plan has conflicts: {verdict.summary()}")
    makespan = int(res.runs.shape[1] - 1)
    moves = int((res.runs[:, 1:] != res.runs[:, :-1]).sum())
    soc = _sum_of_costs(res.runs)
    stats = SwapStats(
        net=NetSize(places=model.n_places, transitions=model.n_transitions, robots=len(starts)),
        solve_seconds=t1 - t0,
        metrics=PlanMetrics(moves=moves, makespan=makespan),
        solved_by="TSWAP (target swapping)",
        seconds=time.perf_counter() - t0,
        peak_memory_mb=peak_memory_mb(),
        assignment=assignment,
        assigned_bottleneck=res.bottleneck,
        assigned_sum=res.assigned_sum,
        sum_of_costs=soc,
        orders=orders,
        assignment_seconds=res.seconds["assignment_seconds"],
        moves_seconds=res.seconds["moves_seconds"],
        check_seconds=time.perf_counter() - t1,
        kernels_seconds=kernels_seconds,
        verified=True,
    )
    if not res.solved:
        return Plan(
            PlanStatus.LIMIT,
            f"TSWAP stopped after {makespan} steps before every robot reached a goal",
            "tswap",
            stats=stats,
        )
    gap = makespan - res.bottleneck
    return Plan(
        PlanStatus.FEASIBLE,
        f"TSWAP plan: makespan {makespan} ({gap} above the assignment's bottleneck "
        f"{res.bottleneck}), sum of costs {soc}; no conflict",
        "tswap",
        k=makespan,
        runs=res.runs,
        objective=float(soc),
        stats=stats,
    )
