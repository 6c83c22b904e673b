"""Checking a CTL / CTL* witness or counterexample run apart from the model checker.

A run (a lasso of the team's Kripke structure) is judged three ways:

1. **A legal run of K**: it starts at the initial state, every step is an edge of K, and its
   robot runs are legal: every robot stays or moves along a transition of the net, at most
   one robot changes its letter per step, a lasso's cycle brings every robot back.
2. **Its path formula on its word**: the path formula of the evidence (``phi`` for a witness
   of ``E phi``, ``!phi`` for a counterexample of ``A phi``) is evaluated on the lasso, its
   nested state subformulas labelled again by a *reference* labelling written apart from the
   checker's (set-based fixpoints: ``EX`` a preimage, ``E[f U g]`` a least fixpoint, ``EG`` a
   greatest fixpoint; only CTL*'s non-CTL path formulas nested inside reuse the checker's
   automaton product).
3. **The continuous trajectories** (a quantifier-free, stutter-invariant path formula, the
   whole team): :func:`petriplan.verify.temporal.verify_timed` against the LTL formula.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from petriplan.planners.branching.checker import Labelling, dual
from petriplan.planners.branching.kripke import Kripke, Lasso
from petriplan.planners.branching.team import TeamKripke
from petriplan.spec.ctl import QUANTIFIERS, Ctl, is_ctl_node
from petriplan.spec.ltl import Ltl

__all__ = [
    "CtlVerdict",
    "ReferenceLabelling",
    "evaluate_path",
    "run_problems",
    "robot_run_problems",
    "to_ltl",
]


@dataclass(frozen=True)
class CtlVerdict:
    """The judgement of a run: ``ok`` when no problem was found; ``checks`` says what was
    checked, ``problems`` what failed."""

    ok: bool
    checks: tuple[str, ...]
    problems: tuple[str, ...]

    def summary(self) -> str:
        """One line."""
        if self.ok:
            return "the run checks out: " + "; ".join(self.checks)
        return "the run FAILS: " + "; ".join(self.problems)


class ReferenceLabelling:
    """Set-based fixpoint labelling of state formulas (the textbook definitions, no search)."""

    def __init__(self, k: Kripke):
        self.k = k
        self.src = np.repeat(np.arange(k.n_states), np.diff(k.indptr))
        self.memo: dict[Ctl, np.ndarray] = {}
        self.checker = Labelling(k)  # for CTL*'s non-CTL path formulas only

    def pre(self, x: np.ndarray) -> np.ndarray:
        """States with some successor in ``x``."""
        out = np.zeros(self.k.n_states, dtype=bool)
        out[self.src[x[self.k.indices]]] = True
        return out

    def sat(self, t: Ctl) -> np.ndarray:
        """(S,) bool: where ``t`` holds."""
        got = self.memo.get(t)
        if got is None:
            got = self.memo[t] = self._compute(t)
        return got

    def _compute(self, t: Ctl) -> np.ndarray:
        op, a = t.op, t.args
        if op == "ap":
            return self.k.holds(t.name or "")
        if op in ("true", "false"):
            return np.full(self.k.n_states, op == "true")
        if op == "not":
            return ~self.sat(a[0])
        if op in ("and", "or"):
            parts = [self.sat(x) for x in a]
            return np.logical_and.reduce(parts) if op == "and" else np.logical_or.reduce(parts)
        if op == "->":
            return ~self.sat(a[0]) | self.sat(a[1])
        if op == "<->":
            return self.sat(a[0]) == self.sat(a[1])
        if op == "A":
            return ~self.sat(dual(t))
        if op != "E":
            raise ValueError(f"not a state formula: {t}")
        if not is_ctl_node(t):
            return self.checker.sat(t)
        p = t.args[0]
        f = [self.sat(x) for x in p.args]
        if p.op == "X":
            return self.pre(f[0])
        if p.op == "F":
            return self.lfp(np.ones_like(f[0]), f[0])
        if p.op == "U":
            return self.lfp(f[0], f[1])
        if p.op == "G":
            return self.gfp(f[0])
        return self.lfp(f[1], f[0] & f[1]) | self.gfp(f[1])  # E[f R g]

    def lfp(self, f: np.ndarray, g: np.ndarray) -> np.ndarray:
        """E[f U g]: Z = g | (f & EX Z), from Z = {}."""
        z = np.zeros_like(g)
        while True:
            nz = g | (f & self.pre(z))
            if np.array_equal(nz, z):
                return z
            z = nz

    def gfp(self, f: np.ndarray) -> np.ndarray:
        """EG f: Z = f & EX Z, from Z = all."""
        z = np.ones_like(f)
        while True:
            nz = f & self.pre(z)
            if np.array_equal(nz, z):
                return z
            z = nz


def evaluate_path(path: Ctl, lasso: Lasso, state_sat: Callable[[Ctl], np.ndarray]) -> bool:
    """Does the path formula ``path`` hold on the run ``lasso``?  Its state subformulas (the
    regions and the quantified ones) are read from ``state_sat`` at the run's states; the
    temporal operators are evaluated on the lasso's positions (fixpoints over them)."""
    pos = np.asarray(lasso.states, dtype=np.int64)
    succ = lasso.successor_index()
    n = len(pos)

    def fix(a: np.ndarray, b: np.ndarray, until: bool) -> np.ndarray:
        r = np.zeros(n, dtype=bool) if until else np.ones(n, dtype=bool)
        for _ in range(n + 2):
            new = (b | (a & r[succ])) if until else (b & (a | r[succ]))
            if np.array_equal(new, r):
                break
            r = new
        return r

    def ev(t: Ctl) -> np.ndarray:
        op = t.op
        if op == "ap" or op in QUANTIFIERS:
            return np.asarray(state_sat(t))[pos]
        if op in ("true", "false"):
            return np.full(n, op == "true")
        a = [ev(x) for x in t.args]
        if op == "not":
            return ~a[0]
        if op == "and":
            return np.logical_and.reduce(a)
        if op == "or":
            return np.logical_or.reduce(a)
        if op == "->":
            return ~a[0] | a[1]
        if op == "<->":
            return a[0] == a[1]
        if op == "X":
            return a[0][succ]
        if op == "F":
            return fix(np.ones(n, dtype=bool), a[0], True)
        if op == "G":
            return fix(np.zeros(n, dtype=bool), a[0], False)
        if op == "U":
            return fix(a[0], a[1], True)
        if op == "R":  # f R g: g & (f | X (f R g))
            return fix(a[0], a[1], False)
        raise ValueError(f"unknown operator {op}")

    return bool(ev(path)[0])


