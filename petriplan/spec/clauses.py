"""Clause form of a Boolean specification, ready to become linear inequalities.

A formula that is already in conjunctive normal form (after constants are folded and ``->`` is
rewritten as ``!a | b``) becomes exactly its clauses, as in the seed's MILP: one inequality a
clause.  Any other formula is encoded without exponential blow-up: each non-literal sub-formula
below the top-level clauses gets an auxiliary Boolean variable defined by a polarity-aware
Tseitin (Plaisted-Greenbaum) encoding, so the clause count is linear in the formula size and the
encoding is satisfiable exactly when the formula is.

Counts are first rewritten with ``>=`` only (:func:`~petriplan.spec.boolean.canonical_counts`);
a count is then an atom like ``Visit``/``Final``, never split.  Variables are numbered from 1:
first the atoms (``Visit``/``Final``/``Count``) in :attr:`ClauseForm.atoms` order (by region,
selector, kind, bound), then ``n_aux`` auxiliaries.  A clause is a tuple of non-zero ints,
``+v`` for the variable and ``-v`` for its negation (DIMACS style).  An empty clause means
"unsatisfiable".
"""

from __future__ import annotations

from dataclasses import dataclass

from petriplan.errors import InternalError
from petriplan.spec.boolean import (
    And,
    Atom,
    Const,
    Count,
    Final,
    Formula,
    Iff,
    Implies,
    Not,
    Or,
    Visit,
    atoms,
    canonical_counts,
)

__all__ = ["ClauseForm", "to_clauses", "simplify", "to_nnf", "is_literal", "atom_key"]


@dataclass(frozen=True)
class ClauseForm:
    """A formula as clauses over numbered literals (see the module docstring).

    Parameters
    ----------
    atoms : tuple of Formula
        The atoms (``Visit`` / ``Final`` / ``Count``, the counts all ``>=``); atom ``i`` is
        variable ``i + 1``.
    n_aux : int
        Auxiliary variables, numbered after the atoms.
    clauses : tuple of tuple of int
        Each clause a disjunction of literals (``-v`` for "not v"); ``()`` is false.
    is_cnf : bool
        The formula was CNF already (no auxiliary variables were needed).
    aux_formulas : tuple of Formula
        The sub-formula each auxiliary variable stands for.
    """

    atoms: tuple[Formula, ...]
    n_aux: int
    clauses: tuple[tuple[int, ...], ...]
    #: True when the formula was CNF already (no auxiliary variables were needed).
    is_cnf: bool
    #: the sub-formula each auxiliary variable stands for (setting every auxiliary to the truth
    #: value of its sub-formula satisfies all definition clauses)
    aux_formulas: tuple[Formula, ...] = ()

    @property
    def n_vars(self) -> int:
        return len(self.atoms) + self.n_aux

    @property
    def trivially_false(self) -> bool:
        return any(len(c) == 0 for c in self.clauses)

    def satisfied_by(self, values: dict[int, bool]) -> bool:
        return all(any(values[abs(lit)] == (lit > 0) for lit in c) for c in self.clauses)


def simplify(f: Formula) -> Formula:
    """Fold ``true``/``false`` constants and flatten nested ``&``/``|``."""
    if isinstance(f, Const | Visit | Final | Count):
        return f
    if isinstance(f, Not):
        a = simplify(f.arg)
        if isinstance(a, Const):
            return Const(not a.value)
        if isinstance(a, Not):
            return a.arg
        return Not(a)
    if isinstance(f, And | Or):
        unit, absorbing = (True, False) if isinstance(f, And) else (False, True)
        out: list[Formula] = []
        for a in f.args:
            s = simplify(a)
            if isinstance(s, Const):
                if s.value == absorbing:
                    return Const(absorbing)
                continue
            if type(s) is type(f):
                out.extend(s.args)
            else:
                out.append(s)
        deduped = tuple(dict.fromkeys(out))
        if not deduped:
            return Const(unit)
        if len(deduped) == 1:
            return deduped[0]
        return type(f)(deduped)
    if isinstance(f, Implies):
        return simplify(Or((Not(f.left), f.right)))
    if isinstance(f, Iff):
        a, b = simplify(f.left), simplify(f.right)
        if isinstance(a, Const):
            return b if a.value else simplify(Not(b))
        if isinstance(b, Const):
            return a if b.value else simplify(Not(a))
        if a == b:
            return Const(True)
        return Iff(a, b)
    raise TypeError(f"not a formula node: {f!r}")


def to_nnf(f: Formula, negate: bool = False) -> Formula:
    """Negation normal form of a simplified formula; ``<->`` is kept (its NNF would duplicate)."""
    if isinstance(f, Const):
        return Const(f.value != negate)
    if isinstance(f, Visit | Final | Count):
        return Not(f) if negate else f
    if isinstance(f, Not):
        return to_nnf(f.arg, not negate)
    if isinstance(f, And | Or):
        kind = type(f)
        if negate:
            kind = Or if isinstance(f, And) else And
        args = [to_nnf(a, negate) for a in f.args]
        flat: list[Formula] = []
        for a in args:
            if isinstance(a, kind):
                flat.extend(a.args)
            else:
                flat.append(a)
        return kind(tuple(dict.fromkeys(flat)))
    if isinstance(f, Implies):
        return to_nnf(Or((Not(f.left), f.right)), negate)
    if isinstance(f, Iff):
        # !(a <-> b) == (a <-> !b)
        return Iff(to_nnf(f.left), to_nnf(f.right, negate))
    raise TypeError(f"not a formula node: {f!r}")


