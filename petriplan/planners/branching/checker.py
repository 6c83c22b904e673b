"""The model checker: CTL by the labelling algorithm, CTL* by labelling innermost state
subformulas first, and the witnesses and counterexamples of its answers.

**CTL** (Clarke, Emerson & Sistla 1986).  Every subformula is labelled once, children first,
with the set of states where it holds, from three primitives (all the others reduce to them):

* ``EX f``: the predecessors of f's states (one sparse product);
* ``E[f U g]``: a backward breadth-first search from g's states through f's states;
* ``EG f``: the states of f in a non-trivial strongly connected component of the relation
  restricted to f, then a backward search through f from them.

``EF f = E[true U f]``, ``E[f R g] = E[g U (f & g)] | EG g``, ``AX f = !EX !f``,
``AF f = !EG !f``, ``AG f = !EF !f``, ``A[f U g] = !(E[!g U (!f & !g)] | EG !g)``,
``A[f R g] = !E[!f U !g]``.  Each primitive is linear in ``|K|`` (states plus edges), so the
whole check is ``O(|K| x |f|)``.

**CTL*** (Emerson & Lei 1987).  A quantified subformula that is not CTL-shaped, ``E phi``, is
labelled after every state formula inside it: those become atoms and ``phi`` an LTL formula
over them, labelled by the product with its Büchi automaton
(:mod:`petriplan.planners.branching.star`); ``A phi = !E !phi``.  Cost ``|K| x 2^O(|phi|)``
per path formula.

**Evidence.**  An existential formula that holds has a *witness*: a run from the state
(a lasso of K states) on which its path formula holds (a finite path for ``EX``, ``EF``,
``E[U]``, extended by any run; a lasso for ``EG`` and CTL*'s ``E phi``).  A universal formula
that does not hold has a *counterexample*: a witness of the negation (``AG f`` fails: a run to a
state of ``!f``).  A Boolean combination gives the evidence of the part that decides it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from petriplan.errors import InputError, InternalError
from petriplan.planners.branching.kripke import (
    Kripke,
    Lasso,
    backward_reach,
    nontrivial_scc,
    path_to,
)
from petriplan.planners.branching.star import PathProduct, path_product
from petriplan.spec.ctl import QUANTIFIERS, Ctl, is_ctl_node, negated

__all__ = ["Evidence", "Labelling", "check", "any_run", "dual"]

_TRUE = Ctl("true")


def _E(path: Ctl) -> Ctl:
    return Ctl("E", (path,))


def _and(*a: Ctl) -> Ctl:
    return Ctl("and", tuple(a))


def dual(t: Ctl) -> Ctl:
    """The existential formula whose witness is a counterexample of the universal ``t``
    (``A phi`` -> ``E !phi``, pushed into the CTL operators' duals)."""
    if t.op != "A":
        raise InternalError("a dual asked for a formula that is not universal")
    p = t.args[0]
    if is_ctl_node(t):
        f = p.args
        if p.op == "X":
            return _E(Ctl("X", (negated(f[0]),)))
        if p.op == "F":
            return _E(Ctl("G", (negated(f[0]),)))
        if p.op == "G":
            return _E(Ctl("F", (negated(f[0]),)))
        if p.op == "R":  # !(f R g) = !f U !g
            return _E(Ctl("U", (negated(f[0]), negated(f[1]))))
    return _E(negated(p))


@dataclass(frozen=True)
class Evidence:
    """A run that shows why a formula holds or fails at the initial state.

    Attributes
    ----------
    kind : {"witness", "counterexample"}
        A witness of an existential part that holds, or a counterexample of a universal part
        that fails (a witness of its negation).
    formula : Ctl
        The existential formula ``E phi`` the run is a witness of (for a counterexample: the
        negation of the universal part, ``E !phi``).
    lasso : Lasso
        The run, from the initial state.
    """

    kind: str
    formula: Ctl
    lasso: Lasso

    @property
    def path(self) -> Ctl:
        """The path formula that holds on the run."""
        return self.formula.args[0]


def any_run(k: Kripke, s: int) -> Lasso:
    """A run from ``s``: a self-loop when the state has one (the robots stop), else the first
    successor each time, until a state repeats."""
    seen: dict[int, int] = {}
    run: list[int] = []
    while s not in seen:
        seen[s] = len(run)
        run.append(s)
        succ = k.successors(s)
        s = s if k.has_edge(s, s) else int(succ[0])
    return Lasso(tuple(run), seen[s])


def _then(path: list[int], cont: Lasso) -> Lasso:
    """The finite ``path`` (its last state is where ``cont`` starts) followed by ``cont``."""
    return Lasso(tuple(path[:-1]) + cont.states, len(path) - 1 + cont.loop)


class Labelling:
    """The states of a Kripke structure where each subformula holds, computed once each.

    Parameters
    ----------
    k : Kripke
        The structure; its propositions are the formula's regions.
    """

    def __init__(self, k: Kripke):
        self.k = k
        self.memo: dict[Ctl, np.ndarray] = {}
        self.products: dict[Ctl, PathProduct] = {}
        self.product_nodes = 0

    def sat(self, t: Ctl) -> np.ndarray:
        """(S,) bool: the states where state formula ``t`` holds."""
        got = self.memo.get(t)
        if got is None:
            got = self.memo[t] = self._compute(t)
            got.setflags(write=False)
        return got

    def _compute(self, t: Ctl) -> np.ndarray:
        op, a = t.op, t.args
        n = self.k.n_states
        if op == "ap":
            return self.k.holds(t.name or "")
        if op in ("true", "false"):
            return np.full(n, op == "true")
        if op == "not":
            return ~self.sat(a[0])
        if op == "and":
            return np.logical_and.reduce([self.sat(x) for x in a])
        if op == "or":
            return np.logical_or.reduce([self.sat(x) for x in a])
        if op == "->":
            return ~self.sat(a[0]) | self.sat(a[1])
        if op == "<->":
            return self.sat(a[0]) == self.sat(a[1])
        if op == "A" and is_ctl_node(t) and a[0].op == "U":  # linear, without an automaton
            f, g = (negated(x) for x in a[0].args)
            return ~((self._eu(g, _and(f, g)) >= 0) | self._eg(g)[0])
        if op == "A":
            return ~self.sat(dual(t))
        if op == "E":
            return self._exists(t)
        raise InputError(f"the temporal operator {op} is not under a path quantifier")

    def _exists(self, t: Ctl) -> np.ndarray:
        p = t.args[0]
        if not is_ctl_node(t):
            if not _has_path_op(p):
                return self.sat(p)  # E of a state formula is that formula
            return self._product(p).holds
        f = p.args
        if p.op == "X":
            return self.k.graph.matrix @ self.sat(f[0]).astype(np.int32) > 0
        if p.op == "F":
            return self._eu(_TRUE, f[0]) >= 0
        if p.op == "U":
            return self._eu(f[0], f[1]) >= 0
        if p.op == "G":
            return self._eg(f[0])[0]
        # E[f R g] = E[g U (f & g)] | EG g
        return (self._eu(f[1], _and(f[0], f[1])) >= 0) | self._eg(f[1])[0]

    def _eu(self, f: Ctl, g: Ctl) -> np.ndarray:
        """Distances to g's states through f's states (-1: E[f U g] fails)."""
        return backward_reach(self.k.graph, self.sat(g), self.sat(f))

    def _eg(self, f: Ctl) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """EG f's states, the non-trivial components of f's states and their numbering."""
        inside = self.sat(f)
        cyclic, comp = nontrivial_scc(self.k.graph, inside)
        return backward_reach(self.k.graph, cyclic, inside) >= 0, cyclic, comp

    def _product(self, p: Ctl) -> PathProduct:
        got = self.products.get(p)
        if got is None:
            got = self.products[p] = path_product(self.k, p, self.sat)
            self.product_nodes += got.n_nodes
        return got

    # ---------------------------------------------------------------------------------------
    # evidence

    def evidence(self, t: Ctl, s: int | None = None) -> Evidence | None:
        """The run that shows why ``t`` holds or fails at ``s`` (default: the initial state):
        a witness of the existential part that makes it hold, or a counterexample of the
        universal part that makes it fail; None when the deciding part has no run to show
        (a proposition, a universal formula that holds, an existential one that fails)."""
        s = self.k.initial if s is None else s
        return self._explain(t, s, bool(self.sat(t)[s]))

    def _explain(self, t: Ctl, s: int, value: bool) -> Evidence | None:
        op = t.op
        if op == "not":
            return self._explain(t.args[0], s, not value)
        if op in ("and", "or"):
            deciding = [a for a in t.args if bool(self.sat(a)[s]) == value]
            if (op == "and") == value:  # every part decides: the first that has a run
                deciding = list(t.args)
            for a in deciding:
                ev = self._explain(a, s, value)
                if ev is not None:
                    return ev
            return None
        if op == "->":
            return self._explain(Ctl("or", (negated(t.args[0]), t.args[1])), s, value)
        if op == "<->":
            x, y = t.args
            both = Ctl("or", (_and(x, y), _and(negated(x), negated(y))))
            return self._explain(both, s, value)
        if op == "E" and value:
            return Evidence("witness", t, self.witness(t, s))
        if op == "A" and not value:
            d = dual(t)
            return Evidence("counterexample", d, self.witness(d, s))
        return None

    def witness(self, t: Ctl, s: int) -> Lasso:
        """A run from ``s`` on which the path formula of ``E``-formula ``t`` holds (``t`` must
        hold at ``s``)."""
        if not self.sat(t)[s]:
            raise InternalError("a witness asked for a formula that does not hold")
        p = t.args[0]
        k = self.k
        if not is_ctl_node(t):
            if not _has_path_op(p):
                return any_run(k, s)
            return self._product(p).witness(s)
        f = p.args
        if p.op == "X":
            nxt = [int(v) for v in k.successors(s) if self.sat(f[0])[v]][0]
            return _then([s, nxt], any_run(k, nxt))
        if p.op in ("F", "U"):
            before, goal = (_TRUE, f[0]) if p.op == "F" else (f[0], f[1])
            return self._until_path(before, goal, s)
        if p.op == "G":
            return self._eg_lasso(f[0], s)
        if self._eu(f[1], _and(f[0], f[1]))[s] >= 0:  # R: g until f & g, or g forever
            return self._until_path(f[1], _and(f[0], f[1]), s)
        return self._eg_lasso(f[1], s)

    def _until_path(self, f: Ctl, g: Ctl, s: int) -> Lasso:
        dist = self._eu(f, g)
        path = [s]
        while dist[path[-1]] > 0:
            here = path[-1]
            path.append(next(int(v) for v in self.k.successors(here) if dist[v] == dist[here] - 1))
        return _then(path, any_run(self.k, path[-1]))

    def _eg_lasso(self, f: Ctl, s: int) -> Lasso:
        eg, cyclic, comp = self._eg(f)
        g = self.k.graph
        head = [s] if cyclic[s] else path_to(g, s, cyclic, eg)
        c = head[-1]
        goal = np.zeros(self.k.n_states, dtype=bool)
        goal[c] = True
        loop = path_to(g, c, goal, comp == comp[c])
        return Lasso(tuple(head[:-1] + loop[:-1]), len(head) - 1)


def _has_path_op(t: Ctl) -> bool:
    """Does ``t`` have a temporal operator outside every quantifier?"""
    if t.op in ("X", "F", "G", "U", "R"):
        return True
    if t.op in QUANTIFIERS:
        return False
    return any(_has_path_op(a) for a in t.args)


def check(k: Kripke, t: Ctl) -> tuple[bool, Evidence | None, Labelling]:
    """Does state formula ``t`` hold at ``k``'s initial state?  Also its evidence
    (:meth:`Labelling.evidence`) and the labelling (every subformula's states)."""
    lab = Labelling(k)
    holds = bool(lab.sat(t)[k.initial])
    return holds, lab.evidence(t), lab
