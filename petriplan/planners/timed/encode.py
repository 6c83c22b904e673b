"""The MILP encoding of a MITL formula on the planner's grid.

For every subformula ``phi`` of the negation normal form and every step ``t = 0..T`` a column
``z[phi, t]`` in ``[0, 1]`` means "``phi`` holds at EVERY instant of the unit interval
``[t, t + 1]``" (``t = T``: of ``[T, inf)``, where every robot waits).  Every row only bounds
a ``z`` from above by what implies it, so ``z > 0`` always implies that the subformula holds
(continuous columns suffice: ``z`` of an ``or`` is at most the sum of its children's, of an
``and`` at most each child's); only the ``z`` of a negated atom is binary, since
``possible + N z <= N`` keeps every robot out of the region only when ``z = 1``.  The root is
fixed to 1 at step 0.  In steps, with ``A = a / dt`` and ``B = b / dt``:

- atom ``R``: ``z[t] <= robots surely in R during [t, t + 1]`` (their segment's cell is in R);
- ``!R``: ``robots possibly in R during [t, t + 1] <= N (1 - z[t])`` (at a midpoint instant the
  robot is in both cells);
- ``F[a,b] p``: ``z[t] <= sum of z_p[u]`` for ``u`` in ``[t + ceil A, t + floor B]``;
- ``G[a,b] p``: ``z[t] <= z_p[u]`` for ``u`` in ``[t + floor A, t + ceil B]``;
- ``p U[a,b] q`` (b finite): ``q`` at the instant ``u`` (``z_q[u - 1]`` or ``z_q[u]``) for ``u``
  in ``[t + 1 + ceil A, t + floor B]`` with ``p`` on the unit intervals ``t .. u - 1`` (a chain
  of columns ``P[t, u] <= z_p[t], P[t + 1, u]``), or ``q`` on ``[t, t + 1]`` when ``a = 0``, or
  ``q`` from the horizon on with ``p`` on ``t .. T`` when ``t + B >= T``;
- ``p U q`` (unbounded): ``z[t] <= z_q[t] + m[t]``, ``m[t] <= z_p[t]``, ``m[t] <= z[t + 1]``;
  ``p U[a,inf) q`` is ``G[0,a] p & G[a,a] (p U q)`` on the grid.

Indices past ``T`` read as ``T``; unbounded windows end at ``T``.  A negated until has no
encoding here (the tree has no release operator): :class:`InputError` names it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InputError, InternalError
from petriplan.solve import MilpProblem
from petriplan.spec.mitl import (
    INF,
    Always,
    And,
    Atom,
    Const,
    Eventually,
    Interval,
    Mitl,
    Not,
    Or,
    Until,
    format_mitl,
    subterms,
)

__all__ = ["AtomRows", "MilpBuilder", "TooLarge", "encode_formula", "subformulas"]

#: tolerance of ``a / dt`` rounding (a bound that is a whole number of steps up to round-off)
STEP_TOL = 1e-9


class TooLarge(Exception):
    """A MILP would exceed the size cap (``needed`` variables at least)."""

    def __init__(self, needed: int) -> None:
        self.needed = needed
        super().__init__(f"at least {needed} variables")


class MilpBuilder:
    """Columns and rows of a sparse MILP built in blocks, with a cap on the columns."""

    def __init__(self, max_variables: int) -> None:
        self.max_variables = max_variables
        self.n = 0
        self.m = 0
        self._cols: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
        self._rows: list[tuple[np.ndarray, np.ndarray]] = []
        self._ent: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []

    def columns(
        self,
        n: int,
        *,
        lo: float | np.ndarray = 0.0,
        hi: float | np.ndarray = 1.0,
        cost: float | np.ndarray = 0.0,
        integer: bool = False,
    ) -> int:
        """Add ``n`` columns; their first index.  :class:`TooLarge` past the cap."""
        if self.n + n > self.max_variables:
            raise TooLarge(self.n + n)
        first = self.n
        self._cols.append(
            (
                np.broadcast_to(np.asarray(lo, dtype=float), (n,)),
                np.broadcast_to(np.asarray(hi, dtype=float), (n,)),
                np.broadcast_to(np.asarray(cost, dtype=float), (n,)),
                np.full(n, integer, dtype=bool),
            )
        )
        self.n += n
        return first

    def rows(
        self,
        rows: np.ndarray,
        cols: np.ndarray,
        vals: np.ndarray | float,
        lo: np.ndarray | float,
        hi: np.ndarray | float,
        n: int,
    ) -> int:
        """Add ``n`` rows with entries ``(rows[i], cols[i], vals[i])`` (rows counted from the
        new block's first) and bounds ``lo <= row <= hi``; the block's first row."""
        first = self.m
        rows = np.asarray(rows, dtype=np.int64)
        self._ent.append(
            (
                rows + first,
                np.asarray(cols, dtype=np.int64),
                np.broadcast_to(np.asarray(vals, dtype=float), rows.shape),
            )
        )
        self._rows.append(
            (
                np.broadcast_to(np.asarray(lo, dtype=float), (n,)),
                np.broadcast_to(np.asarray(hi, dtype=float), (n,)),
            )
        )
        self.m += n
        return first

    def upper(self, rows: np.ndarray, cols: np.ndarray, vals: np.ndarray, n: int) -> int:
        """``n`` rows ``sum <= 0``."""
        return self.rows(rows, cols, vals, -np.inf, 0.0, n)

    def problem(self, blocks: dict[str, tuple[int, int]]) -> MilpProblem:
        """The MILP built so far."""

        def cat(parts: list[np.ndarray], dtype: type) -> np.ndarray:
            return np.concatenate(parts).astype(dtype) if parts else np.zeros(0, dtype=dtype)

        lo, hi, c, integ = (cat([p[i] for p in self._cols], float) for i in range(4))
        r = cat([e[0] for e in self._ent], np.int64)
        k = cat([e[1] for e in self._ent], np.int64)
        v = cat([e[2] for e in self._ent], float)
        A = sp.csr_matrix((v, (r, k)), shape=(self.m, self.n))
        A.sum_duplicates()
        rlo = cat([p[0] for p in self._rows], float)
        rhi = cat([p[1] for p in self._rows], float)
        return MilpProblem(c, A, rlo, rhi, lo, hi, integ.astype(bool), blocks)


@dataclass(frozen=True, eq=False)
class AtomRows:
    """What an atom's rows read: ``matrix`` (T + 1, columns) counts the robots of the flow
    columns in the region during each unit interval (surely, or possibly for a negated
    atom), ``const`` the robots on their start legs, ``robots`` how many robots it counts;
    ``entries`` (T + 1, columns): the moves that enter the region (from a cell outside it) at
    each instant (their midpoint's)."""

    matrix: sp.csr_matrix
    const: np.ndarray
    robots: int
    entries: sp.csr_matrix | None = None


def ceil_steps(x: float) -> int:
    return math.ceil(x - STEP_TOL)


def floor_steps(x: float) -> int:
    return math.floor(x + STEP_TOL)


def grid_form(t: Mitl) -> Mitl:
    """``t`` (in negation normal form) with ``p U[a,inf) q`` (a > 0) written
    ``G[0,a] p & G[a,a] (p U q)``."""
    if isinstance(t, Not):
        if isinstance(t.child, Until):
            raise InputError(
                f"the planner cannot encode the negated until {format_mitl(t)} (there is no "
                "release operator on its grid): write it without negating an until",
                field="mitl",
            )
        return t
    if isinstance(t, And):
        return And(tuple(grid_form(c) for c in t.children))
    if isinstance(t, Or):
        return Or(tuple(grid_form(c) for c in t.children))
    if isinstance(t, Eventually):
        return Eventually(t.interval, grid_form(t.child))
    if isinstance(t, Always):
        return Always(t.interval, grid_form(t.child))
    if isinstance(t, Until):
        p, q = grid_form(t.left), grid_form(t.right)
        iv = t.interval
        if iv.hi == INF and iv.lo > 0:
            until = Until(Interval(0.0, INF), p, q)
            return And((Always(Interval(0.0, iv.lo), p), Always(Interval(iv.lo, iv.lo), until)))
        return Until(iv, p, q)
    return t


def subformulas(t: Mitl) -> int:
    """The number of distinct subformulas of ``t``."""
    return len(subterms(t))


class _Encoder:
    """Adds the ``z`` columns and rows of every subformula (memoised: shared subformulas are
    encoded once)."""

    def __init__(
        self, b: MilpBuilder, steps: int, dt: float, atom: Callable[[str, bool], AtomRows]
    ) -> None:
        self.b, self.T, self.dt, self.atom = b, steps, dt, atom
        self.memo: dict[Mitl, int] = {}
        self.ts = np.arange(steps + 1)

    def z(self, t: Mitl) -> int:
        if t in self.memo:
            return self.memo[t]
        if isinstance(t, Const):
            v = 1.0 if t.value else 0.0
            col = self.b.columns(self.T + 1, lo=v, hi=v)
        elif isinstance(t, Atom):
            col = self.atom_z(t.name, False)
        elif isinstance(t, Not):
            if not isinstance(t.child, Atom):
                raise InternalError(f"a negation over {format_mitl(t.child)} after grid_form")
            col = self.atom_z(t.child.name, True)
        elif isinstance(t, (And, Or)):
            col = self.junction(t)
        elif isinstance(t, Eventually) and isinstance(t.child, Atom):
            col = self.eventually_atom(t.interval, t.child.name)
        elif isinstance(t, Eventually):
            col = self.window(t.interval, self.z(t.child), eventually=True)
        elif isinstance(t, Always):
            col = self.window(t.interval, self.z(t.child), eventually=False)
        elif isinstance(t, Until):
            p, q = self.z(t.left), self.z(t.right)
            col = self.until(p, q) if t.interval.hi == INF else self.bounded_until(t.interval, p, q)
        else:
            raise InternalError(f"an unknown MITL node {t!r}")
        self.memo[t] = col
        return col

    def atom_z(self, name: str, negated: bool) -> int:
        T1 = self.T + 1
        rows = self.atom(name, negated)
        col = self.b.columns(T1, integer=negated)
        m = rows.matrix.tocoo()
        if not negated:  # z - sure x <= const
            r = np.r_[self.ts, m.row]
            k = np.r_[col + self.ts, m.col]
            v = np.r_[np.ones(T1), -m.data]
            self.b.rows(r, k, v, -np.inf, rows.const, T1)
            return col
        n = rows.robots
        if n == 0:
            return col
        r = np.r_[self.ts, m.row]  # possible x + N z <= N - const
        k = np.r_[col + self.ts, m.col]
        v = np.r_[np.full(T1, float(n)), m.data]
        self.b.rows(r, k, v, -np.inf, n - rows.const, T1)
        return col

    def junction(self, t: And | Or) -> int:
        T1 = self.T + 1
        kids = [self.z(c) for c in t.children]
        col = self.b.columns(T1)
        if isinstance(t, And):
            for k in kids:  # z <= z_child
                self.b.upper(
                    np.r_[self.ts, self.ts],
                    np.r_[col + self.ts, k + self.ts],
                    np.r_[np.ones(T1), -np.ones(T1)],
                    T1,
                )
            return col
        rr = np.concatenate([self.ts] * (len(kids) + 1))
        kk = np.concatenate([col + self.ts, *(c + self.ts for c in kids)])
        vv = np.r_[np.ones(T1), -np.ones(T1 * len(kids))]
        self.b.upper(rr, kk, vv, T1)  # z <= sum z_children
        return col

    def window(self, iv: Interval, child: int, *, eventually: bool) -> int:
        """``F`` (one row a step over the window) or ``G`` (a row per step of the window)."""
        T = self.T
        A, B = iv.lo / self.dt, iv.hi / self.dt
        col = self.b.columns(T + 1)
        zr: list[np.ndarray] = []
        cr: list[np.ndarray] = []
        cv: list[np.ndarray] = []
        n_rows = 0
        for t in range(T + 1):
            if eventually:
                lo, hi = t + ceil_steps(A), T if B == INF else t + floor_steps(B)
                if hi < lo:
                    cr.append(np.array([col + t]))
                    zr.append(np.array([n_rows]))
                    cv.append(np.ones(1))
                    n_rows += 1
                    continue
                us = np.arange(min(lo, T), min(hi, T) + 1)
                zr.append(np.full(len(us) + 1, n_rows))
                cr.append(np.r_[col + t, child + us])
                cv.append(np.r_[1.0, -np.ones(len(us))])
                n_rows += 1
            else:
                lo, hi = t + floor_steps(A), T if B == INF else t + ceil_steps(B)
                us = np.arange(min(lo, T), min(hi, T) + 1)
                rows = n_rows + np.arange(len(us))
                zr.append(np.r_[rows, rows])
                cr.append(np.r_[np.full(len(us), col + t), child + us])
                cv.append(np.r_[np.ones(len(us)), -np.ones(len(us))])
                n_rows += len(us)
        self.b.upper(np.concatenate(zr), np.concatenate(cr), np.concatenate(cv), n_rows)
        return col

    def eventually_atom(self, iv: Interval, name: str) -> int:
        """``F[a,b] R``: a robot surely in ``R`` in the window's first unit interval ``L``, or
        one entering it at an instant of ``(L, U]`` (it is then surely in ``R`` after it).  The
        same plans as the sum of ``z_R`` over the window, with a much tighter relaxation: a
        fraction of a robot lingering in ``R`` does not count for a whole one."""
        T = self.T
        A, B = iv.lo / self.dt, iv.hi / self.dt
        rows = self.atom(name, False)
        if rows.entries is None:
            return self.window(iv, self.z(Atom(name)), eventually=True)
        col = self.b.columns(T + 1)
        lo = np.minimum(self.ts + ceil_steps(A), T)
        hi = np.full(T + 1, T) if B == INF else np.minimum(self.ts + floor_steps(B), T)
        empty = (self.ts + (T if B == INF else floor_steps(B))) < self.ts + ceil_steps(A)
        first = sp.csr_matrix((np.ones(T + 1), (self.ts, lo)), shape=(T + 1, T + 1))
        span = hi - lo
        wr = np.repeat(self.ts, span)
        wm = np.repeat(lo + 1, span) + (
            np.arange(int(span.sum())) - np.repeat(np.cumsum(span) - span, span)
        )
        window = sp.csr_matrix((np.ones(len(wr)), (wr, wm)), shape=(T + 1, T + 1))
        rhs = (first @ rows.matrix + window @ rows.entries).tocoo()
        const = rows.const[lo]
        keep = ~empty[rhs.row]
        r = np.r_[self.ts, rhs.row[keep]]
        k = np.r_[col + self.ts, rhs.col[keep]]
        v = np.r_[np.ones(T + 1), -rhs.data[keep]]
        self.b.rows(r, k, v, -np.inf, np.where(empty, 0.0, const), T + 1)
        return col

    def until(self, p: int, q: int) -> int:
        """``p U q``: ``z[t] <= z_q[t] + m[t]``, ``m[t] <= z_p[t]``, ``m[t] <= z[t + 1]``."""
        T, ts = self.T, self.ts
        col = self.b.columns(T + 1)
        m = self.b.columns(T)
        one = np.ones(T + 1)
        self.b.upper(
            np.r_[ts, ts, ts[:-1]],
            np.r_[col + ts, q + ts, m + ts[:-1]],
            np.r_[one, -one, -one[:-1]],
            T + 1,
        )
        t = ts[:-1]
        self.b.upper(np.r_[t, t], np.r_[m + t, p + t], np.r_[one[:-1], -one[:-1]], T)
        self.b.upper(np.r_[t, t], np.r_[m + t, col + t + 1], np.r_[one[:-1], -one[:-1]], T)
        return col

    def bounded_until(self, iv: Interval, p: int, q: int) -> int:
        """``p U[a,b] q`` with ``b`` finite (see the module)."""
        T = self.T
        A, B = iv.lo / self.dt, iv.hi / self.dt
        chain = _Chain(self.b, p, T)
        col = self.b.columns(T + 1)
        for t in range(T + 1):
            options: list[int] = []
            if iv.lo == 0:
                options.append(q + t)
            for u in range(t + 1 + ceil_steps(A), min(t + floor_steps(B), T) + 1):
                y = self.b.columns(1)
                self.b.upper(
                    np.array([0, 0]), np.array([y, chain.col(t, u)]), np.array([1.0, -1.0]), 1
                )
                self.b.upper(
                    np.array([0, 0, 0]),
                    np.array([y, q + u - 1, q + u]),
                    np.array([1.0, -1.0, -1.0]),
                    1,
                )
                options.append(y)
            if t + B >= T - STEP_TOL:
                y = self.b.columns(1)
                self.b.upper(
                    np.array([0, 0]), np.array([y, chain.col(t, T + 1)]), np.array([1.0, -1.0]), 1
                )
                self.b.upper(np.array([0, 0]), np.array([y, q + T]), np.array([1.0, -1.0]), 1)
                options.append(y)
            k = np.array([col + t, *options])
            self.b.upper(np.zeros(len(k)), k, np.r_[1.0, -np.ones(len(options))], 1)
        return col


class _Chain:
    """Columns ``P[t, u]``: ``p`` holds on the unit intervals ``t .. u - 1`` (``P[t, t + 1]``
    is ``z_p[t]`` itself)."""

    def __init__(self, b: MilpBuilder, p: int, steps: int) -> None:
        self.b, self.p, self.T = b, p, steps
        self.cols: dict[tuple[int, int], int] = {}

    def col(self, t: int, u: int) -> int:
        if u == t + 1:
            return self.p + t
        if (t, u) in self.cols:
            return self.cols[(t, u)]
        todo = [s for s in range(u - 2, t - 1, -1) if (s, u) not in self.cols]
        for s in todo:  # from the end of the chain back to t
            c = self.b.columns(1)
            nxt = self.p + s + 1 if s + 2 == u else self.cols[(s + 1, u)]
            self.b.upper(np.array([0, 0]), np.array([c, self.p + s]), np.array([1.0, -1.0]), 1)
            self.b.upper(np.array([0, 0]), np.array([c, nxt]), np.array([1.0, -1.0]), 1)
            self.cols[(s, u)] = c
        return self.cols[(t, u)]


def encode_formula(
    b: MilpBuilder, tree: Mitl, steps: int, dt: float, atom: Callable[[str, bool], AtomRows]
) -> int:
    """Add the columns and rows of ``tree`` (negation normal form, see :func:`grid_form`) to
    ``b`` and fix the root at step 0 to 1; the root's first column.

    ``atom(name, negated)`` gives the rows an atom reads (surely / possibly in the region).
    Raises :class:`TooLarge` past the builder's cap."""
    enc = _Encoder(b, steps, dt, atom)
    root = enc.z(tree)
    b.rows(np.array([0]), np.array([root]), 1.0, 1.0, np.inf, 1)
    return root
