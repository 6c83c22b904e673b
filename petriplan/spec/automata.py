"""Automata over region letters, independent of Spot: the common currency of LTL, regular and
HOA missions.

A *letter* is the set of regions the team observes (occupied by at least one robot), written as
a bit mask over the automaton's ``propositions``: bit ``g`` set when region
``propositions[g]`` is observed.  An :class:`Automaton` is a state-based Büchi automaton: one
initial state, accepting states, and edges ``src -> dst`` whose :class:`Guard` is a Boolean
function of the letter, kept in disjunctive normal form (a tuple of cubes ``(pos, neg)``: the
letter holds every region of ``pos`` and none of ``neg``).  The initial state reads the first
letter of the word (the team's observation at its start).  A word is accepted when some run
visits accepting states infinitely often.

Sources: :func:`from_spot` (an automaton Spot translated from LTL; needs Spot),
a Büchi automaton in the HOA format (:func:`petriplan.spec.hoa.read_hoa`, without Spot),
and :mod:`petriplan.spec.regex`.

Besides the type, this module answers the questions every planner and the verifier ask:
:func:`step` (successor states on a letter), :func:`stay_states` (from which states the word
``letter^omega`` is accepted: the team stops and stays), :func:`accepts_lasso` (is
``prefix . cycle^omega`` accepted) and :func:`stay_guards` (the same as Boolean functions, for a
MILP).  :func:`trim` drops the states no accepting run can use; :func:`expr_dnf` turns a
Boolean expression tree into a guard's cubes.  The HOA reader and writer live in
:mod:`petriplan.spec.hoa`, which builds on this module.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import breadth_first_order, connected_components

from petriplan.errors import InputError, InternalError, SpecError

__all__ = [
    "Guard",
    "Edge",
    "Automaton",
    "letter_mask",
    "letter_names",
    "step",
    "stay_states",
    "accepts_lasso",
    "stay_guards",
    "from_spot",
    "MAX_CUBES",
    "proposition_problem",
    "good_prefix_states",
    "with_eventually",
    "count_name",
    "count_proposition",
    "count_expression",
]

#: a guard whose DNF would need more cubes than this is refused (it would swamp a MILP)
MAX_CUBES = 4096
#: truth tables over more propositions than this are not built (see stay_guards)
MAX_TABLE_PROPS = 16

Cube = tuple[int, int]  # (pos mask, neg mask)
#: a Boolean expression tree over proposition indices (see :func:`expr_dnf`)
BoolExpr = tuple[Any, ...]


@dataclass(frozen=True)
class Guard:
    """A Boolean function of a letter, in DNF: true when some cube ``(pos, neg)`` has
    ``letter & pos == pos`` and ``letter & neg == 0``.  No cubes: false; the cube ``(0, 0)``:
    true."""

    cubes: tuple[Cube, ...]

    @staticmethod
    def of(cubes: Iterable[Cube]) -> Guard:
        return Guard(_simplify_cubes(cubes))

    @property
    def is_true(self) -> bool:
        return (0, 0) in self.cubes

    @property
    def is_false(self) -> bool:
        return not self.cubes

    def holds(self, letter: int) -> bool:
        return any(letter & p == p and not letter & n for p, n in self.cubes)

    def holds_many(self, letters: np.ndarray) -> np.ndarray:
        """Vectorised :meth:`holds` over an int64 array of letters."""
        letters = np.asarray(letters, dtype=np.int64)
        out = np.zeros(letters.shape, dtype=bool)
        for p, n in self.cubes:
            out |= ((letters & p) == p) & ((letters & n) == 0)
        return out

    def format(self, props: Sequence[str]) -> str:
        if self.is_false:
            return "false"
        if self.is_true:
            return "true"
        terms = []
        for p, n in self.cubes:
            lits = [props[g] for g in bits(p)] + ["!" + props[g] for g in bits(n)]
            terms.append(" & ".join(lits))
        if len(terms) == 1:
            return terms[0]
        return " | ".join(f"({t})" if " & " in t else t for t in terms)


def bits(mask: int) -> list[int]:
    out, g = [], 0
    while mask:
        if mask & 1:
            out.append(g)
        mask >>= 1
        g += 1
    return out


def _simplify_cubes(cubes: Iterable[Cube]) -> tuple[Cube, ...]:
    """Drop contradictory cubes and cubes absorbed by a more general one; sorted, unique."""
    cs = {(int(p), int(n)) for p, n in cubes if not (int(p) & int(n))}
    if (0, 0) in cs:
        return ((0, 0),)
    # c absorbs d when c's literals are a subset of d's
    out = [
        d for d in cs if not any(c != d and c[0] & d[0] == c[0] and c[1] & d[1] == c[1] for c in cs)
    ]
    return tuple(sorted(out))


@dataclass(frozen=True)
class Edge:
    src: int
    dst: int
    guard: Guard


@dataclass(frozen=True, eq=False)
class Automaton:
    """A state-based Büchi automaton over region letters (see the module docstring).

    A letter is a bit mask over ``propositions``; every edge carries a :class:`Guard` (a DNF of
    cubes).  Made by :func:`~petriplan.spec.ltl.ltl_automaton`,
    :func:`~petriplan.spec.regex.regex_automaton` or :func:`~petriplan.spec.hoa.read_hoa`.

    Raises
    ------
    InputError
        When the initial state or an edge lies outside ``range(n_states)``.
    """

    propositions: tuple[str, ...]
    n_states: int
    initial: int
    accepting: frozenset[int]
    edges: tuple[Edge, ...]
    #: where it came from: "ltl", "regex" or "hoa"
    kind: str
    #: the formula, the expression or the file it was made from
    source: str
    #: the language does not change when a letter is repeated: planners may read a letter more
    #: than once (False is always safe: planners then read the word without repetitions)
    stutter_invariant: bool = False
    #: a guarantee (co-safe) language: every accepted word has a finite prefix after which
    #: anything is accepted, so a finite plan is all there is to find
    cosafe: bool = False

    def __post_init__(self) -> None:
        if not 0 <= self.initial < self.n_states:
            raise InputError("the initial state is not a state")
        for e in self.edges:
            if not (0 <= e.src < self.n_states and 0 <= e.dst < self.n_states):
                raise InputError(f"edge {e.src} -> {e.dst} leaves the states")

    @property
    def n_edges(self) -> int:
        return len(self.edges)

    @cached_property
    def accepting_mask(self) -> np.ndarray:
        m = np.zeros(self.n_states, dtype=bool)
        m[list(self.accepting)] = True
        return m

    @cached_property
    def out_edges(self) -> tuple[tuple[int, ...], ...]:
        out: list[list[int]] = [[] for _ in range(self.n_states)]
        for i, e in enumerate(self.edges):
            out[e.src].append(i)
        return tuple(tuple(o) for o in out)

    def enabled(self, letters: np.ndarray) -> np.ndarray:
        """(len(letters), n_edges) bool: which edges each letter enables."""
        letters = np.asarray(letters, dtype=np.int64).reshape(-1)
        out = np.zeros((len(letters), self.n_edges), dtype=bool)
        for i, e in enumerate(self.edges):
            out[:, i] = e.guard.holds_many(letters)
        return out

    def transition_matrix(self, letter: int) -> np.ndarray:
        """(S, S) bool: ``M[s, t]`` when reading ``letter`` in ``s`` may lead to ``t``."""
        m = np.zeros((self.n_states, self.n_states), dtype=bool)
        for e in self.edges:
            if e.guard.holds(letter):
                m[e.src, e.dst] = True
        return m

    @cached_property
    def is_terminal(self) -> bool:
        """Every accepting state has a ``true`` self-loop (then the language is co-safe)."""
        loops = {e.src for e in self.edges if e.src == e.dst and e.guard.is_true}
        return bool(self.accepting) and self.accepting <= loops

    def describe(self) -> str:
        lines = [
            f"{self.n_states} states, initial {self.initial}, accepting "
            f"{sorted(self.accepting) or 'none'}; propositions {', '.join(self.propositions)}"
        ]
        for e in self.edges:
            lines.append(f"  {e.src} -> {e.dst}: {e.guard.format(self.propositions)}")
        return "\n".join(lines)

    def restricted_to(self, names: Sequence[str]) -> Automaton:
        """The same automaton with ``names`` as its propositions (a superset of the current
        ones, in any order): guards are re-indexed."""
        missing = set(self.propositions) - set(names)
        if missing:
            raise InputError(f"propositions {sorted(missing)} are not in the new list")
        where = [list(names).index(p) for p in self.propositions]

        def remap(mask: int) -> int:
            out = 0
            for g in bits(mask):
                out |= 1 << where[g]
            return out

        edges = tuple(
            Edge(e.src, e.dst, Guard.of((remap(p), remap(n)) for p, n in e.guard.cubes))
            for e in self.edges
        )
        return Automaton(
            tuple(names),
            self.n_states,
            self.initial,
            self.accepting,
            edges,
            self.kind,
            self.source,
            self.stutter_invariant,
            self.cosafe,
        )


def suggest(name: str, names: Sequence[str]) -> str:
    """ " (did you mean 'X'?)" for the closest of ``names`` (case first), or ""."""
    import difflib

    same = [n for n in names if n.lower() == name.lower()]
    close = same or difflib.get_close_matches(name, list(names), n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""


def proposition_problem(
    name: str,
    region_names: Sequence[str],
    robots: Sequence[str] | None = None,
    types: Sequence[str] | None = None,
) -> tuple[str, int] | None:
    """What is wrong with a temporal mission's proposition ``name``: a region, or
    ``REGION@NAME`` (some robot of type NAME, or robot NAME, in REGION) when ``robots`` and
    ``types`` are given.

    Returns
    -------
    tuple or None
        ``(message, offset)``: the problem and where in ``name`` it begins; None when ``name``
        is a proposition of the scenario.  A count ``count(Y@NAME)>=n`` (:func:`count_name`) is
        checked for its region, robot or type, and against the team's size.
    """
    if name in region_names:
        return None
    counted = count_proposition(name)
    if counted is not None:
        atom, n = counted
        problem = proposition_problem(atom, region_names, robots, types)
        if problem is not None:
            return problem[0], problem[1] + len("count(")
        if robots is not None and n > len(robots):
            return f"'{name}' counts up to {n} robots, but the team has {len(robots)}", 0
        return None
    region, at, who = name.partition("@")
    if not at or region not in region_names:
        hint = suggest(region, region_names)
        listing = ", ".join(region_names) or "none"
        return f"unknown region '{region}'{hint}; the scenario's regions are: {listing}", 0
    offset = len(region) + 1
    if robots is None or types is None:
        return f"'{name}' names a robot or type, which this mission cannot tell apart", offset
    is_robot, is_type = who in robots, who in types
    if is_robot and is_type:
        return f"'{who}' names both a robot and a type", offset
    if not (is_robot or is_type):
        listing = f"robots: {', '.join(robots) or 'none'}; types: {', '.join(types) or 'none'}"
        return f"unknown robot or type '{who}' ({listing})", offset
    return None


def letter_mask(regions: Iterable[str], props: Sequence[str]) -> int:
    """The letter of a set of region names (names outside ``props`` are ignored)."""
    index = {p: g for g, p in enumerate(props)}
    mask = 0
    for r in regions:
        g = index.get(r)
        if g is not None:
            mask |= 1 << g
    return mask


def letter_names(mask: int, props: Sequence[str]) -> tuple[str, ...]:
    return tuple(props[g] for g in bits(int(mask)))


def step(aut: Automaton, states: Iterable[int], letter: int) -> frozenset[int]:
    """The states reachable from ``states`` by reading ``letter``."""
    out = set()
    for s in states:
        for i in aut.out_edges[s]:
            e = aut.edges[i]
            if e.guard.holds(letter):
                out.add(e.dst)
    return frozenset(out)


def _closure(adj: np.ndarray) -> np.ndarray:
    """Reflexive-transitive closure of a small boolean graph (repeated squaring)."""
    r = adj | np.eye(adj.shape[0], dtype=bool)
    while True:
        nxt = (r.astype(np.int32) @ r.astype(np.int32)) > 0
        if np.array_equal(nxt, r):
            return r
        r = nxt


def _lasso_states(adj: np.ndarray, accepting: np.ndarray) -> np.ndarray:
    """States of the graph ``adj`` (S, S) from which a cycle through an accepting state is
    reachable."""
    S = adj.shape[0]
    if S <= 256:
        star = _closure(adj)
        plus = (adj.astype(np.int32) @ star.astype(np.int32)) > 0
        good = accepting & np.diag(plus)
        return np.asarray(star[:, good].any(axis=1), dtype=bool)
    g = sp.csr_matrix(adj.astype(np.int8))
    n, comp = connected_components(g, directed=True, connection="strong")
    size = np.bincount(comp, minlength=n)
    loop = np.zeros(n, dtype=bool)
    loop[comp[np.flatnonzero(np.diag(adj))]] = True
    cyclic = (size > 1) | loop
    good_comp = np.zeros(n, dtype=bool)
    good_comp[comp[accepting]] = True
    good = cyclic[comp] & good_comp[comp]
    reach = good.copy()
    rev = adj.T
    frontier = reach.copy()
    while frontier.any():
        new = rev[frontier].any(axis=0) & ~reach
        reach |= new
        frontier = new
    return np.asarray(reach[:S], dtype=bool)


def stay_states(aut: Automaton, letter: int) -> np.ndarray:
    """(S,) bool: the states from which ``letter`` repeated forever is accepted."""
    return _lasso_states(aut.transition_matrix(letter), aut.accepting_mask)


def accepts_lasso(aut: Automaton, prefix: Sequence[int], cycle: Sequence[int] = ()) -> bool:
    """Is the word ``prefix . cycle^omega`` accepted?  ``cycle`` empty means the last letter of
    ``prefix`` repeated forever (``prefix`` must then not be empty)."""
    prefix, cycle = list(prefix), list(cycle)
    if not cycle:
        if not prefix:
            raise InputError("an empty word: give `prefix` or `cycle` a letter")
        cycle = [prefix.pop()]
    word = prefix + cycle
    n, loop = len(word), len(prefix)
    S = aut.n_states
    # node (i, s): about to read word[i] in state s
    rows, cols = [], []
    for i in range(n):
        j = i + 1 if i + 1 < n else loop
        for e in aut.edges:
            if e.guard.holds(word[i]):
                rows.append(i * S + e.src)
                cols.append(j * S + e.dst)
    N = n * S
    if N <= 256:
        adj = np.zeros((N, N), dtype=bool)
        adj[rows, cols] = True
        star = _closure(adj)
        plus = (adj.astype(np.int32) @ star.astype(np.int32)) > 0
        acc = np.tile(aut.accepting_mask, n)
        return bool((star[aut.initial] & acc & np.diag(plus)).any())
    g = sp.csr_matrix((np.ones(len(rows), dtype=np.int8), (rows, cols)), shape=(N, N))
    reach = np.zeros(N, dtype=bool)
    order = breadth_first_order(g, aut.initial, directed=True, return_predecessors=False)
    reach[order] = True
    sub = g[reach][:, reach]
    acc = np.tile(aut.accepting_mask, n)[reach]
    ncomp, comp = connected_components(sub, directed=True, connection="strong")
    size = np.bincount(comp, minlength=ncomp)
    on_cycle = (size[comp] > 1) | (sub.diagonal() > 0)
    return bool((on_cycle & acc).any())


def _table_dnf(table: np.ndarray, care: np.ndarray, nvars: int) -> tuple[Cube, ...]:
    """A DNF of the Boolean function ``table`` (length 2**nvars, index = letter) that agrees
    with it wherever ``care`` is set (Shannon expansion on the highest variable, merging equal
    cofactors)."""

    def rec(tab: np.ndarray, car: np.ndarray, var: int) -> list[Cube]:
        on = tab & car
        if not on.any():
            return []
        if not (car & ~tab).any():
            return [(0, 0)]
        half = len(tab) // 2
        lo_t, hi_t, lo_c, hi_c = tab[:half], tab[half:], car[:half], car[half:]
        bit = 1 << (var - 1)
        both = lo_c & hi_c
        if not ((lo_t != hi_t) & both).any():  # the variable does not matter where both care
            return rec(np.where(lo_c, lo_t, hi_t), lo_c | hi_c, var - 1)
        out = [(p, n | bit) for p, n in rec(lo_t, lo_c, var - 1)]
        out += [(p | bit, n) for p, n in rec(hi_t, hi_c, var - 1)]
        return out

    return _simplify_cubes(rec(table, care, nvars))


def stay_guards(aut: Automaton, care: np.ndarray | None = None) -> tuple[Guard, ...]:
    """For every state s, the letters whose infinite repetition is accepted from s, as a
    :class:`Guard`.  ``care`` (length 2**n_props, bool) marks the letters that can occur; the
    guards may be anything on the others (which keeps them short).  Needs at most
    ``MAX_TABLE_PROPS`` propositions (raises :class:`SpecError` otherwise)."""
    G = len(aut.propositions)
    if G > MAX_TABLE_PROPS:
        raise SpecError(
            f"the automaton has {G} propositions; planning with the Petri net supports at most "
            f'{MAX_TABLE_PROPS} (use `planner` "product", or name fewer regions)'
        )
    letters = np.arange(1 << G, dtype=np.int64)
    if care is None:
        care = np.ones(len(letters), dtype=bool)
    en = aut.enabled(letters)  # (2^G, E)
    sig, inv = np.unique(en, axis=0, return_inverse=True)
    inv = np.asarray(inv).reshape(-1)
    S = aut.n_states
    per_sig = np.zeros((len(sig), S), dtype=bool)
    src = np.array([e.src for e in aut.edges], dtype=np.int64)
    dst = np.array([e.dst for e in aut.edges], dtype=np.int64)
    for k, row in enumerate(sig):
        adj = np.zeros((S, S), dtype=bool)
        adj[src[row], dst[row]] = True
        per_sig[k] = _lasso_states(adj, aut.accepting_mask)
    table = per_sig[inv]  # (2^G, S)
    return tuple(Guard(_table_dnf(table[:, s], care, G)) for s in range(S))


# --------------------------------------------------------------------------------------------
# Boolean expressions -> DNF (for HOA labels and regular-expression predicates)


def expr_dnf(expr: BoolExpr, source: str | None = None) -> tuple[Cube, ...]:
    """DNF of a small Boolean expression tree: ``("var", g)``, ``("const", bool)``,
    ``("not", e)``, ``("and", e1, e2, ...)``, ``("or", e1, ...)``."""

    def rec(e: BoolExpr, neg: bool) -> list[Cube]:
        op = e[0]
        if op == "const":
            return [(0, 0)] if e[1] != neg else []
        if op == "var":
            bit = 1 << e[1]
            return [(0, bit)] if neg else [(bit, 0)]
        if op == "not":
            return rec(e[1], not neg)
        conj = (op == "and") != neg
        parts = [rec(a, neg) for a in e[1:]]
        if not conj:
            return [c for p in parts for c in p]
        acc: list[Cube] = [(0, 0)]
        for p in parts:
            acc = [
                (a[0] | b[0], a[1] | b[1])
                for a in acc
                for b in p
                if not (a[0] | b[0]) & (a[1] | b[1])
            ]
            if len(acc) > MAX_CUBES:
                raise SpecError(
                    f"a guard needs more than {MAX_CUBES} cubes in disjunctive normal form",
                    source=source,
                )
            acc = list(_simplify_cubes(acc))
        return acc

    return _simplify_cubes(rec(expr, False))


# --------------------------------------------------------------------------------------------
# Spot -> Automaton


def _spot_guard(f: Any, index: dict[str, int]) -> tuple[Cube, ...]:
    import spot

    def expr(g: Any) -> BoolExpr:
        k = g.kind()
        if k == spot.op_tt:
            return ("const", True)
        if k == spot.op_ff:
            return ("const", False)
        if k == spot.op_ap:
            return ("var", index[g.ap_name()])
        if k == spot.op_Not:
            return ("not", expr(g[0]))
        if k == spot.op_And:
            return ("and", *[expr(c) for c in g])
        if k == spot.op_Or:
            return ("or", *[expr(c) for c in g])
        raise InternalError(f"unexpected guard operator {g.kindstr()}")  # pragma: no cover

    return expr_dnf(expr(f))


def from_spot(
    aut: Any,
    props: Sequence[str],
    *,
    kind: str,
    source: str,
    stutter_invariant: bool,
    cosafe: bool,
) -> Automaton:
    """Convert a state-based Büchi automaton of Spot (``spot.translate(..., 'BA', 'sbacc')``)."""
    import spot

    index = {p: g for g, p in enumerate(props)}
    d = aut.get_dict()
    edges = []
    for s in range(aut.num_states()):
        for e in aut.out(s):
            cubes = _spot_guard(spot.bdd_to_formula(e.cond, d), index)
            if cubes:
                edges.append(Edge(s, int(e.dst), Guard(cubes)))
    accepting = frozenset(s for s in range(aut.num_states()) if aut.state_is_accepting(s))
    order = _canonical_order(aut.num_states(), int(aut.get_init_state_number()), edges, len(props))
    new = {old: i for i, old in enumerate(order)}
    renamed = sorted(
        (Edge(new[e.src], new[e.dst], e.guard) for e in edges),
        key=lambda e: (e.src, e.dst, e.guard.cubes),
    )
    return Automaton(
        tuple(props),
        aut.num_states(),
        new[int(aut.get_init_state_number())],
        frozenset(new[q] for q in accepting),
        tuple(renamed),
        kind,
        source,
        stutter_invariant,
        cosafe,
    )


#: guards over at most this many propositions are compared by their truth tables
TRUTH_TABLE_PROPS = 12


def _guard_key(guard: Guard, n_props: int) -> tuple[Any, ...]:
    """A key that equal Boolean functions share: the truth table (small alphabets), else the
    sorted cubes."""
    if n_props <= TRUTH_TABLE_PROPS:
        letters = np.arange(1 << n_props, dtype=np.int64)
        return (np.packbits(guard.holds_many(letters)).tobytes(),)
    return tuple(sorted(guard.cubes))


def _canonical_order(n_states: int, initial: int, edges: list[Edge], n_props: int) -> list[int]:
    """The states in breadth-first order from ``initial``, each state's successors taken in the
    order of their guards' keys (then unreachable states in their order).  Spot numbers states
    by the order it meets subformulas, which depends on what the process translated before
    (operands of ``&`` are sorted by creation), so the planners' search order, and their
    plans' statistics, would too."""
    out: dict[int, list[tuple[tuple[Any, ...], int]]] = {}
    for e in edges:
        out.setdefault(e.src, []).append((_guard_key(e.guard, n_props), e.dst))
    seen = {initial}
    order = [initial]
    for q in order:  # grows while it is read
        for _, dst in sorted(out.get(q, ()), key=lambda kd: kd[0]):
            if dst not in seen:
                seen.add(dst)
                order.append(dst)
    return order + [q for q in range(n_states) if q not in seen]


