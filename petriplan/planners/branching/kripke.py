"""Kripke structures: states, a total successor relation in CSR form, labels as bit masks over
propositions, an initial state; and lassos, the runs that witnesses and counterexamples are.

Graph helpers here are linear in the part of the graph they touch: a backward search
(:func:`backward_reach`) visits every edge into the states it reaches once, and the
non-trivial strongly connected components come from ``scipy.sparse.csgraph`` (Tarjan / Pearce,
linear).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from petriplan.errors import InputError, InternalError

__all__ = [
    "Graph",
    "Kripke",
    "Lasso",
    "kripke_from_edges",
    "backward_reach",
    "nontrivial_scc",
    "path_to",
]


@dataclass(frozen=True, eq=False)
class Graph:
    """A directed graph in CSR form: the successors of node v are
    ``indices[indptr[v]:indptr[v+1]]`` (sorted)."""

    indptr: np.ndarray
    indices: np.ndarray

    @property
    def n_nodes(self) -> int:
        return len(self.indptr) - 1

    def successors(self, v: int) -> np.ndarray:
        """The successors of node ``v``."""
        return self.indices[self.indptr[v] : self.indptr[v + 1]]

    @cached_property
    def matrix(self) -> sp.csr_matrix:
        """The relation as an (n, n) boolean CSR matrix."""
        data = np.ones(len(self.indices), dtype=bool)
        return sp.csr_matrix((data, self.indices, self.indptr), shape=(self.n_nodes,) * 2)

    @cached_property
    def predecessors(self) -> tuple[np.ndarray, np.ndarray]:
        """``(indptr, indices)`` of the reversed relation."""
        t = self.matrix.T.tocsr()
        t.sort_indices()
        return t.indptr.astype(np.int64), t.indices.astype(np.int64)

    @staticmethod
    def of_edges(n: int, src: np.ndarray, dst: np.ndarray) -> Graph:
        """The graph of ``n`` nodes with edges ``src[i] -> dst[i]`` (duplicates merged)."""
        m = sp.csr_matrix(
            (np.ones(len(src), dtype=bool), (np.asarray(src, np.int64), np.asarray(dst, np.int64))),
            shape=(n, n),
        )
        m.sum_duplicates()
        m.sort_indices()
        return Graph(m.indptr.astype(np.int64), m.indices.astype(np.int64))


@dataclass(frozen=True, eq=False)
class Kripke:
    """A Kripke structure.

    Attributes
    ----------
    propositions : tuple of str
        Bit g of a label is ``propositions[g]``.
    labels : (S,) int64 array
        Every state's label.
    indptr, indices : int64 arrays
        The successors of state s are ``indices[indptr[s]:indptr[s+1]]`` (sorted, distinct).
    initial : int
        The initial state.

    Raises
    ------
    InputError
        A state without a successor (the relation must be total), an edge or an initial state
        outside the states, or arrays of the wrong shape.
    """

    propositions: tuple[str, ...]
    labels: np.ndarray
    indptr: np.ndarray
    indices: np.ndarray
    initial: int = 0

    def __post_init__(self) -> None:
        n = len(self.labels)
        if self.indptr.shape != (n + 1,) or self.indptr[0] != 0:
            raise InputError("`indptr` must have one entry per state plus one, from 0")
        if self.indptr[-1] != len(self.indices) or (np.diff(self.indptr) < 0).any():
            raise InputError("`indptr` must be non-decreasing and end at the edges' count")
        if len(self.indices) and (self.indices.min() < 0 or self.indices.max() >= n):
            raise InputError("an edge leads outside the states")
        if not 0 <= self.initial < n:
            raise InputError("the initial state is not a state")
        dead = np.flatnonzero(np.diff(self.indptr) == 0)
        if len(dead):
            raise InputError(f"state {int(dead[0])} has no successor (the relation is not total)")

    @property
    def n_states(self) -> int:
        return len(self.labels)

    @property
    def n_edges(self) -> int:
        return len(self.indices)

    @cached_property
    def graph(self) -> Graph:
        """The successor relation as a :class:`Graph`."""
        return Graph(self.indptr, self.indices)

    def successors(self, s: int) -> np.ndarray:
        """The successors of state ``s``."""
        return self.indices[self.indptr[s] : self.indptr[s + 1]]

    def has_edge(self, a: int, b: int) -> bool:
        """Is ``a -> b`` an edge?"""
        succ = self.successors(a)
        i = int(np.searchsorted(succ, b))
        return i < len(succ) and int(succ[i]) == b

    def holds(self, name: str) -> np.ndarray:
        """(S,) bool: where proposition ``name`` holds (InputError for an unknown one)."""
        if name not in self.propositions:
            raise InputError(
                f"unknown proposition '{name}' (the structure has: "
                f"{', '.join(self.propositions) or 'none'})"
            )
        g = self.propositions.index(name)
        return (self.labels >> g) & 1 == 1


def kripke_from_edges(
    propositions: tuple[str, ...],
    labels: np.ndarray,
    src: np.ndarray,
    dst: np.ndarray,
    initial: int = 0,
) -> Kripke:
    """A :class:`Kripke` structure from edge lists (duplicates merged)."""
    labels = np.asarray(labels, dtype=np.int64)
    n = len(labels)
    g = Graph.of_edges(n, src, dst)
    return Kripke(propositions, labels, g.indptr, g.indices, initial)


@dataclass(frozen=True)
class Lasso:
    """An infinite run ``states[:loop] . (states[loop:])^omega`` of a Kripke structure.

    ``states[-1] -> states[loop]`` closes the cycle.
    """

    states: tuple[int, ...]
    loop: int

    def __post_init__(self) -> None:
        if not self.states or not 0 <= self.loop < len(self.states):
            raise InputError("a lasso needs states and a loop index among them")

    @property
    def prefix(self) -> tuple[int, ...]:
        return self.states[: self.loop]

    @property
    def cycle(self) -> tuple[int, ...]:
        return self.states[self.loop :]

    def successor_index(self) -> np.ndarray:
        """(len(states),) the position after each position of the run."""
        n = len(self.states)
        return np.r_[np.arange(1, n), self.loop].astype(np.int64)


def _gather(indptr: np.ndarray, indices: np.ndarray, nodes: np.ndarray) -> np.ndarray:
    """The neighbours of ``nodes`` (concatenated), in time linear in their number."""
    starts, ends = indptr[nodes], indptr[nodes + 1]
    counts = ends - starts
    total = int(counts.sum())
    if total == 0:
        return np.zeros(0, dtype=np.int64)
    offsets = np.repeat(starts - np.r_[0, np.cumsum(counts)[:-1]], counts)
    return indices[np.arange(total) + offsets]


def backward_reach(g: Graph, targets: np.ndarray, through: np.ndarray) -> np.ndarray:
    """(S,) int64: the number of steps from each state to ``targets`` along states of
    ``through`` (-1: none), by a breadth-first search over predecessors: the states of
    ``E[through U targets]`` are those with a distance >= 0 (each edge is looked at once)."""
    pptr, pidx = g.predecessors
    dist = np.full(g.n_nodes, -1, dtype=np.int64)
    frontier = np.flatnonzero(targets)
    dist[frontier] = 0
    level = 0
    while len(frontier):
        level += 1
        pre = np.unique(_gather(pptr, pidx, frontier))
        pre = pre[(dist[pre] < 0) & through[pre]]
        dist[pre] = level
        frontier = pre
    return dist


def nontrivial_scc(g: Graph, inside: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(S,) bool: the states of ``inside`` in a strongly connected component of the relation
    restricted to ``inside`` that has a cycle (more than one state, or a self-loop), and (S,)
    int64 the component of every state of ``inside`` (-1 elsewhere)."""
    idx = np.flatnonzero(inside)
    comp_of = np.full(g.n_nodes, -1, dtype=np.int64)
    if not len(idx):
        return np.zeros(g.n_nodes, dtype=bool), comp_of
    sub = g.matrix[idx][:, idx].tocsr()
    ncomp, comp = connected_components(sub, directed=True, connection="strong")
    size = np.bincount(comp, minlength=ncomp)
    loop = np.zeros(ncomp, dtype=bool)
    coo = sub.tocoo()
    self_loop = coo.row == coo.col
    loop[comp[coo.row[self_loop]]] = True
    out = np.zeros(g.n_nodes, dtype=bool)
    out[idx] = (size[comp] > 1) | loop[comp]
    comp_of[idx] = comp
    return out, comp_of


def path_to(g: Graph, start: int, goal: np.ndarray, inside: np.ndarray | None = None) -> list[int]:
    """A shortest path ``[start, ..., g]`` with ``g`` in ``goal``, its states after ``start``
    in ``inside`` (None: any), at least one step long (breadth-first search).

    Raises
    ------
    InternalError
        When there is none (the caller knows there is one).
    """
    parent = {start: -1}
    queue = deque([start])
    ok = np.ones(g.n_nodes, dtype=bool) if inside is None else inside
    while queue:
        s = queue.popleft()
        for t in g.successors(s).tolist():
            if goal[t]:
                out = [t, s]
                while parent[out[-1]] != -1:
                    out.append(parent[out[-1]])
                return out[::-1]
            if ok[t] and t not in parent:
                parent[t] = s
                queue.append(t)
    raise InternalError("no path where the labelling says there is one")