def is_literal(f: Formula) -> bool:
    """An atom (``Visit``, ``Final``, ``Count``) or the negation of one."""
    leaf = f.arg if isinstance(f, Not) else f
    return isinstance(leaf, Visit | Final | Count)


def atom_key(a: Atom) -> tuple[str, str, int, int, str]:
    """Sort key of an atom: region, selector (none first), kind (visit, final, count of a
    visit, count of a final), bound, operator."""
    base = a.atom if isinstance(a, Count) else a
    kind = (0 if isinstance(base, Visit) else 1) + (2 if isinstance(a, Count) else 0)
    n, op = (a.n, a.op) if isinstance(a, Count) else (0, "")
    return (base.region, base.who or "", kind, n, op)


def _atom_order(f: Formula) -> tuple[Atom, ...]:
    return tuple(sorted(atoms(f), key=atom_key))


def to_clauses(f: Formula) -> ClauseForm:
    """Clause form of ``f`` (see the module docstring).

    Parameters
    ----------
    f : Formula
        A parsed Boolean mission; its counts are rewritten with ``>=`` first
        (:func:`~petriplan.spec.boolean.canonical_counts`).

    Returns
    -------
    ClauseForm
        Equisatisfiable clauses: the CNF itself when ``f`` is CNF, else a polarity-aware
        Tseitin encoding with auxiliary variables.
    """
    g = simplify(canonical_counts(f))
    if isinstance(g, Const):
        return ClauseForm(atoms=(), n_aux=0, clauses=() if g.value else ((),), is_cnf=True)
    g = to_nnf(g)
    atom_list = _atom_order(g)
    index: dict[Formula, int] = {a: i + 1 for i, a in enumerate(atom_list)}
    encoder = _Encoder(index)

    conjuncts = g.args if isinstance(g, And) else (g,)
    top: list[tuple[int, ...]] = []
    for c in conjuncts:
        disjuncts = c.args if isinstance(c, Or) else (c,)
        top.append(tuple(encoder.literal(d, +1) for d in disjuncts))

    clauses: list[tuple[int, ...]] = []
    seen: set[tuple[int, ...]] = set()
    for clause in top + encoder.definitions:
        lits = tuple(dict.fromkeys(clause))
        if any(-lit in lits for lit in lits):
            continue  # tautology
        key = tuple(sorted(lits))
        if key in seen:
            continue
        seen.add(key)
        clauses.append(lits)
    aux_formulas = tuple(f for f, _ in sorted(encoder.aux.items(), key=lambda item: item[1]))
    return ClauseForm(
        atoms=atom_list,
        n_aux=encoder.n_aux,
        clauses=tuple(clauses),
        is_cnf=encoder.n_aux == 0,
        aux_formulas=aux_formulas,
    )


class _Encoder:
    """Polarity-aware Tseitin encoding of NNF sub-formulas."""

    def __init__(self, index: dict[Formula, int]):
        self.index = index
        self.n_atoms = len(index)
        self.n_aux = 0
        self.aux: dict[Formula, int] = {}
        self.done: set[tuple[Formula, int]] = set()
        self.definitions: list[tuple[int, ...]] = []

    def literal(self, f: Formula, polarity: int) -> int:
        """A literal equivalent (in the needed direction) to ``f``; define it if needed."""
        if isinstance(f, Visit | Final | Count):
            return self.index[f]
        if isinstance(f, Not):
            return -self.index[f.arg]
        z = self.aux.get(f)
        if z is None:
            self.n_aux += 1
            z = self.n_atoms + self.n_aux
            self.aux[f] = z
        self.define(f, z, polarity)
        return z

    def define(self, f: Formula, z: int, polarity: int) -> None:
        if (f, polarity) in self.done:
            return
        self.done.add((f, polarity))
        emit = self.definitions.append
        if isinstance(f, And):
            if polarity > 0:  # z -> every arg
                for a in f.args:
                    emit((-z, self.literal(a, +1)))
            else:  # all args -> z
                emit((z, *(-self.literal(a, -1) for a in f.args)))
        elif isinstance(f, Or):
            if polarity > 0:  # z -> some arg
                emit((-z, *(self.literal(a, +1) for a in f.args)))
            else:  # any arg -> z
                for a in f.args:
                    emit((z, -self.literal(a, -1)))
        elif isinstance(f, Iff):
            a_pos, a_neg = self.literal(f.left, +1), self.literal(f.left, -1)
            b_pos, b_neg = self.literal(f.right, +1), self.literal(f.right, -1)
            if a_pos != a_neg or b_pos != b_neg:  # pragma: no cover - same aux by construction
                raise InternalError("auxiliary literal differs by polarity")
            la, lb = a_pos, b_pos
            if polarity > 0:  # z -> (a <-> b)
                emit((-z, -la, lb))
                emit((-z, la, -lb))
            else:  # (a <-> b) -> z
                emit((z, la, lb))
                emit((z, -la, -lb))
        else:  # pragma: no cover - NNF has no other node kinds here
            raise InternalError(f"unexpected node in NNF: {f!r}")
