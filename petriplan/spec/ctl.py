"""CTL and CTL* state formulas over regions: a parser, a syntax tree and its classification.

Syntax (textbook; docs/ctl.md): atomic propositions are region names and ``Y1@NAME`` (robot
NAME, or some robot of type NAME, is in Y1), as in the other mission languages; a name that is
an operator word (``A``, ``E``, ``X``, ``F``, ``G``, ``U``, ``R``, ``AG`` ...) is written in
double quotes, ``"A"``.  ``true``, ``false``, ``!``, ``&``, ``|``, ``->``, ``<->``,
parentheses or brackets.  Path quantifiers ``E`` (some run) and ``A`` (every run), temporal
operators ``X``, ``F``, ``G`` (unary) and ``U``, ``R`` (binary); the words ``EX EF EG AX AF AG``
are a quantifier and an operator.  Precedence, tightest first: the unary operators (``!``,
``E``, ``A``, ``X``, ``F``, ``G``), then ``U`` and ``R`` (right-associative), ``&``, ``|``,
``->`` (right-associative), ``<->``.  So ``AG EF home`` is ``A G (E F home)``, ``E[!Y2 U Y1]``
is ``E (!Y2 U Y1)`` and ``E (F G Y1)`` needs its parentheses only for readability.

A *state formula* is one whose every temporal operator lies under a quantifier; every formula
given to :func:`parse_ctl` must be one.  It is **CTL** when every quantifier is followed at once
by one temporal operator whose arguments are state formulas (``E[p U q]``, ``AG EF p``), and an
**LTL path formula under one quantifier** when it is ``E phi`` or ``A phi`` with ``phi`` free of
quantifiers.  CTL* allows anything else (``AG E (F G Y1)``, ``E (G F Y1 & G !Y2)``).
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

from petriplan.errors import SpecError
from petriplan.spec.automata import proposition_problem

__all__ = [
    "Ctl",
    "CtlFormula",
    "parse_ctl",
    "format_ctl",
    "is_state",
    "is_ctl_node",
    "negated",
    "subformulas",
    "MAX_DEPTH",
    "QUANTIFIERS",
    "PATH_OPS",
]

#: how deeply a formula may nest (brackets and unary operators)
MAX_DEPTH = 100
QUANTIFIERS = ("E", "A")
#: the temporal (path) operators: unary X F G, binary U R
PATH_OPS = ("X", "F", "G", "U", "R")
_BOOL = ("not", "and", "or", "->", "<->")
_WORDS = {"EX", "EF", "EG", "AX", "AF", "AG"}
_KEYWORDS = {"E", "A", "X", "F", "G", "U", "R", "true", "false"} | _WORDS
_LEX = re.compile(
    r'(?P<q>"(?:[^"\\]|\\.)*")'
    r"|(?P<id>[A-Za-z_][A-Za-z0-9_]*(?:@[A-Za-z_][A-Za-z0-9_]*)?)"
    r"|(?P<op><->|->|[!&|()\[\]])"
)


@dataclass(frozen=True)
class Ctl:
    """A node of a CTL* syntax tree.

    ``op`` is ``"ap"`` (``name`` set), ``"true"``, ``"false"``, ``"not"``, ``"and"``, ``"or"``,
    ``"->"``, ``"<->"``, a quantifier ``"E"``/``"A"`` (one argument: a path formula), or a
    temporal operator ``"X"``, ``"F"``, ``"G"`` (one argument), ``"U"``, ``"R"`` (two).
    ``column`` (1-based, not compared) is where the node's operator stands in the text.
    """

    op: str
    args: tuple[Ctl, ...] = ()
    name: str | None = None
    column: int = field(default=0, compare=False)

    def __str__(self) -> str:
        return format_ctl(self)


@dataclass(frozen=True)
class CtlFormula:
    """A parsed CTL / CTL* state formula.

    Attributes
    ----------
    text : str
        The text as given.
    tree : Ctl
        Its syntax tree.
    propositions : tuple of str
        The propositions it names, in order of first appearance.
    is_ctl : bool
        Every quantifier is followed at once by one temporal operator over state formulas.
    quantifier : str or None
        ``"E"`` or ``"A"`` when the formula is one quantifier over a quantifier-free path
        formula (an LTL formula), else None.
    """

    text: str
    tree: Ctl
    propositions: tuple[str, ...]
    is_ctl: bool
    quantifier: str | None

    @property
    def path(self) -> Ctl | None:
        """The LTL path formula under the top-level quantifier (None unless
        :attr:`quantifier`)."""
        return self.tree.args[0] if self.quantifier is not None else None

    def __str__(self) -> str:
        return format_ctl(self.tree)


@dataclass(frozen=True)
class _Tok:
    kind: str  # "id", "q" (a quoted name), "op", "end"
    text: str
    col: int


def _tokens(text: str, source: str | None, fld: str | None) -> list[_Tok]:
    out: list[_Tok] = []
    pos = 0
    while pos < len(text):
        if text[pos].isspace():
            pos += 1
            continue
        m = _LEX.match(text, pos)
        if m is None or m.lastgroup is None:
            raise SpecError(
                f"unexpected character {text[pos]!r} in the formula",
                text=text,
                column=pos + 1,
                source=source,
                field=fld,
            )
        tok = m.group()
        if m.lastgroup == "q":
            tok = re.sub(r"\\(.)", r"\1", tok[1:-1])
        out.append(_Tok(m.lastgroup, tok, pos + 1))
        pos = m.end()
    out.append(_Tok("end", "", len(text) + 1))
    return out


class _Parser:
    def __init__(self, text: str, source: str | None, fld: str | None) -> None:
        self.text, self.source, self.fld = text, source, fld
        self.toks = _tokens(text, source, fld)
        self.i = 0
        self.depth = 0

    def peek(self) -> _Tok:
        return self.toks[self.i]

    def take(self) -> _Tok:
        t = self.toks[self.i]
        self.i += 1
        return t

    def error(self, msg: str, col: int) -> SpecError:
        return SpecError(msg, text=self.text, column=col, source=self.source, field=self.fld)

    def deeper(self, tok: _Tok) -> None:
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise self.error(f"the formula nests more than {MAX_DEPTH} levels deep", tok.col)

    def parse(self) -> Ctl:
        if self.peek().kind == "end":
            raise self.error("the formula is empty", 1)
        tree = self.iff()
        t = self.peek()
        if t.kind != "end":
            raise self.error(f"unexpected {t.text!r} (expected an operator or the end)", t.col)
        return tree

    def iff(self) -> Ctl:
        left = self.imp()
        while self.peek().text == "<->" and self.peek().kind == "op":
            t = self.take()
            left = Ctl("<->", (left, self.imp()), column=t.col)
        return left

    def imp(self) -> Ctl:
        left = self.disj()
        if self.peek().text == "->" and self.peek().kind == "op":
            t = self.take()
            self.deeper(t)
            right = self.imp()
            self.depth -= 1
            return Ctl("->", (left, right), column=t.col)
        return left

    def disj(self) -> Ctl:
        parts = [self.conj()]
        col = self.peek().col
        while self.peek().text == "|" and self.peek().kind == "op":
            self.take()
            parts.append(self.conj())
        return parts[0] if len(parts) == 1 else Ctl("or", tuple(parts), column=col)

    def conj(self) -> Ctl:
        parts = [self.until()]
        col = self.peek().col
        while self.peek().text == "&" and self.peek().kind == "op":
            self.take()
            parts.append(self.until())
        return parts[0] if len(parts) == 1 else Ctl("and", tuple(parts), column=col)

    def until(self) -> Ctl:
        left = self.unary()
        t = self.peek()
        if t.kind == "id" and t.text in ("U", "R"):
            self.take()
            self.deeper(t)
            right = self.until()
            self.depth -= 1
            return Ctl(t.text, (left, right), column=t.col)
        return left

    def unary(self) -> Ctl:
        t = self.peek()
        ops: list[str] = []
        if t.kind == "op" and t.text == "!":
            ops = ["not"]
        elif t.kind == "id" and t.text in _WORDS:
            ops = [t.text[0], t.text[1]]
        elif t.kind == "id" and t.text in ("E", "A", "X", "F", "G"):
            ops = [t.text]
        if not ops:
            return self.primary()
        self.take()
        self.deeper(t)
        inner = self.unary()
        self.depth -= 1
        for op in reversed(ops):
            inner = Ctl(op, (inner,), column=t.col)
        return inner

    def primary(self) -> Ctl:
        t = self.take()
        if t.kind == "op" and t.text in ("(", "["):
            self.deeper(t)
            inner = self.iff()
            close = ")" if t.text == "(" else "]"
            c = self.take()
            if c.text != close or c.kind != "op":
                found = "the end" if c.kind == "end" else repr(c.text)
                raise self.error(
                    f"expected {close!r} to close column {t.col}, found {found}", c.col
                )
            self.depth -= 1
            return inner
        if t.kind == "id" and t.text in ("true", "false"):
            return Ctl(t.text, column=t.col)
        if t.kind == "q" or (t.kind == "id" and t.text not in _KEYWORDS):
            if not t.text:
                raise self.error("an empty quoted name", t.col)
            return Ctl("ap", name=t.text, column=t.col)
        if t.kind == "end":
            raise self.error("the formula ends where an operand was expected", t.col)
        what = f"the operator {t.text!r}" if t.kind == "id" else repr(t.text)
        hint = ' (a region of that name is written in double quotes, "A")' if t.kind == "id" else ""
        raise self.error(f"expected a region, 'true', 'false' or '(', found {what}{hint}", t.col)


def subformulas(t: Ctl) -> Iterator[Ctl]:
    """Every node of ``t``, children before their parents."""
    for a in t.args:
        yield from subformulas(a)
    yield t


def is_state(t: Ctl) -> bool:
    """Is ``t`` a state formula: every temporal operator under a quantifier?"""
    if t.op in PATH_OPS:
        return False
    if t.op in QUANTIFIERS or not t.args:
        return True
    return all(is_state(a) for a in t.args)


def is_ctl_node(t: Ctl) -> bool:
    """Is ``t`` a CTL quantifier node: ``E``/``A`` followed by one temporal operator whose
    arguments are state formulas?"""
    if t.op not in QUANTIFIERS:
        return False
    inner = t.args[0]
    return inner.op in PATH_OPS and all(is_state(a) for a in inner.args)


def _quantifier_free(t: Ctl) -> bool:
    return all(n.op not in QUANTIFIERS for n in subformulas(t))


def _first_path_op(t: Ctl) -> Ctl | None:
    """The first temporal operator of ``t`` outside every quantifier."""
    if t.op in PATH_OPS:
        return t
    if t.op in QUANTIFIERS:
        return None
    for a in t.args:
        found = _first_path_op(a)
        if found is not None:
            return found
    return None


def negated(t: Ctl) -> Ctl:
    """``!t``, a double negation removed."""
    if t.op == "not":
        return t.args[0]
    return Ctl("not", (t,), column=t.column)


def _props(t: Ctl) -> tuple[str, ...]:
    out: list[str] = []
    for n in subformulas(t):
        if n.op == "ap" and n.name is not None and n.name not in out:
            out.append(n.name)
    return tuple(out)


def parse_ctl(
    text: str,
    region_names: Sequence[str] | None = None,
    *,
    star: bool = True,
    robots: Sequence[str] | None = None,
    types: Sequence[str] | None = None,
    source: str | None = "ctl",
    field: str | None = None,
) -> CtlFormula:
    """Parse a CTL (``star=False``) or CTL* state formula (syntax in the module docstring).

    Parameters
    ----------
    text : str
        The formula.
    region_names : sequence of str, optional
        The scenario's regions: every proposition must be one of them or ``Y1@NAME`` with
        NAME in ``robots`` or ``types`` (not checked when None).
    star : bool
        Accept CTL*; with False a formula that is not CTL is refused at the operator that
        makes it so.
    robots, types : sequence of str, optional
        The team's robot and type names (for ``Y1@NAME``).
    source, field : str, optional
        Where the text came from, for error messages.

    Raises
    ------
    SpecError
        With the column: a syntax error, a temporal operator outside every quantifier, a
        formula that is not CTL (``star=False``) or an unknown proposition.
    """
    if not isinstance(text, str) or not text.strip():
        raise SpecError("the formula is empty", text=text or "", source=source, field=field)
    tree = _Parser(text, source, field).parse()

    def fail(msg: str, col: int) -> SpecError:
        return SpecError(msg, text=text, column=col, source=source, field=field)

    loose = _first_path_op(tree)
    if loose is not None:
        raise fail(
            f"the temporal operator {loose.op} is not under a path quantifier: write "
            f"E (...) for some run or A (...) for every run",
            loose.column,
        )
    is_ctl = True
    for n in subformulas(tree):
        if n.op in QUANTIFIERS and not is_ctl_node(n):
            is_ctl = False
            if not star:
                raise fail(
                    "not CTL: a path quantifier must be followed by exactly one of X, F, G, U, "
                    "R over state formulas (check it as CTL* with `ctlstar`)",
                    n.column,
                )
        if n.op in ("X", "F", "G", "U", "R") and not all(is_state(a) for a in n.args):
            is_ctl = False
    props = _props(tree)
    if region_names is not None:
        for n in subformulas(tree):
            if n.op != "ap" or n.name is None:
                continue
            problem = proposition_problem(n.name, region_names, robots, types)
            if problem is not None:
                raise fail(problem[0], n.column + problem[1])
    quantifier = None
    if tree.op in QUANTIFIERS and _quantifier_free(tree.args[0]) and not is_state(tree.args[0]):
        quantifier = tree.op
    return CtlFormula(text, tree, props, is_ctl, quantifier)


_PREC = {"<->": 1, "->": 2, "or": 3, "and": 4, "U": 5, "R": 5}
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(@[A-Za-z_][A-Za-z0-9_]*)?")


def format_ctl(t: Ctl, parent: int = 0) -> str:
    """The text of a tree in this module's syntax (parenthesised where precedence needs it);
    :func:`parse_ctl` reads it back as the same tree."""
    op = t.op
    if op == "ap":
        name = t.name or ""
        if _NAME.fullmatch(name) and name not in _KEYWORDS:
            return name
        return '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if op in ("true", "false"):
        return op
    if op in ("not", "E", "A", "X", "F", "G"):
        sym = "!" if op == "not" else op
        inner = format_ctl(t.args[0], 6)
        glued = op == "not" or (op in ("E", "A") and t.args[0].op in ("X", "F", "G"))
        return f"{sym}{inner}" if glued else f"{sym} {inner}"  # AG EF home
    prec = _PREC[op]
    sym = {"and": " & ", "or": " | "}.get(op, f" {op} ")
    right = 1 if op in ("U", "R", "->") else 0  # right-associative: the left side binds tighter
    parts = [format_ctl(a, prec + (right if i == 0 else 0)) for i, a in enumerate(t.args)]
    if op == "<->":
        parts = [format_ctl(t.args[0], prec), format_ctl(t.args[1], prec + 1)]
    text = sym.join(parts)
    return f"({text})" if prec <= parent else text
