"""Turning a total firing count into robot walks (flow decomposition on the team net).

The team net is a state machine: every transition moves one token from one place to another.
An integer firing count vector ``sigma`` with ``m_f = m_0 + C sigma >= 0`` is a flow from the
tokens of ``m_0`` to those of ``m_f``.  Closing it into a circulation (a source feeding every
start token, every end token feeding a sink, the sink feeding the source) makes every connected
component Eulerian; an Euler circuit through the source, cut at the source, is one walk per
robot that uses every firing exactly once.  Firings on a component that holds no token (an
*empty cycle*) cannot be realised by any robot: then there is no decomposition.  This is the
constructive side of the seed's Remark on state machines (the state equation is sufficient for
reachability when no firing lies on an empty cycle).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from petriplan.errors import InputError, InternalError
from petriplan.petri.team import TeamModel

IntArray = npt.NDArray[np.int64]

__all__ = ["decompose_flow", "empty_cycles", "robot_walks", "runs_from_walks"]


def decompose_flow(model: TeamModel, sigma: np.ndarray) -> list[list[int]] | None:
    """One walk of places per robot (in robot order) using every firing of ``sigma`` once, or
    ``None`` when some firings lie on cycles that no robot reaches (see :func:`empty_cycles`)."""
    walks, leftover = _decompose(model, sigma)
    return None if leftover else walks


def robot_walks(model: TeamModel, sigma: np.ndarray) -> tuple[list[list[int]], list[IntArray]]:
    """``(walks, empty)``: one walk per robot using every firing that some robot can make, and
    the place sets of the firings left on empty cycles (which no robot makes)."""
    return _decompose(model, sigma)


def empty_cycles(model: TeamModel, sigma: np.ndarray) -> list[IntArray]:
    """The place sets of the firings no robot can make: connected components of the firings
    left over by the decomposition (empty when ``sigma`` decomposes)."""
    return _decompose(model, sigma)[1]


def _decompose(model: TeamModel, sigma: np.ndarray) -> tuple[list[list[int]], list[IntArray]]:
    s = np.asarray(sigma, dtype=np.int64)
    if (s < 0).any():
        raise InputError("negative firing counts")
    P = model.n_places
    m_f = model.m0 + (model.C @ s).astype(np.int64)
    if (m_f < 0).any():
        raise InputError("the firings leave a place with a negative token count")
    SRC, SNK = P, P + 1
    # adjacency lists of edge targets with multiplicities expanded
    out: list[list[int]] = [[] for _ in range(P + 2)]
    for t in np.flatnonzero(s):
        out[int(model.src[t])].extend([int(model.dst[t])] * int(s[t]))
    for p in np.flatnonzero(model.m0):
        out[SRC].extend([int(p)] * int(model.m0[p]))
    for p in np.flatnonzero(m_f):
        out[int(p)].extend([SNK] * int(m_f[p]))
    out[SNK].extend([SRC] * int(model.m0.sum()))
    total = sum(len(o) for o in out)
    # Hierholzer from the source
    ptr = [0] * (P + 2)
    stack = [SRC]
    circuit: list[int] = []
    while stack:
        v = stack[-1]
        if ptr[v] < len(out[v]):
            stack.append(out[v][ptr[v]])
            ptr[v] += 1
        else:
            circuit.append(stack.pop())
    circuit.reverse()
    leftover = _leftover_components(out, ptr, P) if len(circuit) - 1 != total else []
    walks: list[list[int]] = []
    current: list[int] | None = None
    for v in circuit:
        if v == SRC:
            current = []
        elif v == SNK:
            if current is not None:
                walks.append(current)
            current = None
        elif current is not None:
            current.append(v)
    # assign walks to robots by start place
    by_start: dict[int, list[list[int]]] = {}
    for w in walks:
        by_start.setdefault(w[0], []).append(w)
    result: list[list[int]] = []
    for p in model.robot_places:
        pool = by_start.get(int(p))
        if not pool:  # pragma: no cover - the circuit starts one walk per start token
            raise InternalError("a robot without a walk")
        result.append(pool.pop())
    return result, leftover


def _leftover_components(out: list[list[int]], ptr: list[int], P: int) -> list[IntArray]:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    rows, cols = [], []
    for v in range(P):
        for w in out[v][ptr[v] :]:
            if w < P:
                rows.append(v)
                cols.append(w)
    if not rows:
        return []
    g = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(P, P))
    _, comp = connected_components(g, directed=False)
    touched = np.unique(np.r_[rows, cols])
    return [touched[comp[touched] == c] for c in np.unique(comp[touched])]


def runs_from_walks(walks: list[list[int]], k: int | None = None) -> np.ndarray:
    """Synchronised runs (N, k+1): every robot makes one move a step, then waits at its end."""
    longest = max((len(w) - 1 for w in walks), default=0)
    k = max(longest, 1) if k is None else k
    if longest > k:
        raise InputError(f"a walk of {longest} moves does not fit in {k} steps")
    runs = np.empty((len(walks), k + 1), dtype=np.int64)
    for r, w in enumerate(walks):
        runs[r, : len(w)] = w
        runs[r, len(w) :] = w[-1]
    return runs
