"""Boolean specifications over regions: syntax tree, parser, evaluation, printing.

Grammar (precedence from tightest to loosest: ``@`` > ``count(...) OP N`` > ``!`` > ``&`` >
``|`` > ``->`` > ``<->``)::

    iff     := implies ( "<->" implies )*          (left-associative)
    implies := or ( "->" implies )?                (right-associative)
    or      := and ( "|" and )*
    and     := unary ( "&" unary )*
    unary   := "!" unary | atom
    atom    := "true" | "false" | place | "final" "(" place ")" | count | "(" iff ")"
    place   := REGION ( "@" NAME )?
    count   := "count" "(" ( place | "final" "(" place ")" ) ")" CMP INTEGER
    CMP     := ">=" | "<=" | "==" | "!=" | ">" | "<"

``REGION`` (a *trajectory proposition*) holds when some robot is in the region at some marking
``m_0 .. m_k`` (starts and ends count); ``final(REGION)`` holds when some robot is in the region
at the last marking ``m_k``.  A *selector* ``REGION@NAME`` narrows "some robot" to the robot
called ``NAME`` or to the robots of type ``NAME`` (``Y1@r1``, ``final(Y1@ground)``); ``@`` is part
of the atom, so ``!Y1@r1`` is ``!(Y1@r1)``.  ``count(ATOM) OP N`` compares the number of
distinct robots for which ``ATOM`` holds with ``N``; the whole comparison is one atom, so
``!count(Y1) >= 2`` is ``!(count(Y1) >= 2)``.  ``INTEGER`` is a non-negative decimal literal of
at most ``MAX_COUNT``.  Whitespace may stand between any two tokens (``Y1 @ r1`` is ``Y1@r1``);
the printer writes none around ``@``.  Region, robot and type names are identifiers
``[A-Za-z_][A-Za-z0-9_]*`` other than the keywords ``true``, ``false``, ``final`` and ``count``.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import NamedTuple, TypeAlias

from petriplan.errors import InputError, InternalError, SpecError

__all__ = [
    "Formula",
    "Const",
    "Visit",
    "Final",
    "Count",
    "Atom",
    "Not",
    "And",
    "Or",
    "Implies",
    "Iff",
    "COMPARISONS",
    "KEYWORDS",
    "MAX_COUNT",
    "MAX_DEPTH",
    "NAME_PATTERN",
    "parse",
    "evaluate",
    "evaluate_team",
    "evaluate_with",
    "map_atoms",
    "atoms",
    "regions_used",
    "selectors_used",
    "canonical_counts",
    "format_formula",
    "rename_regions",
]

KEYWORDS = frozenset({"true", "false", "final", "count"})
#: how deeply a formula may nest: the height of its syntax tree, and the number of parentheses
#: open at once.  Far above any mission written by hand; keeps every recursive pass over the
#: tree (printing, evaluation, clause forms) well inside Python's recursion limit.
MAX_DEPTH = 100
#: the largest integer a count may be compared with in a written formula
MAX_COUNT = 10**6
#: the comparison operators of a count, in the order the tokenizer tries them
COMPARISONS = (">=", "<=", "==", "!=", ">", "<")
NAME_PATTERN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


class Formula:
    """Base class of the syntax tree.  Nodes are frozen and hashable (structural equality)."""

    def __str__(self) -> str:
        return format_formula(self)


@dataclass(frozen=True)
class Const(Formula):
    """The constant ``true`` or ``false``."""

    value: bool


@dataclass(frozen=True)
class Visit(Formula):
    """Some robot (``who`` is None), robot ``who`` or a robot of type ``who`` is in ``region``
    at some marking of the plan."""

    region: str
    who: str | None = None


@dataclass(frozen=True)
class Final(Formula):
    """Some robot (``who`` is None), robot ``who`` or a robot of type ``who`` is in ``region``
    at the final marking."""

    region: str
    who: str | None = None


@dataclass(frozen=True)
class Count(Formula):
    """The number of distinct robots for which ``atom`` holds, compared by ``op`` with ``n``.

    Parameters
    ----------
    atom : Visit or Final
        What each robot is counted for (its ``who`` narrows the robots counted).
    op : str
        One of :data:`COMPARISONS`.
    n : int
        A non-negative integer.

    Raises
    ------
    SpecError
        For another kind of atom, an unknown operator or a negative or non-integer ``n``.
    """

    atom: Visit | Final
    op: str
    n: int

    def __post_init__(self) -> None:
        if not isinstance(self.atom, Visit | Final):
            raise SpecError(f"a count counts a Visit or a Final atom, not {self.atom!r}")
        if self.op not in COMPARISONS:
            raise SpecError(f"unknown comparison {self.op!r} (use one of {', '.join(COMPARISONS)})")
        if isinstance(self.n, bool) or not isinstance(self.n, int) or self.n < 0:
            raise SpecError(f"a count compares with a non-negative integer, not {self.n!r}")


#: the leaves of a formula that stand for facts about the plan
Atom: TypeAlias = Visit | Final | Count


@dataclass(frozen=True)
class Not(Formula):
    """Negation."""

    arg: Formula


@dataclass(frozen=True)
class And(Formula):
    """Conjunction of two or more formulas."""

    args: tuple[Formula, ...]


@dataclass(frozen=True)
class Or(Formula):
    """Disjunction of two or more formulas."""

    args: tuple[Formula, ...]


@dataclass(frozen=True)
class Implies(Formula):
    """``left -> right``."""

    left: Formula
    right: Formula


@dataclass(frozen=True)
class Iff(Formula):
    """``left <-> right``."""

    left: Formula
    right: Formula


# --------------------------------------------------------------------------------------------
# Tokenizer and parser

_TOKEN = re.compile(
    r"(?P<ws>\s+)|(?P<iff><->)|(?P<imp>->)|(?P<cmp>>=|<=|==|!=|>|<)|(?P<op>[!&|()@])"
    r"|(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<int>[0-9]+)|(?P<bad>.)",
    re.S,
)
_KINDS = {"iff": "<->", "imp": "->", "cmp": "cmp", "int": "int", "name": "name"}
_HINTS = {
    "~": " (use '!' for negation)",
    "=": " (use '->' or '<->')",
    "-": " (did you mean '->'?)",
}


class _Tok(NamedTuple):
    kind: str  # "name", "int", "cmp", "!", "&", "|", "(", ")", "@", "->", "<->", "end"
    text: str
    col: int  # 1-based


def _bad_hint(value: str, previous: _Tok | None) -> str:
    if previous is not None and previous.kind == "cmp":
        if value == "-":
            return " (a count compares with a non-negative integer)"
        if value == "=":
            return " (write a comparison without spaces: '>=', '<=', '==', '!=')"
    return _HINTS.get(value, "")


def _tokenize(text: str, source: str | None, field: str | None) -> list[_Tok]:
    toks: list[_Tok] = []
    append = toks.append
    for m in _TOKEN.finditer(text):
        kind = m.lastgroup
        if kind == "ws":
            continue
        value = m.group()
        if kind == "bad":
            hint = _bad_hint(value, toks[-1] if toks else None)
            raise SpecError(
                f"unexpected character {value!r}{hint}",
                text=text,
                column=m.start() + 1,
                source=source,
                field=field,
            )
        if kind == "op":
            append(_Tok(value, value, m.start() + 1))
        else:
            append(_Tok(_KINDS[kind or "name"], value, m.start() + 1))
    toks.append(_Tok("end", "", len(text) + 1))
    return toks


def _names(values: Iterable[str], what: str) -> tuple[str, ...]:
    if isinstance(values, str):
        raise InputError(f"`{what}` must be a collection of names, not one string {values!r}")
    return tuple(dict.fromkeys(values))


class _Parser:
    def __init__(
        self,
        text: str,
        regions: frozenset[str] | None,
        selectors: tuple[tuple[str, ...], tuple[str, ...]],
        source: str | None,
        field: str | None,
    ) -> None:
        self.text = text
        self.regions = regions
        self.robots, self.types = selectors
        self.source = source
        self.field = field
        self.toks = _tokenize(text, source, field)
        self.i = 0
        self.parens = 0
        #: id of each inner node -> its height (leaves: 1)
        self.heights: dict[int, int] = {}

    def error(self, message: str, tok: _Tok) -> SpecError:
        return SpecError(
            message, text=self.text, column=tok.col, source=self.source, field=self.field
        )

    @property
    def tok(self) -> _Tok:
        return self.toks[self.i]

    def take(self) -> _Tok:
        t = self.toks[self.i]
        self.i += 1
        return t

    def expect(self, kind: str, what: str) -> _Tok:
        if self.tok.kind != kind:
            raise self.error(f"expected {what}, found {self._describe(self.tok)}", self.tok)
        return self.take()

    @staticmethod
    def _describe(tok: _Tok) -> str:
        if tok.kind == "end":
            return "the end of the formula"
        return f"'{tok.text}'"

    def misplaced(self, tok: _Tok) -> SpecError | None:
        """The error for a comparison or a selector where neither can stand, else None."""
        if tok.kind == "cmp":
            hint = " (did you mean '<->'?)" if tok.text in ("<", "<=") else ""
            return self.error(f"a comparison '{tok.text}' can only follow count(...){hint}", tok)
        if tok.kind == "@":
            return self.error(
                "a selector '@NAME' follows a region name: write Y1@r1, final(Y1@r1), "
                "count(Y1@ground) >= 2",
                tok,
            )
        return None

    def parse(self) -> Formula:
        if self.tok.kind == "end":
            raise self.error("empty formula", self.tok)
        f = self.parse_iff()
        if self.tok.kind != "end":
            if self.tok.kind == ")":
                raise self.error("unbalanced ')'", self.tok)
            raise self.misplaced(self.tok) or self.error(
                f"expected an operator (& | -> <->), found {self._describe(self.tok)}", self.tok
            )
        return f

    def too_deep(self, tok: _Tok) -> SpecError:
        return self.error(
            f"the formula nests more than {MAX_DEPTH} levels deep (each '(', '!', '&', '|', "
            "'->' and '<->' inside another adds one); write it flatter",
            tok,
        )

    def node(self, f: Formula, children: Iterable[Formula], tok: _Tok) -> Formula:
        """``f`` with its height recorded; refused beyond MAX_DEPTH (at ``tok``)."""
        h = 1 + max(self.heights.get(id(c), 1) for c in children)
        if h > MAX_DEPTH:
            raise self.too_deep(tok)
        self.heights[id(f)] = h
        return f

    def parse_iff(self) -> Formula:
        left = self.parse_implies()
        while self.tok.kind == "<->":
            tok = self.take()
            right = self.parse_implies()
            left = self.node(Iff(left, right), (left, right), tok)
        return left

    def parse_implies(self) -> Formula:
        parts = [self.parse_or()]
        toks = []
        while self.tok.kind == "->":
            toks.append(self.take())
            if len(toks) >= MAX_DEPTH:
                raise self.too_deep(toks[-1])
            parts.append(self.parse_or())
        f = parts.pop()
        while parts:  # right-associative
            left = parts.pop()
            f = self.node(Implies(left, f), (left, f), toks.pop())
        return f

    def parse_or(self) -> Formula:
        tok = self.tok
        args = [self.parse_and()]
        while self.tok.kind == "|":
            self.take()
            args.append(self.parse_and())
        return args[0] if len(args) == 1 else self.node(Or(tuple(args)), args, tok)

    def parse_and(self) -> Formula:
        tok = self.tok
        args = [self.parse_unary()]
        while self.tok.kind == "&":
            self.take()
            args.append(self.parse_unary())
        return args[0] if len(args) == 1 else self.node(And(tuple(args)), args, tok)

    def parse_unary(self) -> Formula:
        nots = []
        while self.tok.kind == "!":
            nots.append(self.take())
            if len(nots) >= MAX_DEPTH:
                raise self.too_deep(nots[-1])
        f = self.parse_atom()
        while nots:
            f = self.node(Not(f), (f,), nots.pop())
        return f

    def region(self, tok: _Tok) -> str:
        name = tok.text
        if name in KEYWORDS:
            raise self.error(f"'{name}' is a keyword, not a region name", tok)
        if self.regions is not None and name not in self.regions:
            known = ", ".join(sorted(self.regions)) or "none"
            raise self.error(f"unknown region '{name}' (known regions: {known})", tok)
        return name

    def selector(self, tok: _Tok) -> str:
        name = tok.text
        if name in KEYWORDS:
            raise self.error(f"'{name}' is a keyword, not a robot or type name", tok)
        is_robot, is_type = name in self.robots, name in self.types
        if is_robot and is_type:
            raise self.error(f"'{name}' names both a robot and a type", tok)
        if not (is_robot or is_type):
            robots = ", ".join(self.robots) or "none"
            types = ", ".join(self.types) or "none"
            raise self.error(
                f"unknown robot or type '{name}' (robots: {robots}; types: {types})", tok
            )
        return name

    def place(self, what: str) -> tuple[str, str | None]:
        """``REGION ( "@" NAME )?``; ``what`` says where, for the message."""
        name = self.region(self.expect("name", what))
        if self.tok.kind != "@":
            return name, None
        self.take()
        return name, self.selector(self.expect("name", "a robot or type name after '@'"))

    def selector_outside(self, keyword: str) -> SpecError:
        return self.error(
            f"a selector goes inside {keyword}(...): write final(Y1@r1), count(Y1@ground) >= 2",
            self.tok,
        )

    def parse_final(self) -> Final:
        self.take()  # "final"
        self.expect("(", "'(' after 'final'")
        region, who = self.place("a region name inside final(...)")
        if self.tok.kind != ")":
            raise self.error(
                f"final(...) takes exactly one region name, found {self._describe(self.tok)}",
                self.tok,
            )
        self.take()
        return Final(region, who)

    def parse_count(self) -> Count:
        self.take()  # "count"
        open_tok = self.expect("(", "'(' after 'count'")
        tok = self.tok
        if tok.kind == "name" and tok.text == "count":
            raise self.error("count(...) takes a region or final(...), not another count", tok)
        atom: Visit | Final
        if tok.kind == "name" and tok.text == "final":
            atom = self.parse_final()
        else:
            atom = Visit(*self.place("a region name or final(...) inside count(...)"))
        if self.tok.kind != ")":
            raise self.error(
                f"expected ')' to close the '(' at column {open_tok.col}: count(...) takes "
                f"exactly one region or final(...), found {self._describe(self.tok)}",
                self.tok,
            )
        self.take()
        if self.tok.kind == "@":
            raise self.selector_outside("count")
        op = self.expect("cmp", "a comparison (>= <= == != > <) after count(...)")
        number = self.expect("int", f"a non-negative integer after '{op.text}'")
        digits = number.text.lstrip("0") or "0"
        if len(digits) > len(str(MAX_COUNT)) or int(digits) > MAX_COUNT:
            shown = digits if len(digits) <= 20 else digits[:20] + "..."
            raise self.error(f"the count bound {shown} is too large (at most {MAX_COUNT})", number)
        return Count(atom, op.text, int(digits))

    def parse_paren(self) -> Formula:
        tok = self.take()
        self.parens += 1
        if self.parens > MAX_DEPTH:  # the parser recurses once a '('
            raise self.too_deep(tok)
        f = self.parse_iff()
        self.parens -= 1
        if self.tok.kind != ")":
            raise self.error(
                f"expected ')' to close the '(' at column {tok.col}, "
                f"found {self._describe(self.tok)}",
                self.tok,
            )
        self.take()
        return f

    def parse_atom(self) -> Formula:
        tok = self.tok
        if tok.kind == "(":
            return self.parse_paren()
        if tok.kind == "name":
            if tok.text in ("true", "false"):
                self.take()
                return Const(tok.text == "true")
            if tok.text in ("final", "count"):
                f: Formula = self.parse_final() if tok.text == "final" else self.parse_count()
                if self.tok.kind == "@":
                    raise self.selector_outside(tok.text)
                return f
            return Visit(*self.place("a region name"))
        if tok.kind == "end":
            raise self.error("unexpected end of the formula: an operand is missing", tok)
        raise self.misplaced(tok) or self.error(
            f"expected a region, 'final(...)', 'count(...)', '!' or '(', found '{tok.text}'",
            tok,
        )


def parse(
    text: str,
    regions: Iterable[str] | None = None,
    *,
    robots: Iterable[str] = (),
    types: Iterable[str] = (),
    source: str | None = None,
    field: str | None = None,
) -> Formula:
    """Parse ``text`` into a :class:`Formula`.

    Parameters
    ----------
    text : str
        The Boolean mission (``!Y2 & final(Y1)``, ``count(final(Depot@ground)) >= 2``...).
    regions : iterable of str, optional
        The scenario's regions; names outside it are rejected.
    robots, types : iterable of str, optional
        The scenario's robot names and type names: the only names a selector ``@NAME`` may
        use (none by default, so that any selector is refused).
    source, field : str, optional
        Where the text came from, for messages.

    Raises
    ------
    SpecError
        For a syntax error, an unknown region, an unknown or ambiguous selector or a count
        bound above :data:`MAX_COUNT`, with the 1-based column of the offending character.
    """
    if not isinstance(text, str):
        raise SpecError(
            f"a specification must be a string, not {type(text).__name__}",
            source=source,
            field=field,
        )
    known = frozenset(regions) if regions is not None else None
    selectors = (_names(robots, "robots"), _names(types, "types"))
    return _Parser(text, known, selectors, source, field).parse()


# --------------------------------------------------------------------------------------------
# Semantics


def evaluate_with(f: Formula, atom_value: Callable[[Atom], bool]) -> bool:
    """Truth value of ``f`` with each atom's value given by ``atom_value``."""

    def ev(g: Formula) -> bool:
        if isinstance(g, Const):
            return g.value
        if isinstance(g, Visit | Final | Count):
            return atom_value(g)
        if isinstance(g, Not):
            return not ev(g.arg)
        if isinstance(g, And):
            return all(ev(a) for a in g.args)
        if isinstance(g, Or):
            return any(ev(a) for a in g.args)
        if isinstance(g, Implies):
            return (not ev(g.left)) or ev(g.right)
        if isinstance(g, Iff):
            return ev(g.left) == ev(g.right)
        raise TypeError(f"not a formula node: {g!r}")

    return ev(f)


