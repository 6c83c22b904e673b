"""Min-cost flow on sparse networks: primal-dual successive shortest paths, compiled with numba.

The stage-expanded and time-expanded networks of the team Petri net (see
:mod:`petriplan.planners.teams.tapf`) have network constraint matrices, so their LP relaxation is
integral (total unimodularity) and a combinatorial algorithm finds the same optimum with integer
arithmetic, far faster than a general LP solver on these sizes (hundreds of thousands of arcs).

Algorithm (Ford and Fulkerson's primal-dual method): keep node potentials ``pi`` with
non-negative reduced costs ``c(u, v) + pi(u) - pi(v)`` on every residual arc; each *phase* runs
Dijkstra on the reduced costs from the source (stopping at the sink), raises the potentials by
the distances (capped at the sink's), and then saturates the zero-reduced-cost ("admissible")
subnetwork by depth-first augmenting sweeps (current-arc pointers, dead ends and the path on the
stack kept per sweep, so zero-cost cycles are harmless; sweeps repeat until one finds no path).
Every flow it holds is a minimum-cost flow of its value; when the demand is met or the sink is
cut off, the result is optimal, and the final potentials are the certificate
(:func:`check_optimality`).  Costs must be non-negative integers.

The solver works in slices of phases so that a deadline is honoured between slices.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar, cast

import numpy as np
import numpy.typing as npt
import scipy.sparse as sp

from petriplan.errors import InputError

_njit: Any
try:  # numba is a declared dependency; the pure-Python fallback is only for broken installs
    import numba

    _njit = numba.njit(cache=True, nogil=True)
except ImportError:  # pragma: no cover
    _njit = None

_F = TypeVar("_F", bound=Callable[..., Any])


def _jit(f: _F) -> _F:
    """``f`` compiled by numba (``njit``, cached), or ``f`` itself without numba."""
    return f if _njit is None else cast(_F, _njit(f))


#: an int64 array (arcs, nodes, flows)
IntArray = npt.NDArray[np.int64]
#: a uint8 array of flags
_Flags = npt.NDArray[np.uint8]
#: Dijkstra's work arrays: distances, settled flags, heap keys, heap values
_Dijkstra = tuple[IntArray, _Flags, IntArray, IntArray]
#: the sweeps' work arrays: current arcs, stamps, dead ends, on-stack flags, stack, path arcs
_Sweep = tuple[IntArray, IntArray, IntArray, _Flags, IntArray, IntArray]
#: "no path": larger than any distance
INF = 1 << 60

__all__ = [
    "IntArray",
    "Network",
    "FlowResult",
    "min_cost_flow",
    "max_flow",
    "max_flow_from",
    "check_optimality",
]


@dataclass(frozen=True, eq=False)
class Network:
    """A directed network: arc ``a`` goes ``tail[a] -> head[a]`` with ``capacity[a]`` and
    ``cost[a]`` (non-negative integers).

    Raises
    ------
    InputError
        When the arrays differ in length, an arc names a node outside ``range(n_nodes)``, or a
        cost or capacity is negative.
    """

    n_nodes: int
    tail: IntArray
    head: IntArray
    capacity: IntArray
    cost: IntArray

    def __post_init__(self) -> None:
        m = len(self.tail)
        for name in ("head", "capacity", "cost"):
            if len(getattr(self, name)) != m:
                raise InputError(f"{name} has {len(getattr(self, name))} entries for {m} arcs")
        if m and (
            min(self.tail.min(), self.head.min()) < 0
            or max(self.tail.max(), self.head.max()) >= self.n_nodes
        ):
            raise InputError("an arc names a node outside the network")
        if m and (self.cost.min() < 0 or self.capacity.min() < 0):
            raise InputError("costs and capacities must be non-negative")

    @property
    def n_arcs(self) -> int:
        return int(len(self.tail))


@dataclass(frozen=True, eq=False)
class FlowResult:
    """A flow found by :func:`min_cost_flow`, with its value, cost and dual certificate."""

    flow: IntArray  # (arcs,) int64
    value: int
    cost: int
    #: the demand was met, or no more flow can reach the sink (then ``value`` is the max flow)
    finished: bool
    phases: int
    seconds: float
    potentials: IntArray  # (nodes,) the dual certificate


@_jit
def _push(hk: IntArray, hv: IntArray, size: int, key: np.int64, val: np.int64) -> int:
    i = size
    hk[i] = key
    hv[i] = val
    while i > 0:
        p = (i - 1) >> 1
        if hk[p] <= hk[i]:
            break
        hk[p], hk[i] = hk[i], hk[p]
        hv[p], hv[i] = hv[i], hv[p]
        i = p
    return size + 1


@_jit
def _pop(hk: IntArray, hv: IntArray, size: int) -> tuple[np.int64, np.int64, int]:
    key = hk[0]
    val = hv[0]
    size -= 1
    hk[0] = hk[size]
    hv[0] = hv[size]
    i = 0
    while True:
        c = 2 * i + 1
        if c >= size:
            break
        if c + 1 < size and hk[c + 1] < hk[c]:
            c += 1
        if hk[i] <= hk[c]:
            break
        hk[c], hk[i] = hk[i], hk[c]
        hv[c], hv[i] = hv[i], hv[c]
        i = c
    return key, val, size


@_jit
def _dijkstra(
    start: IntArray,
    head: IntArray,
    rcap: IntArray,
    rcost: IntArray,
    pi: IntArray,
    source: int,
    sink: int,
    work: _Dijkstra,
) -> np.int64:
    """Shortest reduced-cost distances from ``source`` into ``work.dist`` (settled nodes marked
    in ``work.done``), stopping at ``sink``; returns the sink's distance (``INF`` when cut off)."""
    dist, done, hk, hv = work
    for v in range(dist.shape[0]):
        dist[v] = INF
        done[v] = 0
    dist[source] = 0
    size = _push(hk, hv, 0, np.int64(0), np.int64(source))
    big_d: np.int64 = np.int64(INF)
    while size > 0:
        d, u, size = _pop(hk, hv, size)
        if done[u]:
            continue
        done[u] = 1
        if u == sink:
            big_d = d
            break
        pu = pi[u]
        for a in range(start[u], start[u + 1]):
            if rcap[a] > 0:
                v = head[a]
                if done[v]:
                    continue
                nd = d + rcost[a] + pu - pi[v]
                if nd < dist[v]:
                    dist[v] = nd
                    size = _push(hk, hv, size, nd, np.int64(v))
    return big_d