# --------------------------------------------------------------------------------------------
# Trimming, and the HOA format (read and written by petriplan.spec.hoa, which builds on this
# module: imported on first use, so that the dependency stays one-way)


def trim(aut: Automaton) -> Automaton:
    """Keep the states reachable from the initial state that can still reach an accepting
    cycle (the others can never be part of an accepting run); renumbers the states."""
    S = aut.n_states
    adj = np.zeros((S, S), dtype=bool)
    for e in aut.edges:
        adj[e.src, e.dst] = True
    useful = _lasso_states(adj, aut.accepting_mask)
    reach = np.zeros(S, dtype=bool)
    reach[aut.initial] = True
    frontier = reach.copy()
    while frontier.any():
        new = adj[frontier].any(axis=0) & ~reach
        reach |= new
        frontier = new
    keep = reach & useful
    keep[aut.initial] = True
    new_id = np.cumsum(keep) - 1
    edges = tuple(
        Edge(int(new_id[e.src]), int(new_id[e.dst]), e.guard)
        for e in aut.edges
        if keep[e.src] and keep[e.dst]
    )
    accepting = frozenset(int(new_id[s]) for s in aut.accepting if keep[s])
    return Automaton(
        aut.propositions,
        int(keep.sum()),
        int(new_id[aut.initial]),
        accepting,
        edges,
        aut.kind,
        aut.source,
        aut.stutter_invariant,
        aut.cosafe,
    )


