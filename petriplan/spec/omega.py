"""Omega-regular missions: expressions over the team's observations whose words are infinite,
``U ; (V)^w`` ("U, then V again and again forever") and unions of such terms, compiled to a
Büchi automaton here, without Spot.

Grammar: the regular expressions of :mod:`petriplan.spec.regex` (``;`` or juxtaposition is
concatenation, ``|`` union, ``*`` ``+`` ``?`` ``{n,m}`` repetition, letters ``[pred]``, ``.``,
``A``, ``!A``) plus the postfix *omega iteration* ``^w``::

    omega   := term ( "|" term )*
    term    := ( repeat ";"? )* ( repeat "^w" | "(" omega ")" )
               (a finite prefix, then an omega iteration or an omega expression in brackets)

as in ``(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w`` or ``[!Y2]* ; Y1 ; ([Y3 | Y4] ; [!Y2]*)^w``.

``(V)^w`` matches the infinite words ``v1 v2 v3 ...`` with every ``vi`` a non-empty word of V
(the empty word of V is dropped: ``(A*)^w`` is ``(A+)^w``).  Every term of an omega union ends
with an omega iteration; nothing follows one; ``^w`` is never under ``*``, ``+``, ``?``,
``{n,m}`` or another ``^w``; and V must match some non-empty word.

The expression is judged on the team's word (:mod:`petriplan.verify.temporal`): letters kept once
while they last, a plan that stops repeating its last letter forever, a lasso plan
``prefix . cycle^omega``.  The whole infinite word must match (not a prefix, as for the regular
missions): ``.* ; (Y4)^w`` is "from some point on, always Y4" (``F G Y4``) and
``(.* ; Y1 ; .* ; Y3)^w`` is "Y1 and Y3 again and again" (``G F Y1 & G F Y3``).

:func:`omega_automaton` builds the Büchi automaton: each term ``U ; (V)^w`` from the
epsilon-free NFAs of U and V (:func:`~petriplan.spec.regex.letter_nfa`) and one fresh accepting
state f that ends every V block (the standard construction of ``V^omega``; a term without U
begins at f), one fresh initial state for a union of terms; then trimmed.  States: at most
``1 + sum(|U| + |V| + 1)`` over the terms, linear in the expression except for bounded
repetitions, which are unrolled.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

from petriplan.errors import InternalError, SpecError
from petriplan.spec.automata import Automaton, Cube, Edge, Guard, trim
from petriplan.spec.regex import (
    MAX_NFA_STATES,
    TOKEN_PARTS,
    LetterNfa,
    RegexParser,
    Token,
    Tree,
    letter_nfa,
    merge_edges,
)

__all__ = [
    "OmegaRegularMission",
    "parse_omega_regex",
    "omega_automaton",
    "omega_terms",
    "is_omega",
]

#: the regular expression's tokens and ``^w`` (any ``^NAME``, so that ``^x`` is refused by name)
_OMEGA_TOKEN = re.compile(rf"\s*(?:(?P<omega>\^[A-Za-z0-9_]*)|{TOKEN_PARTS})")
#: the postfix repetitions of a regular expression (none may repeat an infinite word)
_REPEATS = ("*", "+", "?", "{")


@dataclass(frozen=True)
class OmegaRegularMission:
    """A parsed omega-regular mission: the text, its syntax tree (the regular expression's
    nodes and ``("omega", V)``) and the propositions it names, in order of appearance."""

    text: str
    tree: Tree
    propositions: tuple[str, ...]

    def __str__(self) -> str:
        return self.text

    @cached_property
    def automaton(self) -> Automaton:
        """Its Büchi automaton (:func:`omega_automaton`), which the verifier judges words on."""
        return omega_automaton(self)


def is_omega(tree: Tree) -> bool:
    """Does ``tree`` (checked by the parser) match infinite words: an omega iteration, a
    concatenation ending in one or a union of such?"""
    op = tree[0]
    if op == "omega":
        return True
    if op == "cat":
        return is_omega(tree[-1])
    if op == "alt":
        return any(is_omega(t) for t in tree[1:])
    return False


def _reads(nfa: LetterNfa) -> tuple[bool, bool]:
    """``(some word, some non-empty word)``: does the NFA match a word at all, and one with a
    letter?"""
    reached, frontier = {0}, [0]
    after_letter: set[int] = set()
    while frontier:
        s = frontier.pop()
        for e in nfa.edges:
            if e.src == s:
                after_letter.add(e.dst)
                if e.dst not in reached:
                    reached.add(e.dst)
                    frontier.append(e.dst)
    return bool(reached & nfa.finals), bool(after_letter & nfa.finals)


class _OmegaParser(RegexParser):
    """The regular-expression parser with ``^w``, checking where omega iterations may go."""

    def parse(self) -> Tree:
        tree = super().parse()
        if not is_omega(tree):
            raise self.error(
                "an omega-regular expression ends with an omega iteration: write (V)^w, "
                "e.g. '.* ; Y1 ; (.)^w' or '(.* ; Y1 ; .* ; Y3)^w'",
                self.toks[0],
            )
        return tree

    def joined(self, op: str, parts: list[Tree], starts: list[Token]) -> Tree:
        kinds = [is_omega(p) for p in parts]
        if op == "cat":
            for i, omega in enumerate(kinds[:-1]):
                if omega:
                    raise self.error(
                        "nothing can follow an omega iteration (^w makes an infinite word)",
                        starts[i + 1],
                    )
        elif any(kinds) and not all(kinds):
            i = kinds.index(False)
            raise self.error(
                "an omega term without ^w: every term of a union of omega terms ends with an "
                "omega iteration (V)^w",
                starts[i],
            )
        return super().joined(op, parts, starts)

    def postfix(self, t: Token, node: Tree) -> Tree | None:
        if t.text in _REPEATS and is_omega(node):
            raise self.error(
                f"'{t.text}' cannot repeat an infinite word (^w inside a repetition); "
                "write the repetition inside the omega iteration",
                t,
            )
        if t.kind != "omega":
            return None
        if t.text != "^w":
            raise self.error(f"unknown operator {t.text!r}: the omega iteration is ^w", t)
        if is_omega(node):
            raise self.error("^w under another ^w: an infinite word cannot be iterated", t)
        some, nonempty = _reads(letter_nfa(node, self.used, self.text))
        if not nonempty:
            what = "only the empty word" if some else "no word at all"
            raise self.error(
                f"^w needs an expression that matches a non-empty word; this one matches {what}",
                t,
            )
        self.take()
        return self.mk(t, ("omega", node), (node,))


def parse_omega_regex(
    text: str,
    region_names: Sequence[str] | None,
    *,
    source: str | None = None,
    robots: Sequence[str] | None = None,
    types: Sequence[str] | None = None,
    field: str | None = None,
) -> OmegaRegularMission:
    """Parse an omega-regular mission (grammar in the module docstring).

    Parameters
    ----------
    text : str
        The expression.
    region_names : sequence of str, optional
        The scenario's regions (None: any name is a region).
    source, field : str, optional
        Where the text came from, for error messages (default source ``omega_regex``).
    robots, types : sequence of str, optional
        The team's robot and type names, for propositions ``Y1@NAME`` and counts (without
        them, as in :func:`~petriplan.spec.regex.parse_regex`, ``Y1@NAME`` is refused and a
        count is not checked against the team's size).

    Raises
    ------
    SpecError
        With the column: a syntax error, an unknown region, robot or type (with the nearest
        name), an omega term without ``^w``, something after ``^w``, ``^w`` under a repetition
        or another ``^w``, or ``^w`` of an expression without a non-empty word.
    """
    source = "omega_regex" if source is None else source
    if not isinstance(text, str):
        raise SpecError("the omega-regular expression must be text", source=source, field=field)
    team = None if robots is None or types is None else (tuple(robots), tuple(types))
    names = None if region_names is None else tuple(region_names)
    p = _OmegaParser(text, source, field, names, team, pattern=_OMEGA_TOKEN)
    tree = p.parse()
    return OmegaRegularMission(text, tree, tuple(p.used))


def omega_terms(tree: Tree) -> list[tuple[Tree | None, Tree]]:
    """The terms ``(U, V)`` of an omega tree, whose language is the union of ``U ; V^omega``
    (U None: no prefix); concatenations are distributed over the unions they end with."""
    op = tree[0]
    if op == "omega":
        return [(None, tree[1])]
    if op == "alt":
        return [term for sub in tree[1:] for term in omega_terms(sub)]
    if op == "cat":
        prefix = tree[1:-1]
        out: list[tuple[Tree | None, Tree]] = []
        for u, v in omega_terms(tree[-1]):
            parts = (*prefix, u) if u is not None else prefix
            out.append((parts[0] if len(parts) == 1 else ("cat", *parts), v))
        return out
    raise InternalError(f"not an omega-regular tree: {op!r}")


def _term_edges(u: LetterNfa | None, v: LetterNfa, ou: int, ov: int, f: int) -> list[Edge]:
    """The edges of ``U ; V^omega``: U's states from ``ou`` (no U: the term begins at f), V's
    from ``ov``, the accepting state ``f`` that ends a V block.  From every final state of U and
    from f a V block begins (V's first letters); a letter that ends a V block also leads to f."""
    first = [e for e in v.edges if e.src == 0]

    def begin(src: int) -> list[Edge]:
        out = [Edge(src, ov + e.dst, e.guard) for e in first]
        return out + [Edge(src, f, e.guard) for e in first if e.dst in v.finals]

    edges = [] if u is None else [Edge(ou + e.src, ou + e.dst, e.guard) for e in u.edges]
    for q in [] if u is None else sorted(u.finals):
        edges += begin(ou + q)
    for e in v.edges:
        edges.append(Edge(ov + e.src, ov + e.dst, e.guard))
        if e.dst in v.finals:
            edges.append(Edge(ov + e.src, f, e.guard))
    return edges + begin(f)


def _merged(aut: Automaton) -> Automaton:
    """``aut`` with bisimilar states merged: the coarsest partition, refined from accepting /
    not accepting, in which the states of a block have, block by block, the same guards into
    the same blocks (the same language from each; the construction leaves copies of V's
    states, e.g. one per ``.*``)."""
    block = [int(s in aut.accepting) for s in range(aut.n_states)]
    while True:
        signatures = []
        for s in range(aut.n_states):
            into: dict[int, list[Cube]] = {}
            for i in aut.out_edges[s]:
                e = aut.edges[i]
                into.setdefault(block[e.dst], []).extend(e.guard.cubes)
            out = frozenset((b, Guard.of(c).cubes) for b, c in into.items())
            signatures.append((block[s], out))
        ids: dict[tuple[int, frozenset[tuple[int, tuple[Cube, ...]]]], int] = {}
        refined = [ids.setdefault(sig, len(ids)) for sig in signatures]
        if len(ids) == len(set(block)):
            break
        block = refined
    if len(set(block)) == aut.n_states:
        return aut
    # renumber the blocks in order of their first state (the initial state's block first)
    order = {b: i for i, b in enumerate(dict.fromkeys([block[aut.initial], *block]))}
    edges = merge_edges(Edge(order[block[e.src]], order[block[e.dst]], e.guard) for e in aut.edges)
    return Automaton(
        aut.propositions,
        len(order),
        0,
        frozenset(order[block[s]] for s in aut.accepting),
        edges,
        aut.kind,
        aut.source,
    )


def omega_automaton(mission: OmegaRegularMission) -> Automaton:
    """The Büchi automaton of the mission (construction in the module docstring), trimmed;
    co-safe when every accepting state has a ``true`` self-loop (a finite plan suffices)."""
    props = mission.propositions
    terms = omega_terms(mission.tree)
    edges: list[Edge] = []
    accepting: set[int] = set()
    entries: list[int] = []
    n = 0 if len(terms) == 1 else 1  # a union begins in state 0, with every term's first edges
    for u_tree, v_tree in terms:
        u = None if u_tree is None else letter_nfa(u_tree, props, mission.text)
        v = letter_nfa(v_tree, props, mission.text)
        ou, ov = n, n + (0 if u is None else u.n_states)
        f = ov + v.n_states
        n = f + 1
        if n > MAX_NFA_STATES:
            raise SpecError(
                f"the omega-regular expression needs more than {MAX_NFA_STATES} automaton "
                "states (bounded repetitions are unrolled)",
                text=mission.text,
            )
        accepting.add(f)
        entries.append(f if u is None else ou)
        edges += _term_edges(u, v, ou, ov, f)
    if len(terms) > 1:
        edges += [Edge(0, e.dst, e.guard) for e in list(edges) if e.src in entries]
    initial = entries[0] if len(terms) == 1 else 0
    aut = _merged(
        trim(
            Automaton(
                props, n, initial, frozenset(accepting), merge_edges(edges), "omega", mission.text
            )
        )
    )
    if not aut.is_terminal:
        return aut
    return Automaton(
        aut.propositions,
        aut.n_states,
        aut.initial,
        aut.accepting,
        aut.edges,
        aut.kind,
        aut.source,
        stutter_invariant=False,
        cosafe=True,
    )
