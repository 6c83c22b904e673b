"""Regular missions: regular expressions over the team's observations (the seed's first class,
"visit y1, then y2"), compiled to an automaton here (Thompson's construction), without Spot.

Grammar (``;`` is concatenation, ``|`` union; postfix operators bind tightest)::

    regex   := union
    union   := concat ( "|" concat )*
    concat  := repeat ( ";"? repeat )*       (juxtaposition concatenates too: "A B" = "A ; B")
    repeat  := primary ( "*" | "+" | "?" | "{" n "}" | "{" n "," "}" | "{" n "," m "}" )*
    primary := "(" regex ")" | "[" pred "]" | "." | "true" | "false" | "!"? REGION
    pred    := a Boolean formula over regions: ! & | -> <-> ( ) true false

Each *letter* of the team's word is the set of regions occupied by at least one robot, kept once
while it lasts (the word of :mod:`petriplan.verify.temporal`).  A predicate ``[...]`` matches one
letter: ``A`` holds when region A is in it.  ``.`` matches any letter, ``A`` is short for
``[A]`` and ``!A`` for ``[!A]``.  The mission holds when a *prefix* of the team's word matches
the expression; the first letter is the team's observation at its start.  So:

* "visit y1, then y2": ``.* ; y1 ; .* ; y2``
* "from y1 go to y2, then y3, avoiding y4 and y5": ``y1 ; [!y4 & !y5]* ; y2 ; [!y4 & !y5]* ; y3``
  (with ``[!y3 & ...]`` in the first star if y3 must not come before y2)
* "reach A and B at the same time, never passing C": ``[!C]* ; [A & B & !C]``

In a team of named robots and types, ``A@r1`` (robot r1 is in A) and ``A@ground`` (some
robot of type ground is in A) are propositions too, and so are counts:
``[count(Depot) >= 2]`` holds at a letter when at least two robots are in Depot at once
(``count(Y@ground) == 3``: exactly three ground robots; comparisons ``>= <= == != > <``).

Regular missions are co-safe by construction: the planners look for a finite plan.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from petriplan.errors import InternalError, SpecError
from petriplan.spec.automata import (
    Automaton,
    Cube,
    Edge,
    Guard,
    count_expression,
    expr_dnf,
    letter_mask,
    proposition_problem,
    trim,
)
from petriplan.spec.measure import TreeMeasure

__all__ = [
    "RegularMission",
    "RegexParser",
    "Token",
    "TOKEN_PARTS",
    "tokens",
    "LetterNfa",
    "letter_nfa",
    "merge_edges",
    "parse_regex",
    "regex_automaton",
    "regex_matches",
    "MAX_NFA_STATES",
    "MAX_DEPTH",
    "MAX_TREE_NODES",
]

#: bounded repetitions are unrolled; the NFA may not grow beyond this
#: a regex tree or a Boolean expression over region names: nested tuples (see RegexParser)
Tree = tuple[Any, ...]

MAX_NFA_STATES = 5000
#: brackets open at once, and the height of the syntax tree (as in the Boolean missions)
MAX_DEPTH = 100
#: nodes of a syntax tree once '<->' is expanded (it repeats both of its sides)
MAX_TREE_NODES = 250_000

#: the tokens of a regular expression; ``extra`` (``(?P<kind>...)|``) adds more kinds in front
TOKEN_PARTS = (
    r"(?P<iff><->)|(?P<imp>->)|(?P<cmp>>=|<=|==|!=|>|<)|(?P<num>\d+)"
    r"|(?P<name>[A-Za-z_][A-Za-z0-9_]*(?:@[A-Za-z_][A-Za-z0-9_]*)?)"
    r"|(?P<op>[!&|()\[\];*+?.{},])"
)
_TOKEN = re.compile(rf"\s*(?:{TOKEN_PARTS})")


@dataclass(frozen=True)
class Token:
    """A token of a regular expression: its kind, its text and its column (from 1)."""

    kind: str
    text: str
    col: int


@dataclass(frozen=True)
class RegularMission:
    """A parsed regular mission: the text, its syntax tree and the regions it names."""

    text: str
    tree: Tree
    propositions: tuple[str, ...]

    def __str__(self) -> str:
        return self.text


def tokens(
    text: str, source: str | None, fld: str | None, pattern: re.Pattern[str] = _TOKEN
) -> list[Token]:
    """The tokens of ``text`` (``pattern``: the regular expression's, or one with more kinds of
    :data:`TOKEN_PARTS`), then an ``end`` token; :class:`SpecError` at a character that starts
    none."""
    toks: list[Token] = []
    pos = 0
    while pos < len(text):
        if text[pos].isspace():
            pos += 1
            continue
        m = pattern.match(text, pos)
        if not m or m.end() == pos:
            raise SpecError(
                f"unexpected character {text[pos]!r} in the regular expression",
                text=text,
                column=pos + 1,
                source=source,
                field=fld,
            )
        kind = m.lastgroup
        if kind is None:  # every alternative of _TOKEN is a named group
            raise InternalError(f"a token without a kind at column {pos + 1}")
        tok = m.group(kind)
        col = m.start(kind) + 1
        toks.append(Token("op" if kind in ("iff", "imp") else kind, tok, col))
        pos = m.end()
    toks.append(Token("end", "", len(text) + 1))
    return toks


class RegexParser:
    """Regex trees: ("pred", boolexpr), ("cat", a, b, ...), ("alt", a, b, ...), ("star", a),
    ("plus", a), ("opt", a), ("rep", a, n, m|None).  Boolean expressions over names:
    ("name", str, col), ("const", bool), ("not", e), ("and", ...), ("or", ...)."""

    def __init__(
        self,
        text: str,
        source: str | None,
        fld: str | None,
        names: tuple[str, ...] | None,
        team: tuple[Sequence[str], Sequence[str]] | None = None,
        pattern: re.Pattern[str] = _TOKEN,
    ) -> None:
        self.text, self.source, self.fld = text, source, fld
        self.toks = tokens(text, source, fld, pattern)
        self.i = 0
        self.names = names
        self.team = team  # (robot names, type names)
        self.used: list[str] = []
        self.brackets = 0
        self.measure = TreeMeasure()

    def peek(self) -> Token:
        return self.toks[self.i]

    def take(self) -> Token:
        t = self.toks[self.i]
        self.i += 1
        return t

    def error(self, msg: str, tok: Token | None = None) -> SpecError:
        tok = tok or self.peek()
        return SpecError(msg, text=self.text, column=tok.col, source=self.source, field=self.fld)

    def expect(self, text: str, what: str) -> Token:
        t = self.take()
        if t.text != text:
            found = "the end" if t.kind == "end" else repr(t.text)
            raise self.error(f"expected {what}, found {found}", t)
        return t

    def parse(self) -> Tree:
        if self.peek().kind == "end":
            raise self.error("the regular expression is empty")
        tree = self.union()
        t = self.peek()
        if t.kind != "end":
            hint = (
                " (write a predicate on one letter in brackets: [A & B])"
                if t.text
                in (
                    "&",
                    "->",
                    "<->",
                )
                else ""
            )
            raise self.error(f"unexpected {t.text!r} (expected ';', '|' or the end){hint}", t)
        return tree

    # bounds: the parser recurses once per open bracket; every tree keeps within MAX_DEPTH
    # levels and MAX_TREE_NODES nodes (a '<->' repeats both its sides)
    def too_big(self, tok: Token, what: str) -> SpecError:
        return self.error(f"the regular expression {what}; write it flatter or split it", tok)

    def mk(self, tok: Token, node: Tree, children: Iterable[object]) -> Tree:
        height, size = self.measure.add(node, children)
        if height > MAX_DEPTH:
            raise self.too_big(tok, f"nests more than {MAX_DEPTH} levels deep")
        if size > MAX_TREE_NODES:
            raise self.too_big(tok, f"has more than {MAX_TREE_NODES:,} parts once expanded")
        return node

    def open(self, tok: Token) -> None:
        self.brackets += 1
        if self.brackets > MAX_DEPTH:
            raise self.too_big(tok, f"nests more than {MAX_DEPTH} brackets deep")

    def close(self, text: str, what: str) -> Token:
        self.brackets -= 1
        return self.expect(text, what)

    def union(self) -> Tree:
        starts = [self.peek()]
        parts = [self.concat()]
        while self.peek().text == "|":
            self.take()
            starts.append(self.peek())
            parts.append(self.concat())
        return self.joined("alt", parts, starts)

    def starts_letter(self, t: Token) -> bool:
        """Can ``t`` begin a letter (a primary)?  Then it continues a concatenation without
        ``;``: no expression that parses with ``;`` alone has such a token there."""
        return t.kind == "name" or t.text in ("(", "[", ".", "!")

    def concat(self) -> Tree:
        starts = [self.peek()]
        parts = [self.repeat()]
        while self.peek().text == ";" or self.starts_letter(self.peek()):
            if self.peek().text == ";":
                self.take()
            starts.append(self.peek())
            parts.append(self.repeat())
        return self.joined("cat", parts, starts)

    def joined(self, op: str, parts: list[Tree], starts: list[Token]) -> Tree:
        """``(op, *parts)`` (``"alt"`` or ``"cat"``), or the one part; ``starts``: the first
        token of each part (a subclass checks the parts there)."""
        return parts[0] if len(parts) == 1 else self.mk(starts[0], (op, *parts), parts)

    def postfix(self, t: Token, node: Tree) -> Tree | None:
        """A postfix operator that a subclass adds at ``t`` after ``node`` (None: none here)."""
        return None

    def repeat(self) -> Tree:
        node = self.primary()
        while True:
            t = self.peek()
            extended = self.postfix(t, node)
            if extended is not None:
                node = extended
            elif t.text == "*":
                self.take()
                node = self.mk(t, ("star", node), (node,))
            elif t.text == "+":
                self.take()
                node = self.mk(t, ("plus", node), (node,))
            elif t.text == "?":
                self.take()
                node = self.mk(t, ("opt", node), (node,))
            elif t.text == "{":
                self.take()
                n_tok = self.take()
                if n_tok.kind != "num":
                    raise self.error("expected a repetition count", n_tok)
                n = int(n_tok.text)
                m: int | None = n
                if self.peek().text == ",":
                    self.take()
                    m = int(self.take().text) if self.peek().kind == "num" else None
                close = self.expect("}", "'}' to close the repetition")
                if m is not None and m < n:
                    raise self.error(f"the repetition {{{n},{m}}} has max < min", close)
                node = self.mk(t, ("rep", node, n, m), (node,))
            else:
                return node

    def primary(self) -> Tree:
        t = self.peek()
        if t.text == "(":
            self.open(self.take())
            node = self.union()
            self.close(")", "')'")
            return node
        if t.text == "[":
            self.open(self.take())
            e = self.p_iff()
            self.close("]", "']' to close the predicate")
            return self.mk(t, ("pred", e), (e,))
        if t.text == ".":
            self.take()
            return ("pred", ("const", True))
        if t.text == "!" or t.kind == "name":
            e = self.p_unary()
            return self.mk(t, ("pred", e), (e,))
        found = "the end" if t.kind == "end" else repr(t.text)
        raise self.error(f"expected a letter ([pred], '.', a region or '('), found {found}", t)

    # predicates
    def p_iff(self) -> Tree:
        left = self.p_imp()
        while self.peek().text == "<->":
            t = self.take()
            right = self.p_imp()
            both = self.mk(t, ("and", left, right), (left, right))
            nl, nr = self.mk(t, ("not", left), (left,)), self.mk(t, ("not", right), (right,))
            neither = self.mk(t, ("and", nl, nr), (nl, nr))
            left = self.mk(t, ("or", both, neither), (both, neither))
        return left

    def p_imp(self) -> Tree:
        parts = [self.p_or()]
        toks = []
        while self.peek().text == "->":
            toks.append(self.take())
            if len(toks) >= MAX_DEPTH:
                raise self.too_big(toks[-1], f"nests more than {MAX_DEPTH} levels deep")
            parts.append(self.p_or())
        e = parts.pop()
        while parts:  # right-associative
            t, left = toks.pop(), parts.pop()
            nl = self.mk(t, ("not", left), (left,))
            e = self.mk(t, ("or", nl, e), (nl, e))
        return e

    def p_or(self) -> Tree:
        tok = self.peek()
        args = [self.p_and()]
        while self.peek().text == "|":
            self.take()
            args.append(self.p_and())
        return args[0] if len(args) == 1 else self.mk(tok, ("or", *args), args)

    def p_and(self) -> Tree:
        tok = self.peek()
        args = [self.p_unary()]
        while self.peek().text == "&":
            self.take()
            args.append(self.p_unary())
        return args[0] if len(args) == 1 else self.mk(tok, ("and", *args), args)

    def p_unary(self) -> Tree:
        nots = []
        while self.peek().text == "!":
            nots.append(self.take())
            if len(nots) >= MAX_DEPTH:
                raise self.too_big(nots[-1], f"nests more than {MAX_DEPTH} levels deep")
        e = self.p_atom()
        while nots:
            e = self.mk(nots.pop(), ("not", e), (e,))
        return e

    def p_atom(self) -> Tree:
        t = self.take()
        if t.text in ("(", "["):
            self.open(t)
            e = self.p_iff()
            self.close(")" if t.text == "(" else "]", "')'" if t.text == "(" else "']'")
            return e
        if t.kind == "name":
            if t.text in ("true", "false"):
                return ("const", t.text == "true")
            if t.text == "count" and self.peek().text == "(":
                return self.count(t)
            if self.names is not None:
                robots, types = self.team if self.team is not None else (None, None)
                problem = proposition_problem(t.text, self.names, robots, types)
                if problem is not None:
                    message, offset = problem
                    raise self.error(message, Token(t.kind, t.text, t.col + offset))
            if t.text not in self.used:
                self.used.append(t.text)
            return ("name", t.text)
        found = "the end" if t.kind == "end" else repr(t.text)
        raise self.error(f"expected a region, '!', 'true', 'false' or '(', found {found}", t)

    def count(self, t: Token) -> Tree:
        """``count(Y@NAME) OP N``, read as propositions ``count(Y@NAME)>=n``
        (:func:`~petriplan.spec.automata.count_expression`)."""
        open_tok = self.take()
        depth = 1
        while depth:
            tok = self.take()
            if tok.kind == "end":
                raise self.error(f"expected ')' to close the '(' at column {open_tok.col}", tok)
            depth += {"(": 1, ")": -1}.get(tok.text, 0)
        op = self.take()
        if op.kind != "cmp":
            raise self.error("expected a comparison (>= <= == != > <) after count(...)", op)
        n = self.take()
        if n.kind != "num":
            raise self.error("expected a non-negative integer after the comparison", n)
        robots, types = self.team if self.team is not None else (None, None)
        span = self.text[t.col - 1 : n.col - 1 + len(n.text)]
        expr = count_expression(
            span,
            self.names,
            robots,
            types,
            whole=self.text,
            offset=t.col - 1,
            source=self.source,
            field=self.fld,
        )
        for name in _names_of(expr):
            if name not in self.used:
                self.used.append(name)
        return expr


def _names_of(e: Tree) -> list[str]:
    """The proposition names of a Boolean expression, in order."""
    if e[0] == "name":
        return [e[1]]
    if e[0] == "const":
        return []
    return [n for a in e[1:] for n in _names_of(a)]


def parse_regex(
    text: str,
    region_names: Sequence[str] | None = None,
    *,
    robots: Sequence[str] | None = None,
    types: Sequence[str] | None = None,
    source: str | None = "regex",
    field: str | None = None,
) -> RegularMission:
    """Parse a regular mission (grammar in the module docstring); raises :class:`SpecError`
    with the column of a syntax error, an unknown region, robot or type, or a count.

    ``Y1@NAME`` is a proposition: robot NAME, or some robot of type NAME, is in region Y1 (the
    names checked against ``robots`` and ``types``; without them it is refused)."""
    if not isinstance(text, str):
        raise SpecError("the regular expression must be text", source=source, field=field)
    team = None if robots is None or types is None else (tuple(robots), tuple(types))
    names = None if region_names is None else tuple(region_names)
    p = RegexParser(text, source, field, names, team)
    tree = p.parse()
    return RegularMission(text, tree, tuple(p.used))


# --------------------------------------------------------------------------------------------
# Thompson construction


class _Nfa:
    def __init__(self, text: str):
        self.eps: list[list[int]] = []
        self.sym: list[list[tuple[Tree, int]]] = []  # (boolexpr, dst)
        self.text = text

    def new(self) -> int:
        if len(self.eps) >= MAX_NFA_STATES:
            raise SpecError(
                f"the regular expression needs more than {MAX_NFA_STATES} automaton states "
                "(bounded repetitions are unrolled)",
                text=self.text,
            )
        self.eps.append([])
        self.sym.append([])
        return len(self.eps) - 1

    def build(self, node: Tree) -> tuple[int, int]:
        op = node[0]
        if op == "pred":
            s, e = self.new(), self.new()
            self.sym[s].append((node[1], e))
            return s, e
        if op == "cat":
            parts = [self.build(sub) for sub in node[1:]]
            for a, b in zip(parts, parts[1:], strict=False):
                self.eps[a[1]].append(b[0])
            return parts[0][0], parts[-1][1]
        if op == "alt":
            s, e = self.new(), self.new()
            for sub in node[1:]:
                a = self.build(sub)
                self.eps[s].append(a[0])
                self.eps[a[1]].append(e)
            return s, e
        if op in ("star", "plus", "opt"):
            s, e = self.new(), self.new()
            a = self.build(node[1])
            self.eps[s].append(a[0])
            self.eps[a[1]].append(e)
            if op in ("star", "opt"):
                self.eps[s].append(e)
            if op in ("star", "plus"):
                self.eps[a[1]].append(a[0])
            return s, e
        if op == "rep":
            _, sub, n, m = node
            s = e = self.new()
            for _ in range(n):
                a = self.build(sub)
                self.eps[e].append(a[0])
                e = a[1]
            if m is None:
                a = self.build(("star", sub))
                self.eps[e].append(a[0])
                e = a[1]
            else:
                end = self.new()
                self.eps[e].append(end)
                for _ in range(m - n):
                    a = self.build(sub)
                    self.eps[e].append(a[0])
                    self.eps[a[1]].append(end)
                    e = a[1]
                e = end
            return s, e
        raise InternalError(f"unknown regular-expression node {op!r}")  # pragma: no cover

    def closure(self, states: Iterable[int]) -> frozenset[int]:
        seen = set(states)
        stack = list(seen)
        while stack:
            s = stack.pop()
            for t in self.eps[s]:
                if t not in seen:
                    seen.add(t)
                    stack.append(t)
        return frozenset(seen)


def _index_expr(e: Tree, index: dict[str, int]) -> Tree:
    op = e[0]
    if op == "name":
        return ("var", index[e[1]])
    if op == "const":
        return e
    return (op, *[_index_expr(a, index) for a in e[1:]])


def _holds(e: Tree, letter: frozenset[str]) -> bool:
    op = e[0]
    if op == "name":
        return e[1] in letter
    if op == "const":
        return bool(e[1])
    if op == "not":
        return not _holds(e[1], letter)
    if op == "and":
        return all(_holds(a, letter) for a in e[1:])
    return any(_holds(a, letter) for a in e[1:])


@dataclass(frozen=True)
class LetterNfa:
    """An NFA without epsilon moves over letters (bit masks over the expression's
    propositions): states ``0 .. n_states - 1``, state 0 initial, ``finals`` the states where a
    match ends (0 among them when the empty word matches).  ``edges`` hold one cube of a
    letter's predicate each, in the order of the construction (:func:`merge_edges` joins
    them)."""

    n_states: int
    finals: frozenset[int]
    edges: tuple[Edge, ...]


def letter_nfa(tree: Tree, propositions: Sequence[str], text: str) -> LetterNfa:
    """The NFA of a regular-expression ``tree`` over ``propositions`` (Thompson's construction,
    then epsilon-closure: its states are the start and every target of a letter edge).
    ``text`` is the expression, for the error about its size."""
    nfa = _Nfa(text)
    start, end = nfa.build(tree)
    index = {p: g for g, p in enumerate(propositions)}
    keep = [start] + sorted({d for lst in nfa.sym for _, d in lst} - {start})
    new_id = {s: i for i, s in enumerate(keep)}
    edges: list[Edge] = []
    finals: set[int] = set()
    cache: dict[int, tuple[Cube, ...]] = {}
    for q in keep:
        cl = nfa.closure([q])
        if end in cl:
            finals.add(new_id[q])
        for r in sorted(cl):
            for expr, dst in nfa.sym[r]:
                key = id(expr)
                if key not in cache:
                    cache[key] = expr_dnf(_index_expr(expr, index), text)
                cubes = cache[key]
                if cubes:
                    edges.append(Edge(new_id[q], new_id[dst], Guard(cubes)))
    return LetterNfa(len(keep), frozenset(finals), tuple(edges))


def merge_edges(edges: Iterable[Edge]) -> tuple[Edge, ...]:
    """Parallel edges (same source and target) merged into one guard, sorted by (src, dst)."""
    merged: dict[tuple[int, int], list[Cube]] = {}
    for e in edges:
        merged.setdefault((e.src, e.dst), []).extend(e.guard.cubes)
    return tuple(Edge(s, d, Guard.of(c)) for (s, d), c in sorted(merged.items()))


def regex_automaton(mission: RegularMission) -> Automaton:
    """The Büchi automaton of "some prefix of the word matches": the expression's NFA
    (:func:`letter_nfa`) whose final states are accepting with a ``true`` self-loop."""
    nfa = letter_nfa(mission.tree, mission.propositions, mission.text)
    loops = [Edge(a, a, Guard(((0, 0),))) for a in sorted(nfa.finals)]
    aut = Automaton(
        mission.propositions,
        nfa.n_states,
        0,
        nfa.finals,
        merge_edges([*nfa.edges, *loops]),
        "regex",
        mission.text,
        stutter_invariant=False,
        cosafe=True,
    )
    return trim(aut)


def regex_matches(
    mission: RegularMission,
    prefix: Sequence[Iterable[str]],
    cycle: Sequence[Iterable[str]] = (),
) -> bool:
    """Does some prefix of ``prefix . cycle^omega`` match?  (An empty ``cycle`` repeats the
    last letter of ``prefix``.)  Simulates the Thompson automaton directly: independent of
    :func:`regex_automaton`, for the verifier."""
    nfa = _Nfa(mission.text)
    start, end = nfa.build(mission.tree)
    pre = [frozenset(x) for x in prefix]
    cyc = [frozenset(x) for x in cycle] or ([pre[-1]] if pre else [])
    current = nfa.closure([start])
    if end in current:
        return True
    seen: set[tuple[int, frozenset[int]]] = set()

    def advance(states: frozenset[int], letter: frozenset[str]) -> frozenset[int]:
        nxt = [d for s in states for expr, d in nfa.sym[s] if _holds(expr, letter)]
        return nfa.closure(nxt)

    for letter in pre:
        current = advance(current, letter)
        if end in current:
            return True
        if not current:
            return False
    if not cyc:
        return False
    i = 0
    while True:
        key = (i, current)
        if key in seen:
            return False
        seen.add(key)
        current = advance(current, cyc[i])
        if end in current:
            return True
        if not current:
            return False
        i = (i + 1) % len(cyc)


def letters_of(mission: RegularMission, regions: Iterable[Iterable[str]]) -> list[int]:
    """Letters (bit masks over ``mission.propositions``) of region-name sets."""
    return [letter_mask(r, mission.propositions) for r in regions]