# --------------------------------------------------------------------------------------------
# Good prefixes, and "eventually" conjuncts


def good_prefix_states(aut: Automaton) -> np.ndarray:
    """(S,) bool: states from which every word is accepted (so a run that reaches one has read a
    good prefix): the greatest set of accepting states in which every letter has an edge to a
    state of the set.  Over at most ``MAX_TABLE_PROPS`` propositions every letter is tried;
    with more, only accepting states with a ``true`` self-loop count (a sound subset)."""
    S, G = aut.n_states, len(aut.propositions)
    good: np.ndarray = np.array(aut.accepting_mask, dtype=bool)
    if G > MAX_TABLE_PROPS:
        loops = {e.src for e in aut.edges if e.src == e.dst and e.guard.is_true}
        good &= np.array([s in loops for s in range(S)], dtype=bool)
        return good
    en = aut.enabled(np.arange(1 << G, dtype=np.int64))  # (2^G, E)
    src = np.array([e.src for e in aut.edges], dtype=np.int64)
    dst = np.array([e.dst for e in aut.edges], dtype=np.int64)
    while True:
        into = good[dst] if len(dst) else np.zeros(0, dtype=bool)
        ok = np.zeros((en.shape[0], S), dtype=bool)  # letter x state: an edge into the set
        for i in np.flatnonzero(into):
            ok[en[:, i], src[i]] = True
        new = good & ok.all(axis=0)
        if np.array_equal(new, good):
            return good
        good = new


