"""Boolean specifications over regions: syntax tree, parser, evaluation, printing.

Grammar (precedence from tightest to loosest: ``!`` > ``&`` > ``|`` > ``->`` > ``<->``)::

    iff     := implies ( "<->" implies )*          (left-associative)
    implies := or ( "->" implies )?                (right-associative)
    or      := and ( "|" and )*
    and     := unary ( "&" unary )*
    unary   := "!" unary | atom
    atom    := "true" | "false" | REGION | "final" "(" REGION ")" | "(" iff ")"

``REGION`` (a *trajectory proposition*) holds when some robot is in the region at some marking
``m_0 .. m_k`` (starts and ends count); ``final(REGION)`` holds when some robot is in the region
at the last marking ``m_k``.  Region names are identifiers ``[A-Za-z_][A-Za-z0-9_]*`` other than
the keywords ``true``, ``false`` and ``final``.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import NamedTuple

from petriplan.errors import SpecError

__all__ = [
    "Formula",
    "Const",
    "Visit",
    "Final",
    "Not",
    "And",
    "Or",
    "Implies",
    "Iff",
    "KEYWORDS",
    "MAX_DEPTH",
    "NAME_PATTERN",
    "parse",
    "evaluate",
    "atoms",
    "regions_used",
    "format_formula",
]

KEYWORDS = frozenset({"true", "false", "final"})
#: how deeply a formula may nest: the height of its syntax tree, and the number of parentheses
#: open at once.  Far above any mission written by hand; keeps every recursive pass over the
#: tree (printing, evaluation, clause forms) well inside Python's recursion limit.
MAX_DEPTH = 100
NAME_PATTERN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


class Formula:
    """Base class of the syntax tree.  Nodes are frozen and hashable (structural equality)."""

    def __str__(self) -> str:
        return format_formula(self)


@dataclass(frozen=True)
class Const(Formula):
    value: bool


@dataclass(frozen=True)
class Visit(Formula):
    """Some robot is in ``region`` at some marking of the plan."""

    region: str


@dataclass(frozen=True)
class Final(Formula):
    """Some robot is in ``region`` at the final marking."""

    region: str


@dataclass(frozen=True)
class Not(Formula):
    arg: Formula


@dataclass(frozen=True)
class And(Formula):
    args: tuple[Formula, ...]


@dataclass(frozen=True)
class Or(Formula):
    args: tuple[Formula, ...]


@dataclass(frozen=True)
class Implies(Formula):
    left: Formula
    right: Formula


@dataclass(frozen=True)
class Iff(Formula):
    left: Formula
    right: Formula


# --------------------------------------------------------------------------------------------
# Tokenizer and parser

_TOKEN = re.compile(
    r"(?P<ws>\s+)|(?P<iff><->)|(?P<imp>->)|(?P<op>[!&|()])|(?P<name>[A-Za-z_][A-Za-z0-9_]*)"
    r"|(?P<bad>.)",
    re.S,
)
_KINDS = {"iff": "<->", "imp": "->"}


class _Tok(NamedTuple):
    kind: str  # "name", "!", "&", "|", "(", ")", "->", "<->", "end"
    text: str
    col: int  # 1-based


def _tokenize(text: str, source: str | None, field: str | None) -> list[_Tok]:
    toks: list[_Tok] = []
    append = toks.append
    for m in _TOKEN.finditer(text):
        kind = m.lastgroup
        if kind == "ws":
            continue
        value = m.group()
        if kind == "bad":
            hint = {
                "~": " (use '!' for negation)",
                "=": " (use '->' or '<->')",
                "<": " (did you mean '<->'?)",
                "-": " (did you mean '->'?)",
            }.get(value, "")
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
            append(_Tok(_KINDS.get(kind or "", "name"), value, m.start() + 1))
    toks.append(_Tok("end", "", len(text) + 1))
    return toks


class _Parser:
    def __init__(
        self,
        text: str,
        regions: frozenset[str] | None,
        source: str | None,
        field: str | None,
    ) -> None:
        self.text = text
        self.regions = regions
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

    def parse(self) -> Formula:
        if self.tok.kind == "end":
            raise self.error("empty formula", self.tok)
        f = self.parse_iff()
        if self.tok.kind != "end":
            if self.tok.kind == ")":
                raise self.error("unbalanced ')'", self.tok)
            raise self.error(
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

    def parse_atom(self) -> Formula:
        tok = self.tok
        if tok.kind == "(":
            self.take()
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
        if tok.kind == "name":
            if tok.text == "true":
                self.take()
                return Const(True)
            if tok.text == "false":
                self.take()
                return Const(False)
            if tok.text == "final":
                self.take()
                self.expect("(", "'(' after 'final'")
                name_tok = self.expect("name", "a region name inside final(...)")
                name = self.region(name_tok)
                if self.tok.kind != ")":
                    raise self.error(
                        "final(...) takes exactly one region name, found "
                        f"{self._describe(self.tok)}",
                        self.tok,
                    )
                self.take()
                return Final(name)
            self.take()
            return Visit(self.region(tok))
        if tok.kind == "end":
            raise self.error("unexpected end of the formula: an operand is missing", tok)
        raise self.error(f"expected a region, 'final(...)', '!' or '(', found '{tok.text}'", tok)


def parse(
    text: str,
    regions: Iterable[str] | None = None,
    *,
    source: str | None = None,
    field: str | None = None,
) -> Formula:
    """Parse ``text`` into a :class:`Formula`.

    Parameters
    ----------
    text : str
        The Boolean mission (``!Y2 & final(Y1)``...).
    regions : iterable of str, optional
        The scenario's regions; names outside it are rejected.
    source, field : str, optional
        Where the text came from, for messages.

    Raises
    ------
    SpecError
        For a syntax error or an unknown region, with the 1-based column of the offending
        character.
    """
    if not isinstance(text, str):
        raise SpecError(
            f"a specification must be a string, not {type(text).__name__}",
            source=source,
            field=field,
        )
    known = frozenset(regions) if regions is not None else None
    return _Parser(text, known, source, field).parse()


# --------------------------------------------------------------------------------------------
# Semantics


def evaluate(f: Formula, visited: Iterable[str], final: Iterable[str]) -> bool:
    """Truth value of ``f`` given the visited regions and the regions occupied at the end."""
    vis = frozenset(visited)
    fin = frozenset(final)

    def ev(g: Formula) -> bool:
        if isinstance(g, Const):
            return g.value
        if isinstance(g, Visit):
            return g.region in vis
        if isinstance(g, Final):
            return g.region in fin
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


def atoms(f: Formula) -> frozenset[Formula]:
    """The :class:`Visit` and :class:`Final` atoms occurring in ``f``."""
    out: set[Formula] = set()
    stack = [f]
    while stack:
        g = stack.pop()
        if isinstance(g, Visit | Final):
            out.add(g)
        elif isinstance(g, Not):
            stack.append(g.arg)
        elif isinstance(g, And | Or):
            stack.extend(g.args)
        elif isinstance(g, Implies | Iff):
            stack.extend((g.left, g.right))
    return frozenset(out)


def regions_used(f: Formula) -> frozenset[str]:
    return frozenset(a.region for a in atoms(f))  # type: ignore[attr-defined]


_PREC = {Iff: 1, Implies: 2, Or: 3, And: 4, Not: 5}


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
        if isinstance(g, Visit):
            return g.region
        if isinstance(g, Final):
            return f"final({g.region})"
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


def rename_regions(f: Formula, mapping: Mapping[str, str]) -> Formula:
    """Return ``f`` with region names replaced through ``mapping`` (others kept)."""
    if isinstance(f, Visit):
        return Visit(mapping.get(f.region, f.region))
    if isinstance(f, Final):
        return Final(mapping.get(f.region, f.region))
    if isinstance(f, Not):
        return Not(rename_regions(f.arg, mapping))
    if isinstance(f, And):
        return And(tuple(rename_regions(a, mapping) for a in f.args))
    if isinstance(f, Or):
        return Or(tuple(rename_regions(a, mapping) for a in f.args))
    if isinstance(f, Implies):
        return Implies(rename_regions(f.left, mapping), rename_regions(f.right, mapping))
    if isinstance(f, Iff):
        return Iff(rename_regions(f.left, mapping), rename_regions(f.right, mapping))
    return f