@_jit
def _admissible_path(
    start: IntArray,
    head: IntArray,
    rcap: IntArray,
    rcost: IntArray,
    pi: IntArray,
    source: int,
    sink: int,
    sweep: int,
    work: _Sweep,
) -> int:
    """Depth-first search for a ``source -> sink`` path of admissible arcs (residual, zero
    reduced cost) within the current sweep: its arcs go to ``work.arcs[:depth]`` and ``depth``
    is returned, or -1 when the sweep has no path left.  Current-arc pointers and dead ends
    persist for the sweep."""
    cur, stamp, dead, onstack, stack, arcs = work
    if stamp[source] != sweep:
        stamp[source] = sweep
        cur[source] = start[source]
    if dead[source] == sweep:
        return -1
    depth = 0
    stack[0] = source
    onstack[source] = 1
    while depth >= 0:
        u = stack[depth]
        if u == sink:
            return depth
        moved = False
        while cur[u] < start[u + 1]:
            a = cur[u]
            v = head[a]
            if (
                rcap[a] > 0
                and dead[v] != sweep
                and onstack[v] == 0
                and rcost[a] + pi[u] - pi[v] == 0
            ):
                if stamp[v] != sweep:
                    stamp[v] = sweep
                    cur[v] = start[v]
                arcs[depth] = a
                depth += 1
                stack[depth] = v
                onstack[v] = 1
                moved = True
                break
            cur[u] += 1
        if not moved:
            dead[u] = sweep
            onstack[u] = 0
            depth -= 1
            if depth >= 0:
                cur[stack[depth]] += 1
    return -1


@_jit
def _augment(
    rcap: IntArray, rev: IntArray, demand: int, flow: int, depth: int, work: _Sweep
) -> int:
    """Push the bottleneck (at most ``demand - flow``) along the path in ``work.arcs[:depth]``,
    clear the path from the stack marks; returns the new flow value."""
    onstack, stack, arcs = work[3], work[4], work[5]
    b = demand - flow
    for i in range(depth):
        if rcap[arcs[i]] < b:
            b = rcap[arcs[i]]
    for i in range(depth):
        a = arcs[i]
        rcap[a] -= b
        rcap[rev[a]] += b
    for i in range(depth + 1):
        onstack[stack[i]] = 0
    return flow + b