#: :func:`with_eventually` of an automaton that is not stutter invariant remembers a letter
#: over at most this many propositions
MAX_EXACT_PROPS = 8
_Key = tuple[int, int, int, int]


def _subsets(mask: int) -> list[int]:
    """Every sub-mask of ``mask`` (the empty one first)."""
    out, sub = [0], mask
    while sub:
        out.append(sub)
        sub = (sub - 1) & mask
    return sorted(out)


def _and_cubes(a: tuple[Cube, ...], b: tuple[Cube, ...]) -> tuple[Cube, ...]:
    return _simplify_cubes((p | q, n | m) for p, n in a for q, m in b if not (p | q) & (n | m))


def with_eventually(aut: Automaton, props: Sequence[str]) -> Automaton:
    """``aut`` AND "eventually p" for every proposition ``p`` of ``props``: the product with a
    flag set (a state is ``(q, the props seen so far)``; accepting when ``q`` is accepting and
    every flag is set).  Propositions of ``props`` that ``aut`` does not have are added.

    When ``aut`` is not stutter invariant, the new propositions add no letters to its reading:
    a letter that differs from the one before only on the new propositions is not read by
    ``aut`` (the state then also remembers the last letter), so ``X`` keeps meaning "at the
    next change of the mission's regions"; the last letter repeated forever is read.

    Parameters
    ----------
    aut : Automaton
        The mission's automaton.
    props : sequence of str
        The propositions that must each hold at some letter.

    Returns
    -------
    Automaton
        Over ``aut.propositions`` followed by the new ones; co-safety and stutter invariance
        are ``aut``'s.

    Raises
    ------
    SpecError
        When ``aut`` is not stutter invariant and has, with ``props``, more than
        ``MAX_EXACT_PROPS`` propositions.
    """
    wanted = list(dict.fromkeys(props))
    if not wanted:
        return aut
    names = list(aut.propositions) + [p for p in wanted if p not in aut.propositions]
    base = aut.restricted_to(names)
    full = sum(1 << names.index(p) for p in wanted)
    if aut.stutter_invariant:
        order, edges = _flag_product(base, full)
    else:
        if len(names) > MAX_EXACT_PROPS:
            raise SpecError(
                "a mission that is not stutter invariant (a regular expression, or LTL with X) "
                f"planned with robots' own tasks may name at most {MAX_EXACT_PROPS} regions "
                "and tasks"
            )
        order, edges = _exact_flag_product(base, full, (1 << len(aut.propositions)) - 1)
    accepting = frozenset(
        s
        for s, (q, flags, _x, read) in enumerate(order)
        if flags == full and q in aut.accepting and read
    )
    return Automaton(
        tuple(names),
        len(order),
        0,
        accepting,
        tuple(edges),
        aut.kind,
        aut.source,
        aut.stutter_invariant,
        aut.cosafe,
    )