def _is_team_atom(a: Atom) -> bool:
    return isinstance(a, Count) or a.who is not None


def evaluate(f: Formula, visited: Iterable[str], final: Iterable[str]) -> bool:
    """Truth value of ``f`` given the visited regions and the regions occupied at the end.

    Raises
    ------
    InputError
        When ``f`` has selectors or counts: those need each robot's observations
        (:func:`evaluate_team`).
    """
    team = sorted(format_formula(a) for a in atoms(f) if _is_team_atom(a))
    if team:
        raise InputError(
            f"the formula has selectors or counts ({', '.join(team[:3])}); a set of visited "
            "regions cannot decide them: use evaluate_team with each robot's observations"
        )
    vis = frozenset(visited)
    fin = frozenset(final)

    def value(a: Atom) -> bool:
        if isinstance(a, Count):  # pragma: no cover - refused above
            raise InternalError(f"a count reached evaluate: {a!r}")
        return a.region in (vis if isinstance(a, Visit) else fin)

    return evaluate_with(f, value)


def _compare(k: int, op: str, n: int) -> bool:
    if op == ">=":
        return k >= n
    if op == "<=":
        return k <= n
    if op == "==":
        return k == n
    if op == "!=":
        return k != n
    if op == ">":
        return k > n
    return k < n