@_jit
def _saturate(
    start: IntArray,
    head: IntArray,
    rcap: IntArray,
    rcost: IntArray,
    rev: IntArray,
    pi: IntArray,
    source: int,
    sink: int,
    demand: int,
    flow: int,
    sweep: int,
    work: _Sweep,
) -> tuple[int, int]:
    """Saturate the admissible subnetwork by depth-first sweeps; sweeps repeat until one finds
    no path (reverse arcs opened by a sweep's augmentations are seen by the next one).  Returns
    ``(flow, sweep)``."""
    while flow < demand:
        sweep += 1
        augmented = False
        while flow < demand:
            depth = _admissible_path(start, head, rcap, rcost, pi, source, sink, sweep, work)
            if depth < 0:
                break
            flow = _augment(rcap, rev, demand, flow, depth, work)
            augmented = True
        if not augmented:
            break
    return flow, sweep


@_jit
def _phases(
    start: IntArray,
    head: IntArray,
    rcap: IntArray,
    rcost: IntArray,
    rev: IntArray,
    pi: IntArray,
    source: int,
    sink: int,
    demand: int,
    flow: int,
    max_phases: int,
) -> tuple[int, int, bool]:
    """Run up to ``max_phases`` primal-dual phases; returns ``(flow, phases, finished)``.

    A phase: Dijkstra on the reduced costs, the potentials raised by the distances (capped at
    the sink's), then the admissible subnetwork saturated."""
    n = start.shape[0] - 1
    m = head.shape[0]
    dijkstra = (
        np.empty(n, np.int64),
        np.zeros(n, np.uint8),
        np.empty(m + 1, np.int64),
        np.empty(m + 1, np.int64),
    )
    sweeps = (
        np.empty(n, np.int64),
        np.zeros(n, np.int64),
        np.zeros(n, np.int64),
        np.zeros(n, np.uint8),
        np.empty(n + 1, np.int64),
        np.empty(n + 1, np.int64),
    )
    dist, done = dijkstra[0], dijkstra[1]
    sweep = 0
    phases = 0
    while flow < demand and phases < max_phases:
        big_d = _dijkstra(start, head, rcap, rcost, pi, source, sink, dijkstra)
        if big_d == INF:
            return flow, phases, True
        phases += 1
        for v in range(n):
            pi[v] += dist[v] if done[v] else big_d
        flow, sweep = _saturate(
            start, head, rcap, rcost, rev, pi, source, sink, demand, flow, sweep, sweeps
        )
    return flow, phases, flow >= demand


def _residual(
    net: Network,
) -> tuple[IntArray, IntArray, IntArray, IntArray, IntArray, IntArray]:
    """Residual arcs grouped by tail: ``(start, head, rcap, rcost, rev, position)`` where
    ``position[a]`` is where arc ``a``'s forward residual arc went."""
    m = net.n_arcs
    tail = np.asarray(net.tail, dtype=np.int64)
    head = np.asarray(net.head, dtype=np.int64)
    rt = np.concatenate([tail, head])
    order = np.argsort(rt, kind="stable")
    position = np.empty(2 * m, dtype=np.int64)
    position[order] = np.arange(2 * m)
    partner = np.concatenate([np.arange(m, 2 * m), np.arange(m)])
    rev = position[partner[order]]
    start = np.zeros(net.n_nodes + 1, dtype=np.int64)
    np.cumsum(np.bincount(rt, minlength=net.n_nodes), out=start[1:])
    rhead = np.concatenate([head, tail])[order]
    cap = np.asarray(net.capacity, dtype=np.int64)
    rcap = np.concatenate([cap, np.zeros(m, dtype=np.int64)])[order]
    cost = np.asarray(net.cost, dtype=np.int64)
    rcost = np.concatenate([cost, -cost])[order]
    return start, rhead, rcap, rcost, rev, position[:m]