class _States:
    """States of a product, numbered as they are found (the first is the initial one)."""

    def __init__(self, first: _Key):
        self.ids: dict[_Key, int] = {}
        self.order: list[_Key] = []
        self.id(first)

    def id(self, k: _Key) -> int:
        if k not in self.ids:
            self.ids[k] = len(self.order)
            self.order.append(k)
        return self.ids[k]


def _flag_product(aut: Automaton, full: int) -> tuple[list[_Key], list[Edge]]:
    """States ``(q, flags, -1, 1)`` and edges of :func:`with_eventually` for a stutter-invariant
    ``aut`` (over every proposition already)."""
    st = _States((aut.initial, 0, -1, 1))
    edges: list[Edge] = []
    i = 0
    while i < len(st.order):
        q, flags, _x, _read = st.order[i]
        for new in _subsets(full & ~flags):
            seen = (new, full & ~flags & ~new)  # the newly seen flags hold, the others not
            for j in aut.out_edges[q]:
                e = aut.edges[j]
                guard = _and_cubes(e.guard.cubes, (seen,))
                if guard:
                    edges.append(Edge(i, st.id((e.dst, flags | new, -1, 1)), Guard(guard)))
        i += 1
    return st.order, edges


def _exact_flag_product(aut: Automaton, full: int, own: int) -> tuple[list[_Key], list[Edge]]:
    """States ``(q, flags, last letter, read)`` and edges of :func:`with_eventually` for an
    ``aut`` that is not stutter invariant: a state before the first letter is
    ``(-1, 0, -1, 0)``; a letter equal to the last one on ``own`` but not on the flags is not
    read by ``aut`` (``read`` 0: the state is not accepting, so a cycle in which only flags
    change is never accepted; flags that only ever turn on, as a task's, lose nothing)."""
    G = len(aut.propositions)
    letters = np.arange(1 << G, dtype=np.int64)
    en = aut.enabled(letters)  # (2^G, E)
    st = _States((-1, 0, -1, 0))
    edges: list[Edge] = []
    i = 0
    while i < len(st.order):
        q, flags, last, _read = st.order[i]
        table: dict[int, np.ndarray] = {}  # destination -> the letters that lead there
        for x in range(1 << G):
            read = not (q >= 0 and x != last and (x & own) == (last & own))
            if not read:
                nexts = [q]  # only a flag changed: aut does not read the letter
            else:
                src = aut.initial if q < 0 else q
                nexts = sorted({aut.edges[j].dst for j in aut.out_edges[src] if en[x, j]})
            for d in nexts:
                k = st.id((d, flags | (x & full), x, int(read)))
                table.setdefault(k, np.zeros(1 << G, dtype=bool))[x] = True
        for k, tab in table.items():
            edges.append(Edge(i, k, Guard(_table_dnf(tab, np.ones(1 << G, dtype=bool), G))))
        i += 1
    return st.order, edges