def evaluate_team(
    f: Formula,
    visits: Mapping[str, Iterable[str]],
    finals: Mapping[str, Iterable[str]],
    types: Mapping[str, str],
) -> bool:
    """Truth value of ``f`` given what each robot did.

    Parameters
    ----------
    f : Formula
        Any formula, with or without selectors and counts.
    visits, finals : mapping of str to iterable of str
        For each robot (by name), the regions it visited / occupies at the end; a robot
        missing from one of them visited / ends in no region.
    types : mapping of str to str
        Each robot's type.  The team is every robot named in ``types``, ``visits`` or
        ``finals``.

    Returns
    -------
    bool
        ``REGION@x`` holds when some robot named ``x`` or of type ``x`` visited ``REGION``
        (``final`` likewise); a count counts the distinct robots for which its atom holds.
    """
    robots = tuple(dict.fromkeys([*types, *visits, *finals]))
    vis = {r: frozenset(visits.get(r, ())) for r in robots}
    fin = {r: frozenset(finals.get(r, ())) for r in robots}
    cache: dict[Atom, bool] = {}

    def holders(a: Visit | Final) -> int:
        seen = vis if isinstance(a, Visit) else fin
        return sum(
            1
            for r in robots
            if (a.who is None or a.who == r or types.get(r) == a.who) and a.region in seen[r]
        )

    def value(a: Atom) -> bool:
        if a not in cache:
            cache[a] = (
                _compare(holders(a.atom), a.op, a.n) if isinstance(a, Count) else (holders(a) > 0)
            )
        return cache[a]

    return evaluate_with(f, value)