def min_cost_flow(
    net: Network,
    source: int,
    sink: int,
    demand: int,
    *,
    deadline: float | None = None,
    phases_per_slice: int = 8,
) -> FlowResult:
    """A minimum-cost flow of value ``demand`` from ``source`` to ``sink`` (or the largest value
    that fits, with ``finished=True``).  ``deadline`` (a ``time.perf_counter()`` value) stops
    between slices of phases: then ``finished`` is False and the flow is a min-cost flow of a
    smaller value."""
    t0 = time.perf_counter()
    start, head, rcap, rcost, rev, pos = _residual(net)
    pi = np.zeros(net.n_nodes, dtype=np.int64)
    flow = 0
    phases = 0
    finished = demand <= 0
    while not finished:
        flow, done_phases, finished = _phases(
            start, head, rcap, rcost, rev, pi, source, sink, demand, flow, phases_per_slice
        )
        phases += done_phases
        if deadline is not None and time.perf_counter() > deadline and not finished:
            break
    arc_flow = np.asarray(net.capacity, dtype=np.int64) - rcap[pos]
    cost = int(np.asarray(net.cost, dtype=np.int64) @ arc_flow)
    return FlowResult(
        arc_flow, int(flow), cost, bool(finished), phases, time.perf_counter() - t0, pi
    )


def max_flow_from(
    net: Network, source: int, sink: int, initial_flow: IntArray, demand: int | None = None
) -> tuple[int, IntArray]:
    """A maximum flow (up to ``demand``), augmenting from a feasible ``initial_flow`` (for
    instance a smaller network's flow carried over): ``(value, flow per arc)``.  Costs are
    ignored.  An :class:`InputError` when ``initial_flow`` exceeds a capacity or is not
    conserved."""
    f = np.asarray(initial_flow, dtype=np.int64)
    cap = np.asarray(net.capacity, dtype=np.int64)
    if f.shape != cap.shape or (f < 0).any() or (f > cap).any():
        raise InputError("the initial flow does not fit the capacities")
    bal = np.bincount(net.head, f, net.n_nodes) - np.bincount(net.tail, f, net.n_nodes)
    inner = np.ones(net.n_nodes, dtype=bool)
    inner[[source, sink]] = False
    if (bal[inner] != 0).any():
        raise InputError("the initial flow is not conserved")
    value = int(bal[sink])
    free = Network(
        net.n_nodes, net.tail, net.head, net.capacity, np.zeros(net.n_arcs, dtype=np.int64)
    )
    start, head, rcap, rcost, rev, pos = _residual(free)
    rcap[pos] = cap - f
    rcap[rev[pos]] = f
    pi = np.zeros(net.n_nodes, dtype=np.int64)
    want = int(cap.sum()) if demand is None else int(demand)
    finished = value >= want
    while not finished:
        value, _, finished = _phases(
            start, head, rcap, rcost, rev, pi, source, sink, want, value, 8
        )
    return int(value), cap - rcap[pos]


def check_optimality(net: Network, result: FlowResult) -> bool:
    """True when the potentials certify the flow: capacities hold and every residual arc has a
    non-negative reduced cost (so no cheaper flow of the same value exists)."""
    f = result.flow
    cap = np.asarray(net.capacity, dtype=np.int64)
    if (f < 0).any() or (f > cap).any():
        return False
    rc = (
        np.asarray(net.cost, dtype=np.int64)
        + result.potentials[net.tail]
        - result.potentials[net.head]
    )
    forward_ok = (rc >= 0) | (f == cap)
    backward_ok = (rc <= 0) | (f == 0)
    return bool(forward_ok.all() and backward_ok.all())


def max_flow(net: Network, source: int, sink: int) -> tuple[int, IntArray]:
    """``(value, flow per arc)`` of a maximum flow (scipy's Dinic).  Arcs must join distinct
    node pairs (no parallel arcs: an :class:`InputError`)."""
    from scipy.sparse.csgraph import maximum_flow

    n = net.n_nodes
    tail = np.asarray(net.tail, dtype=np.int64)
    head = np.asarray(net.head, dtype=np.int64)
    g = sp.csr_matrix((np.asarray(net.capacity, dtype=np.int32), (tail, head)), shape=(n, n))
    if g.nnz != net.n_arcs:
        raise InputError("parallel arcs: max_flow needs one arc per node pair")
    res = maximum_flow(g, int(source), int(sink), method="dinic")
    fl = res.flow.tocsr()
    fl.sort_indices()
    # look each arc up in the flow matrix (same sparsity, plus reverse entries)
    rows = np.repeat(np.arange(n), np.diff(fl.indptr))
    keys = rows * n + fl.indices.astype(np.int64)
    want = tail * n + head
    at = np.searchsorted(keys, want)
    at = np.minimum(at, len(keys) - 1) if len(keys) else at
    arc_flow = np.zeros(net.n_arcs, dtype=np.int64)
    if len(keys):
        hit = keys[at] == want
        arc_flow[hit] = np.maximum(fl.data[at[hit]], 0)
    return int(res.flow_value), arc_flow
