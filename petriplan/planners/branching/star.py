"""CTL*'s existential path formulas ``E phi`` on a Kripke structure, through Spot.

``phi`` is a path formula whose state subformulas have been labelled already (innermost
first, :mod:`petriplan.planners.branching.checker`): each maximal state subformula that holds a
quantifier becomes a fresh atom, and so does every region, so ``phi`` is an LTL formula over
atoms whose truth at every state is known.  Spot translates it into a state-based Büchi
automaton ``B`` (``translate(f, "BA", "sbacc")``, of ``2^O(|phi|)`` states); the product
``K x B`` has the nodes ``(s, q)`` and the edges ``(s, q) -> (s', q')`` for ``s -> s'`` in K
and ``q -L(s)-> q'`` in B (B reads the letter of the state it leaves).  ``E phi`` holds at s
exactly when ``(s, q0)`` reaches a cycle through an accepting node: the non-trivial strongly
connected components with an accepting node, then a backward search.  Time and space
``O(|K| x |B|)``, so ``|K| x 2^O(|phi|)`` per path formula.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from petriplan.errors import InternalError
from petriplan.planners.branching.kripke import (
    Graph,
    Kripke,
    Lasso,
    backward_reach,
    nontrivial_scc,
    path_to,
)
from petriplan.spec.automata import Automaton, from_spot
from petriplan.spec.ctl import QUANTIFIERS, Ctl
from petriplan.spec.ltl import require_spot

__all__ = ["PathProduct", "path_product", "spot_text"]


def _atoms(phi: Ctl) -> list[Ctl]:
    """The maximal subformulas of ``phi`` that become atoms: regions and quantified state
    formulas (in order of first appearance)."""
    out: list[Ctl] = []

    def walk(t: Ctl) -> None:
        if t.op == "ap" or t.op in QUANTIFIERS:
            if t not in out:
                out.append(t)
            return
        for a in t.args:
            walk(a)

    walk(phi)
    return out


def spot_text(phi: Ctl, atoms: list[Ctl]) -> str:
    """Spot's text of the path formula ``phi``, atom i written ``"a{i}"``."""
    if phi in atoms:
        return f'"a{atoms.index(phi)}"'
    op = phi.op
    if op in ("true", "false"):
        return op
    args = [spot_text(a, atoms) for a in phi.args]
    if op == "not":
        return f"!({args[0]})"
    if op in ("X", "F", "G"):
        return f"{op}({args[0]})"
    sym = {"and": "&", "or": "|", "->": "->", "<->": "<->", "U": "U", "R": "R"}.get(op)
    if sym is None:
        raise InternalError(f"unexpected operator {op} in a path formula")
    return "(" + f" {sym} ".join(f"({a})" for a in args) + ")"


@dataclass(frozen=True, eq=False)
class PathProduct:
    """``K x B`` for one path formula: where ``E phi`` holds, and its witnesses.

    Attributes
    ----------
    holds : (S,) bool array
        The states of K where ``E phi`` holds.
    automaton : Automaton
        Spot's Büchi automaton of ``phi`` over the atoms.
    graph : Graph
        The product (node ``s * Q + q``).
    fair : (S*Q,) bool array
        The nodes that reach a cycle through an accepting node.
    good : (S*Q,) bool array
        The accepting nodes in non-trivial components (where witnesses loop).
    component : (S*Q,) int64 array
        The strongly connected component of every fair node.
    """

    holds: np.ndarray
    automaton: Automaton
    graph: Graph
    fair: np.ndarray
    good: np.ndarray
    component: np.ndarray

    @property
    def n_nodes(self) -> int:
        return self.graph.n_nodes

    def witness(self, s: int) -> Lasso:
        """A run of K from ``s`` satisfying ``phi`` (``holds[s]`` must be true)."""
        Q = self.automaton.n_states
        start = s * Q + self.automaton.initial
        if not self.fair[start]:
            raise InternalError("a witness asked for where the path formula has none")
        prefix = [start] if self.good[start] else path_to(self.graph, start, self.good, self.fair)
        c = prefix[-1]
        same = self.component == self.component[c]
        goal = np.zeros(self.n_nodes, dtype=bool)
        goal[c] = True
        cycle = path_to(self.graph, c, goal, same)  # [c, ..., c]
        nodes = prefix[:-1] + cycle[:-1]
        return Lasso(tuple(int(v) // Q for v in nodes), len(prefix) - 1)


def path_product(k: Kripke, phi: Ctl, sat: Callable[[Ctl], np.ndarray]) -> PathProduct:
    """Label ``E phi`` on ``k`` (module docstring); ``sat(t)`` gives the states where each
    atom ``t`` (a region or a quantified state formula inside ``phi``) holds."""
    spot = require_spot()
    atoms = _atoms(phi)
    if len(atoms) > 62:
        raise InternalError("a path formula with more than 62 atoms")
    letters = np.zeros(k.n_states, dtype=np.int64)
    for i, a in enumerate(atoms):
        letters |= sat(a).astype(np.int64) << i
    f = spot.formula(spot_text(phi, atoms))
    aut = from_spot(
        spot.translate(f, "BA", "sbacc"),
        tuple(f"a{i}" for i in range(len(atoms))),
        kind="ltl",
        source=str(f),
        stutter_invariant=False,
        cosafe=False,
    )
    Q = aut.n_states
    src_k = np.repeat(np.arange(k.n_states, dtype=np.int64), np.diff(k.indptr))
    dst_k = k.indices
    rows, cols = [], []
    for e in aut.edges:
        on = e.guard.holds_many(letters)[src_k]
        rows.append(src_k[on] * Q + e.src)
        cols.append(dst_k[on] * Q + e.dst)
    n = k.n_states * Q
    r = np.concatenate(rows) if rows else np.zeros(0, dtype=np.int64)
    c = np.concatenate(cols) if cols else np.zeros(0, dtype=np.int64)
    g = Graph.of_edges(n, r, c)
    everywhere = np.ones(n, dtype=bool)
    cyclic, comp = nontrivial_scc(g, everywhere)
    accepting = aut.accepting_mask[np.arange(n) % Q]
    good = cyclic & accepting
    fair = backward_reach(g, good, everywhere) >= 0
    holds = fair[np.arange(k.n_states) * Q + aut.initial]
    return PathProduct(holds, aut, g, fair, good, comp)