def atoms(f: Formula) -> frozenset[Atom]:
    """The :class:`Visit`, :class:`Final` and :class:`Count` atoms occurring in ``f`` (a count
    as itself, not its inner atom)."""
    out: set[Atom] = set()
    stack = [f]
    while stack:
        g = stack.pop()
        if isinstance(g, Visit | Final | Count):
            out.add(g)
        elif isinstance(g, Not):
            stack.append(g.arg)
        elif isinstance(g, And | Or):
            stack.extend(g.args)
        elif isinstance(g, Implies | Iff):
            stack.extend((g.left, g.right))
    return frozenset(out)


def _base(a: Atom) -> Visit | Final:
    return a.atom if isinstance(a, Count) else a


def regions_used(f: Formula) -> frozenset[str]:
    """The region names occurring in ``f`` (inside counts too, without selectors)."""
    return frozenset(_base(a).region for a in atoms(f))


def selectors_used(f: Formula) -> frozenset[str]:
    """The robot and type names the selectors of ``f`` use (inside counts too)."""
    return frozenset(w for a in atoms(f) if (w := _base(a).who) is not None)


_PREC = {Iff: 1, Implies: 2, Or: 3, And: 4, Not: 5}


def _format_place(a: Visit | Final) -> str:
    place = a.region if a.who is None else f"{a.region}@{a.who}"
    return place if isinstance(a, Visit) else f"final({place})"


