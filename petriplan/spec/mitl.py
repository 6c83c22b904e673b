"""Metric interval temporal logic (MITL) over the team's continuous clock: the syntax tree.

A mission such as ``F[0,60] Depot & G[0,300] !Y2 & F (Y1 & G[0,10] Y1)`` is judged on the
plan's timed trajectories (seconds).  Atoms are region names (a region holds at an instant when
at least one robot is in it, as for the other temporal missions; ``Y1@NAME`` for a robot or a
type of the team).  Intervals are closed, ``[a, b]`` with ``0 <= a <= b``; ``b`` may be
``inf`` (written ``[a,inf)`` or ``[a,oo)``), and an operator without an interval is unbounded,
``[0, inf)``.

This module holds the tree and the structural helpers that the parser, the verifier
(:mod:`petriplan.verify.mitl`) and the planner (:mod:`petriplan.planners.timed`) share.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TypeAlias

INF = math.inf


@dataclass(frozen=True)
class Interval:
    """A closed time interval ``[lo, hi]`` in seconds; ``hi`` may be ``inf``."""

    lo: float = 0.0
    hi: float = INF

    @property
    def bounded(self) -> bool:
        return math.isfinite(self.hi)

    def text(self) -> str:
        if self.lo == 0.0 and self.hi == INF:
            return ""
        hi = "inf)" if self.hi == INF else f"{self.hi:g}]"
        return f"[{self.lo:g},{hi}"


@dataclass(frozen=True)
class Const:
    """``true`` or ``false``."""

    value: bool


@dataclass(frozen=True)
class Atom:
    """A region (or ``Y1@NAME``) occupied by at least one robot (of ``NAME``)."""

    name: str


@dataclass(frozen=True)
class Not:
    child: Mitl


@dataclass(frozen=True)
class And:
    children: tuple[Mitl, ...]


@dataclass(frozen=True)
class Or:
    children: tuple[Mitl, ...]


@dataclass(frozen=True)
class Eventually:
    """``F[a,b] child``: child holds at some instant of ``[t + a, t + b]``."""

    interval: Interval
    child: Mitl


@dataclass(frozen=True)
class Always:
    """``G[a,b] child``: child holds at every instant of ``[t + a, t + b]``."""

    interval: Interval
    child: Mitl


@dataclass(frozen=True)
class Until:
    """``left U[a,b] right``: right holds at some ``t' in [t + a, t + b]`` and left at every
    instant of ``[t, t')`` (the strict, non-matching until of Maler and Nickovic)."""

    interval: Interval
    left: Mitl
    right: Mitl


Mitl: TypeAlias = Const | Atom | Not | And | Or | Eventually | Always | Until


@dataclass(frozen=True)
class MitlFormula:
    """A parsed MITL mission: its text, its tree and the atoms it names (in order)."""

    text: str
    tree: Mitl
    propositions: tuple[str, ...]


def atoms(t: Mitl) -> tuple[str, ...]:
    """The atoms of ``t``, each once, in the order they first appear."""
    out: list[str] = []

    def walk(x: Mitl) -> None:
        if isinstance(x, Atom):
            if x.name not in out:
                out.append(x.name)
        elif isinstance(x, Not):
            walk(x.child)
        elif isinstance(x, (And, Or)):
            for c in x.children:
                walk(c)
        elif isinstance(x, (Eventually, Always)):
            walk(x.child)
        elif isinstance(x, Until):
            walk(x.left)
            walk(x.right)

    walk(t)
    return tuple(out)


def horizon(t: Mitl) -> float:
    """How far past an instant the value of ``t`` at that instant looks (seconds): the sum of
    the interval ends along the deepest branch; ``inf`` with an unbounded operator."""
    if isinstance(t, (Const, Atom)):
        return 0.0
    if isinstance(t, Not):
        return horizon(t.child)
    if isinstance(t, (And, Or)):
        return max((horizon(c) for c in t.children), default=0.0)
    if isinstance(t, (Eventually, Always)):
        return t.interval.hi + horizon(t.child)
    return t.interval.hi + max(horizon(t.left), horizon(t.right))


def nnf(t: Mitl, negate: bool = False) -> Mitl:
    """``t`` (or ``!t``) in negation normal form: negations pushed down to the atoms
    (``!F[a,b] p`` is ``G[a,b] !p``), except above an ``Until``: the tree has no release
    operator, so ``!(p U[a,b] q)`` stays a ``Not`` over the ``Until`` (whose operands are in
    negation normal form)."""
    if isinstance(t, Const):
        return Const(t.value != negate)
    if isinstance(t, Atom):
        return Not(t) if negate else t
    if isinstance(t, Not):
        return nnf(t.child, not negate)
    if isinstance(t, And):
        kids = tuple(nnf(c, negate) for c in t.children)
        return Or(kids) if negate else And(kids)
    if isinstance(t, Or):
        kids = tuple(nnf(c, negate) for c in t.children)
        return And(kids) if negate else Or(kids)
    if isinstance(t, Eventually):
        child = nnf(t.child, negate)
        return Always(t.interval, child) if negate else Eventually(t.interval, child)
    if isinstance(t, Always):
        child = nnf(t.child, negate)
        return Eventually(t.interval, child) if negate else Always(t.interval, child)
    inner = Until(t.interval, nnf(t.left), nnf(t.right))
    return Not(inner) if negate else inner


def format_mitl(t: Mitl) -> str:
    """``t`` written back in the parser's syntax, fully parenthesised where needed."""
    if isinstance(t, Const):
        return "true" if t.value else "false"
    if isinstance(t, Atom):
        return t.name if t.name.replace("_", "").replace("@", "").isalnum() else f'"{t.name}"'
    if isinstance(t, Not):
        return f"!{_wrapped(t.child)}"
    if isinstance(t, And):
        return " & ".join(_wrapped(c) for c in t.children)
    if isinstance(t, Or):
        return " | ".join(_wrapped(c) for c in t.children)
    if isinstance(t, Eventually):
        return f"F{t.interval.text()} {_wrapped(t.child)}"
    if isinstance(t, Always):
        return f"G{t.interval.text()} {_wrapped(t.child)}"
    return f"{_wrapped(t.left)} U{t.interval.text()} {_wrapped(t.right)}"


def _wrapped(t: Mitl) -> str:
    text = format_mitl(t)
    return f"({text})" if isinstance(t, (And, Or, Until)) else text