# --------------------------------------------------------------------------------------------
# Counts in temporal missions: "at this instant, at least n robots (of a selector) are in Y"

_COUNT_PROP = re.compile(
    r"count\((?P<atom>[A-Za-z_][A-Za-z0-9_]*(?:@[A-Za-z_][A-Za-z0-9_]*)?)\)>=(?P<n>[0-9]+)\Z"
)


def count_name(atom: str, n: int) -> str:
    """The proposition "at least ``n`` robots are in ``atom``" (``Y`` or ``Y@NAME``):
    ``count(Y@NAME)>=n``."""
    return f"count({atom})>={n}"


def count_proposition(name: str) -> tuple[str, int] | None:
    """``(atom, n)`` of a count proposition ``count(Y@NAME)>=n`` (see :func:`count_name`);
    None for any other proposition."""
    m = _COUNT_PROP.match(name)
    return None if m is None else (m.group("atom"), int(m.group("n")))


#: a Boolean expression over proposition names: ("name", p), ("const", b), ("not", e),
#: ("and", e, ...), ("or", e, ...)
NameExpr = tuple[Any, ...]


def count_expression(
    text: str,
    region_names: Sequence[str] | None,
    robots: Sequence[str] | None,
    types: Sequence[str] | None,
    *,
    whole: str,
    offset: int,
    source: str | None,
    field: str | None,
) -> NameExpr:
    """A count of a temporal mission, ``count(Y) >= 2`` or ``count(Y@ground) == 3`` (the
    Boolean missions' grammar, :mod:`petriplan.spec.boolean`, without ``final``), as a
    Boolean expression over propositions ``Y``, ``Y@NAME`` and ``count(...)>=n``: comparisons
    are rewritten with ``>=`` (:func:`~petriplan.spec.boolean.canonical_counts`).

    Parameters
    ----------
    text : str
        The count alone.
    region_names, robots, types : sequence of str, optional
        The scenario's names (None: not checked; without ``robots`` the team's size is not
        checked either).
    whole : str
        The mission the count is part of, and ``offset`` where in it the count begins (errors
        point into it).
    source, field : str, optional
        Where the mission came from.

    Raises
    ------
    SpecError
        For a count that does not parse, names an unknown region, robot or type, counts
        ``final(...)`` or more robots than the team has.
    """
    from petriplan.spec import boolean as b

    def error(message: str, column: int | None) -> SpecError:
        col = offset + 1 if column is None else offset + column
        return SpecError(message, text=whole, column=col, source=source, field=field)

    try:
        f = b.parse(text, region_names, robots=robots or (), types=types or ())
    except SpecError as exc:
        raise error(exc.message, exc.column) from None
    if not isinstance(f, b.Count):
        raise error("expected count(REGION) OP N, e.g. count(Depot@ground) >= 2", None)
    if isinstance(f.atom, b.Final):
        raise error(
            "final(...) is not part of temporal missions: a count there holds at an instant, "
            "count(Y) >= 2 (at least 2 robots in Y now); write F G count(Y) >= 2 for the end",
            None,
        )
    most = f.n + (1 if f.op == ">" else 0)  # the robots the comparison may need
    if robots is not None and most > len(robots):
        raise error(
            f"'{text.strip()}' counts up to {most} robots, but the team has {len(robots)}", None
        )

    def tree(g: b.Formula) -> NameExpr:
        if isinstance(g, b.Const):
            return ("const", g.value)
        if isinstance(g, b.Visit):
            return ("name", g.region if g.who is None else f"{g.region}@{g.who}")
        if isinstance(g, b.Count) and isinstance(g.atom, b.Visit):
            v = g.atom
            return ("name", count_name(v.region if v.who is None else f"{v.region}@{v.who}", g.n))
        if isinstance(g, b.Not):
            return ("not", tree(g.arg))
        if isinstance(g, b.And | b.Or):
            return ("and" if isinstance(g, b.And) else "or", *[tree(a) for a in g.args])
        raise InternalError(f"a count rewritten to {g!r}")  # pragma: no cover

    return tree(b.canonical_counts(f))
