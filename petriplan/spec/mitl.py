"""Metric interval temporal logic (MITL) over the team's continuous clock: syntax tree and parser.

A mission such as ``F[0,60] Depot & G[0,300] !Y2 & F (Y1 & G[0,10] Y1)`` is judged on the
plan's timed trajectories (seconds).  Atoms are region names (a region holds at an instant when
at least one robot is in it, as for the other temporal missions; ``Y1@NAME`` for a robot or a
type of the team).  Intervals are closed, ``[a, b]`` with ``0 <= a <= b``; ``b`` may be
``inf`` (written ``[a,inf)`` or ``[a,oo)``), and an operator without an interval is unbounded,
``[0, inf)``.

Syntax (Spot's LTL, with intervals), precedence from low to high::

    formula := iff
    iff     := imp ( ("<->" | "<=>") imp )*
    imp     := or ( ("->" | "=>") imp )?                      right-associative
    or      := and ( ("|" | "||") and )*
    and     := until ( ("&" | "&&") until )*
    until   := unary ( "U" interval? until )?                 right-associative
    unary   := ("!" | "~" | "F" interval? | "G" interval?)* primary
    primary := "(" formula ")" | "true" | "false" | NAME | NAME@NAME | '"' any text '"'
    interval:= "[" number "," number "]" | "[" number "," ("inf" | "oo") ")"

Numbers are seconds, integers or decimals (``0.5``).  ``X`` is refused: there is no next
instant in continuous time.  Names that are operator words (``F``, ``G``, ``U``, ``X``...) or
not plain words are written in double quotes (:func:`needs_quotes`).  Formulas nest at most
:data:`MAX_DEPTH` levels.

This module holds the tree, the parser and the structural helpers that the verifier
(:mod:`petriplan.verify.mitl`) and the planner (:mod:`petriplan.planners.timed`) share.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from decimal import Decimal
from typing import TypeAlias

from petriplan.errors import InternalError, SpecError
from petriplan.spec.automata import proposition_problem
from petriplan.spec.measure import TreeMeasure

__all__ = [
    "INF",
    "Interval",
    "Const",
    "Atom",
    "Not",
    "And",
    "Or",
    "Eventually",
    "Always",
    "Until",
    "Mitl",
    "MitlFormula",
    "atoms",
    "children",
    "subterms",
    "conjuncts",
    "horizon",
    "nnf",
    "format_mitl",
    "seconds_text",
    "needs_quotes",
    "parse_mitl",
    "MAX_DEPTH",
    "MAX_TREE_NODES",
    "KEYWORDS",
]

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
        hi = "inf)" if self.hi == INF else f"{seconds_text(self.hi)}]"
        return f"[{seconds_text(self.lo)},{hi}"


def seconds_text(x: float) -> str:
    """``x`` (finite, >= 0) as the parser reads it back exactly: ``60``, ``0.5``, no exponent."""
    text = repr(float(x))
    if "e" in text or "E" in text:
        text = format(Decimal(text), "f")
    return text[:-2] if text.endswith(".0") else text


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


def children(t: Mitl) -> tuple[Mitl, ...]:
    """The operands of ``t`` (none for an atom or a constant)."""
    if isinstance(t, (Not, Eventually, Always)):
        return (t.child,)
    if isinstance(t, (And, Or)):
        return t.children
    if isinstance(t, Until):
        return (t.left, t.right)
    return ()


def subterms(t: Mitl) -> list[Mitl]:
    """``t`` and every subformula, each distinct one once, parents before their operands
    (depth first, left to right)."""
    out: list[Mitl] = []
    seen: set[Mitl] = set()
    stack = [t]
    while stack:
        x = stack.pop()
        if x in seen:
            continue
        seen.add(x)
        out.append(x)
        stack.extend(reversed(children(x)))
    return out


def atoms(t: Mitl) -> tuple[str, ...]:
    """The atoms of ``t``, each once, in the order they first appear."""
    return tuple(dict.fromkeys(x.name for x in subterms(t) if isinstance(x, Atom)))


def conjuncts(t: Mitl) -> tuple[Mitl, ...]:
    """The top-level conjuncts of ``t`` (nested ``&`` flattened; ``t`` itself if none)."""
    if isinstance(t, And):
        return tuple(c for k in t.children for c in conjuncts(k))
    return (t,)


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
        return f'"{t.name}"' if needs_quotes(t.name) else t.name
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


# --------------------------------------------------------------------------------------------
# the parser

#: how deeply a formula may nest (brackets open at once, and the height of its tree), and how
#: many nodes its tree may have once ``<->`` is expanded, as in the other parsers
MAX_DEPTH = 100
MAX_TREE_NODES = 250_000

#: words that are operators or constants: a region with such a name is written in quotes
KEYWORDS = frozenset({"F", "G", "U", "X", "R", "W", "M", "true", "false", "inf", "oo"})

_TOKEN = re.compile(
    r"(?P<iff><->|<=>)|(?P<imp>->|=>)|(?P<and>&&|&)|(?P<or>\|\||\|)|(?P<not>[!~])"
    r"|(?P<num>\d+(?:\.\d*)?|\.\d+)"
    r"|(?P<word>[A-Za-z_][A-Za-z0-9_]*(?:@[A-Za-z_][A-Za-z0-9_]*)?)"
    r'|(?P<quoted>"[^"]*")|(?P<punct>[()\[\],\-])'
)
_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?:@[A-Za-z_][A-Za-z0-9_]*)?")
_CANON = {"iff": "<->", "imp": "->", "and": "&", "or": "|", "not": "!"}


@dataclass(frozen=True)
class _Tok:
    kind: str  # iff imp and or not num word quoted punct end
    text: str
    col: int


def needs_quotes(name: str) -> bool:
    """Must ``name`` be written in double quotes in a MITL formula?  (Names that are not plain
    words, ``Y1@NAME`` apart, and the words the parser reads as operators: ``F``, ``G``...)"""
    return name in KEYWORDS or _WORD.fullmatch(name) is None


def _tokens(text: str, source: str | None, fld: str | None) -> list[_Tok]:
    toks: list[_Tok] = []
    pos = 0
    while pos < len(text):
        if text[pos].isspace():
            pos += 1
            continue
        m = _TOKEN.match(text, pos)
        if m is None:
            if text[pos] == '"':
                message = "the quoted name is not closed: add a '\"'"
            else:
                message = f"unexpected character {text[pos]!r} in the MITL formula"
            raise SpecError(message, text=text, column=pos + 1, source=source, field=fld)
        kind = m.lastgroup
        if kind is None:  # every alternative of _TOKEN is a named group
            raise InternalError(f"a token without a kind at column {pos + 1}")
        message = ""
        if kind == "num" and text[m.end() : m.end() + 1] in ("e", "E"):
            message = "write seconds as a plain decimal number, without an exponent: 1000, 0.5"
        elif kind == "word" and m.group() == "count" and text[m.end() :].lstrip()[:1] == "(":
            message = "counts (count(...)) are not part of MITL missions"
        if message:
            raise SpecError(message, text=text, column=pos + 1, source=source, field=fld)
        toks.append(_Tok(kind, _CANON.get(kind, m.group()), pos + 1))
        pos = m.end()
    toks.append(_Tok("end", "", len(text) + 1))
    return toks


def _found(t: _Tok) -> str:
    return "the end" if t.kind == "end" else repr(t.text)


class _Parser:
    """Recursive descent over the grammar of :func:`parse_mitl`; the recursion goes one level
    deeper per open bracket (at most MAX_DEPTH), chains of operators are read in loops."""

    def __init__(
        self,
        text: str,
        source: str | None,
        fld: str | None,
        names: tuple[str, ...] | None,
        team: tuple[tuple[str, ...], tuple[str, ...]],
    ) -> None:
        self.text, self.source, self.fld = text, source, fld
        self.toks = _tokens(text, source, fld)
        self.i = 0
        self.names = names
        self.team = team
        self.brackets = 0
        self.measure = TreeMeasure()

    def peek(self, ahead: int = 0) -> _Tok:
        return self.toks[min(self.i + ahead, len(self.toks) - 1)]

    def take(self) -> _Tok:
        t = self.toks[self.i]
        self.i = min(self.i + 1, len(self.toks) - 1)
        return t

    def error(self, msg: str, tok: _Tok, offset: int = 0) -> SpecError:
        return SpecError(
            msg, text=self.text, column=tok.col + offset, source=self.source, field=self.fld
        )

    def mk(self, tok: _Tok, node: Mitl, children: Iterable[Mitl]) -> Mitl:
        height, size = self.measure.add(node, children)
        if height > MAX_DEPTH:
            raise self.too_big(tok, f"nests more than {MAX_DEPTH} levels deep")
        if size > MAX_TREE_NODES:
            raise self.too_big(
                tok, f"has more than {MAX_TREE_NODES:,} parts once '<->' is expanded"
            )
        return node

    def too_big(self, tok: _Tok, what: str) -> SpecError:
        return self.error(f"the formula {what}; write it flatter", tok)

    def parse(self) -> Mitl:
        tree = self.p_iff()
        t = self.peek()
        if t.kind != "end":
            raise self.error(self.unexpected(t), t)
        return tree

    def unexpected(self, t: _Tok) -> str:
        """The message for a token where an operator or the end was expected."""
        if t.text == ")":
            return "unexpected ')': no '(' is open here"
        message = f"unexpected {_found(t)} (expected &, |, ->, <->, U or the end)"
        if t.kind == "word" and t.text in ("R", "W", "M"):
            message += (
                f"; the {t.text} operator is not part of MITL here: write p R q as !(!p U !q)"
            )
        elif t.text == "[":
            message += "; an interval comes right after its operator: F[0,60] p, p U[0,10] q"
        return message

    def p_iff(self) -> Mitl:
        left = self.p_imp()
        while self.peek().kind == "iff":
            t = self.take()
            right = self.p_imp()
            both = self.mk(t, And((left, right)), (left, right))
            nl = self.mk(t, Not(left), (left,))
            nr = self.mk(t, Not(right), (right,))
            neither = self.mk(t, And((nl, nr)), (nl, nr))
            left = self.mk(t, Or((both, neither)), (both, neither))
        return left

    def p_imp(self) -> Mitl:
        parts = [self.p_or()]
        toks: list[_Tok] = []
        while self.peek().kind == "imp":
            toks.append(self.take())
            if len(toks) >= MAX_DEPTH:
                raise self.too_big(toks[-1], f"nests more than {MAX_DEPTH} levels deep")
            parts.append(self.p_or())
        e = parts.pop()
        while parts:  # right-associative
            t, left = toks.pop(), parts.pop()
            nl = self.mk(t, Not(left), (left,))
            e = self.mk(t, Or((nl, e)), (nl, e))
        return e

    def p_or(self) -> Mitl:
        tok = self.peek()
        args = [self.p_and()]
        while self.peek().kind == "or":
            self.take()
            args.append(self.p_and())
        return args[0] if len(args) == 1 else self.mk(tok, Or(tuple(args)), args)

    def p_and(self) -> Mitl:
        tok = self.peek()
        args = [self.p_until()]
        while self.peek().kind == "and":
            self.take()
            args.append(self.p_until())
        return args[0] if len(args) == 1 else self.mk(tok, And(tuple(args)), args)

    def p_until(self) -> Mitl:
        parts = [self.p_unary()]
        ops: list[tuple[_Tok, Interval]] = []
        while self.peek().kind == "word" and self.peek().text == "U":
            t = self.take()
            ops.append((t, self.interval()))
            if len(ops) >= MAX_DEPTH:
                raise self.too_big(t, f"nests more than {MAX_DEPTH} levels deep")
            parts.append(self.p_unary())
        e = parts.pop()
        while parts:  # right-associative
            (t, iv), left = ops.pop(), parts.pop()
            e = self.mk(t, Until(iv, left, e), (left, e))
        return e

    def p_unary(self) -> Mitl:
        ops: list[tuple[_Tok, Interval | None]] = []
        while True:
            t = self.peek()
            if t.kind == "not":
                ops.append((self.take(), None))
            elif t.kind == "word" and t.text in ("F", "G"):
                self.take()
                ops.append((t, self.interval()))
            elif t.kind == "word" and t.text == "X":
                raise self.error(
                    "X (next) has no meaning in continuous time: there is no next instant; "
                    "say when instead, e.g. F[0,5] p",
                    t,
                )
            else:
                break
            if len(ops) >= MAX_DEPTH:
                raise self.too_big(t, f"nests more than {MAX_DEPTH} levels deep")
        e = self.p_primary()
        while ops:
            t, iv = ops.pop()
            if iv is None:
                e = self.mk(t, Not(e), (e,))
            elif t.text == "F":
                e = self.mk(t, Eventually(iv, e), (e,))
            else:
                e = self.mk(t, Always(iv, e), (e,))
        return e

    def p_primary(self) -> Mitl:
        t = self.take()
        if t.text == "(":
            self.brackets += 1
            if self.brackets > MAX_DEPTH:
                raise self.too_big(t, f"nests more than {MAX_DEPTH} brackets deep")
            e = self.p_iff()
            close = self.take()
            if close.text != ")":
                raise self.error(
                    f"expected ')' to close the '(' at column {t.col}, found {_found(close)}",
                    close,
                )
            self.brackets -= 1
            return e
        if t.kind == "word" and t.text in ("true", "false"):
            return Const(t.text == "true")
        if t.kind == "quoted":
            return self.atom(t, t.text[1:-1], 1)
        if t.kind == "word" and t.text not in KEYWORDS:
            return self.atom(t, t.text, 0)
        message = f"expected a formula (a region, true, false, '!', F, G or '('), found {_found(t)}"
        raise self.error(message + self.quote_hint(), t)

    def quote_hint(self) -> str:
        """A hint for a region whose name the parser read as an operator (``G``)."""
        if self.names is None:
            return ""
        for t in self.toks[: self.i]:
            if t.kind == "word" and t.text in KEYWORDS and t.text in self.names:
                return f'; the region {t.text} is written in double quotes, "{t.text}"'
        return ""

    def atom(self, t: _Tok, name: str, offset: int) -> Mitl:
        if not name:
            raise self.error("the quoted name is empty", t)
        if self.names is not None:
            robots, types = self.team
            problem = proposition_problem(name, self.names, robots, types)
            if problem is not None:
                message, at = problem
                raise self.error(message + self.word_hint(name), t, offset + at)
        return Atom(name)

    def word_hint(self, name: str) -> str:
        """A hint for a name that glues operators to a region: ``GF`` or ``FY1``."""
        if self.names is None or "@" in name:
            return ""
        if len(name) > 1 and set(name) <= set("FG"):
            return f"; write temporal operators apart: {' '.join(name)} p"
        if name[0] in "FGX" and name[1:] in self.names:
            return f"; write the operator apart from the region: {name[0]} {name[1:]}"
        return ""

    def interval(self) -> Interval:
        """The interval right after ``op`` (``F``, ``G`` or ``U``), or ``[0, inf)``."""
        t = self.peek()
        after = self.peek(1)
        if t.text == "(" and (
            after.text == "-" or (after.kind == "num" and self.peek(2).text == ",")
        ):
            raise self.error(
                "intervals are closed and written in square brackets: [a,b] or [a,inf)", t
            )
        if t.text != "[":
            return Interval()
        self.take()
        lo_tok = self.peek()
        lo = self.bound("lower")
        if not math.isfinite(lo):
            raise self.error(
                "the interval's lower bound must be a finite number of seconds", lo_tok
            )
        comma = self.take()
        if comma.text != ",":
            raise self.error(
                f"expected ',' and the upper bound, found {_found(comma)} (an interval is "
                "[a,b] or [a,inf))",
                comma,
            )
        hi_tok = self.peek()
        hi = self.bound("upper")
        close = self.take()
        if not math.isfinite(hi):
            if close.text == "]":
                raise self.error(
                    "infinity is never reached, so it is not in the interval: close it with "
                    f"')', [{lo_tok.text},{hi_tok.text})",
                    close,
                )
            if close.text != ")":
                raise self.error(
                    f"expected ')' to close the interval, found {_found(close)}", close
                )
        elif close.text == ")":
            raise self.error(
                "intervals are closed: write "
                f"[{lo_tok.text},{hi_tok.text}] (half-open intervals are not supported)",
                close,
            )
        elif close.text != "]":
            raise self.error(f"expected ']' to close the interval, found {_found(close)}", close)
        if lo > hi:
            raise self.error(
                f"the interval [{lo_tok.text},{hi_tok.text}] ends before it begins "
                "(write [a,b] with a <= b)",
                lo_tok,
            )
        return Interval(lo, hi)

    def bound(self, which: str) -> float:
        """One end of an interval: a number of seconds, or ``inf``/``oo`` (upper end)."""
        t = self.take()
        if t.text == "-":
            raise self.error("times are not negative: an interval's bounds are >= 0", t)
        if t.kind == "word" and t.text in ("inf", "oo"):
            return INF
        if t.kind != "num":
            found = _found(t)
            if t.text in (",", "]", ")"):
                raise self.error(f"the interval's {which} bound is missing", t)
            raise self.error(f"expected the interval's {which} bound (seconds), found {found}", t)
        value = float(t.text)
        if not math.isfinite(value):
            raise self.error(f"the number {t.text[:20]}... is too large", t)
        return value


def parse_mitl(
    text: str,
    region_names: Sequence[str] | None,
    *,
    source: str | None = None,
    field: str | None = None,
    robots: Sequence[str] = (),
    types: Sequence[str] = (),
) -> MitlFormula:
    """Parse a MITL mission (syntax in the module docstring) and check its atoms.

    Parameters
    ----------
    text:
        The formula, e.g. ``F[0,60] Depot & G !Y2``.
    region_names:
        The scenario's regions (None: names are not checked).
    source, field:
        Where the text came from, for messages (``"mitl"``).
    robots, types:
        The team's robot and type names, for atoms ``Y1@NAME``.

    Raises
    ------
    SpecError
        With the column: a syntax error, a bad interval, ``X``, an unknown region, robot or
        type, a formula nested more than :data:`MAX_DEPTH` levels.
    """
    if not isinstance(text, str) or not text.strip():
        raise SpecError(
            "the MITL formula is empty",
            text=text if isinstance(text, str) else "",
            source=source,
            field=field,
        )
    names = None if region_names is None else tuple(region_names)
    p = _Parser(text, source, field, names, (tuple(robots), tuple(types)))
    tree = p.parse()
    return MitlFormula(text, tree, atoms(tree))