def run_problems(k: Kripke, lasso: Lasso) -> list[str]:
    """What makes ``lasso`` no run of ``k`` from its initial state (empty: it is one)."""
    out = []
    states = lasso.states
    if any(not 0 <= s < k.n_states for s in states):
        return ["the run names states that the structure does not have"]
    if states[0] != k.initial:
        out.append(f"the run starts at state {states[0]}, not at the initial state {k.initial}")
    steps = list(zip(states[:-1], states[1:], strict=True)) + [(states[-1], states[lasso.loop])]
    for i, (a, b) in enumerate(steps):
        if not k.has_edge(a, b):
            out.append(f"step {i + 1} ({a} -> {b}) is not a transition of the structure")
            break
    return out


def robot_run_problems(
    team: TeamKripke, runs: np.ndarray, cycle_runs: np.ndarray | None
) -> list[str]:
    """What makes the robots' runs (places) illegal: a move along no transition, two robots
    changing letters in one step, a start that is not the robot's, a cycle that does not close."""
    model, cell = team.model, team.letters.cell
    moves = set(zip(model.src.tolist(), model.dst.tolist(), strict=True))
    out = []
    if not np.array_equal(runs[:, 0], np.asarray(model.robot_places)):
        out.append("the run does not start at the robots' starts")
    parts = [("prefix", runs)] + ([("cycle", cycle_runs)] if cycle_runs is not None else [])
    for name, r in parts:
        for i in range(1, r.shape[1]):
            a, b = r[:, i - 1], r[:, i]
            bad = [j for j in range(len(a)) if a[j] != b[j] and (int(a[j]), int(b[j])) not in moves]
            if bad:
                out.append(f"{name} step {i}: robot {bad[0]} moves between non-adjacent cells")
            if int((cell[a] != cell[b]).sum()) > 1:
                out.append(f"{name} step {i}: more than one robot changes its letter")
    if cycle_runs is not None and not (
        np.array_equal(cycle_runs[:, 0], runs[:, -1])
        and np.array_equal(cycle_runs[:, -1], cycle_runs[:, 0])
    ):
        out.append("the cycle does not start and end where the prefix ends")
    return out


def to_ltl(t: Ctl) -> Ltl:
    """The quantifier-free path formula ``t`` as an LTL tree (:mod:`petriplan.spec.ltl`)."""
    if t.op in QUANTIFIERS:
        raise ValueError("a quantified formula is not LTL")
    if t.op == "ap":
        return Ltl("ap", name=t.name)
    if t.op in ("true", "false"):
        return Ltl(t.op)
    return Ltl(t.op, tuple(to_ltl(a) for a in t.args))