def format_formula(f: Formula) -> str:
    """Print ``f`` in the input syntax with the fewest parentheses that keep its meaning."""

    def prec(g: Formula) -> int:
        return _PREC.get(type(g), 6)

    def wrap(g: Formula, min_prec: int) -> str:
        s = fmt(g)
        return f"({s})" if prec(g) < min_prec else s

    def fmt(g: Formula) -> str:
        if isinstance(g, Const):
            return "true" if g.value else "false"
        if isinstance(g, Visit | Final):
            return _format_place(g)
        if isinstance(g, Count):
            return f"count({_format_place(g.atom)}) {g.op} {g.n}"
        if isinstance(g, Not):
            return "!" + wrap(g.arg, 5)
        if isinstance(g, And):
            return " & ".join(wrap(a, 5) for a in g.args)
        if isinstance(g, Or):
            return " | ".join(wrap(a, 4) for a in g.args)
        if isinstance(g, Implies):
            return f"{wrap(g.left, 3)} -> {wrap(g.right, 2)}"
        if isinstance(g, Iff):
            return f"{wrap(g.left, 1)} <-> {wrap(g.right, 2)}"
        raise TypeError(f"not a formula node: {g!r}")

    return fmt(f)


def map_atoms(f: Formula, fn: Callable[[Atom], Formula]) -> Formula:
    """``f`` with every atom ``a`` replaced by ``fn(a)`` (the rest rebuilt as it was)."""
    if isinstance(f, Visit | Final | Count):
        return fn(f)
    if isinstance(f, Not):
        return Not(map_atoms(f.arg, fn))
    if isinstance(f, And):
        return And(tuple(map_atoms(a, fn) for a in f.args))
    if isinstance(f, Or):
        return Or(tuple(map_atoms(a, fn) for a in f.args))
    if isinstance(f, Implies):
        return Implies(map_atoms(f.left, fn), map_atoms(f.right, fn))
    if isinstance(f, Iff):
        return Iff(map_atoms(f.left, fn), map_atoms(f.right, fn))
    return f


def rename_regions(f: Formula, mapping: Mapping[str, str]) -> Formula:
    """Return ``f`` with region names replaced through ``mapping`` (others kept; selectors
    unchanged)."""

    def place(a: Visit | Final) -> Visit | Final:
        return type(a)(mapping.get(a.region, a.region), a.who)

    def rename(a: Atom) -> Formula:
        return Count(place(a.atom), a.op, a.n) if isinstance(a, Count) else place(a)

    return map_atoms(f, rename)


def _canonical_count(c: Count) -> Formula:
    def at_least(k: int) -> Formula:
        if k == 0:
            return Const(True)
        return c.atom if k == 1 else Count(c.atom, ">=", k)

    def negate(g: Formula) -> Formula:
        return Const(not g.value) if isinstance(g, Const) else Not(g)

    n = c.n
    if c.op == ">=":
        return at_least(n)
    if c.op == ">":
        return at_least(n + 1)
    if c.op == "<":
        return negate(at_least(n))
    if c.op == "<=":
        return negate(at_least(n + 1))
    if c.op == "==":
        return negate(at_least(1)) if n == 0 else And((at_least(n), negate(at_least(n + 1))))
    # "!=": the negation of "=="
    return at_least(1) if n == 0 else Or((negate(at_least(n)), at_least(n + 1)))


def canonical_counts(f: Formula) -> Formula:
    """``f`` with every count rewritten with ``>=`` only.

    ``c > n`` becomes ``c >= n+1``, ``c < n`` ``!(c >= n)``, ``c <= n`` ``!(c >= n+1)``,
    ``c == n`` ``c >= n & !(c >= n+1)`` and ``c != n`` ``!(c >= n) | c >= n+1``; then
    ``c >= 0`` is ``true`` and ``c >= 1`` the counted atom itself.  So every count left is
    ``count(...) >= n`` with ``n >= 2``, and a formula without counts comes back equal.
    """
    return map_atoms(f, lambda a: _canonical_count(a) if isinstance(a, Count) else a)
