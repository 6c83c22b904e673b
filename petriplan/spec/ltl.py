"""LTL missions over regions: parsing and classification through Spot, and an evaluator of
formulas on lasso words that needs no Spot (the verifier's).

Syntax: Spot's (``F``, ``G``, ``X``, ``U``, ``R``, ``W``, ``M``, ``!``, ``&``, ``|``, ``xor``,
``->``, ``<->``, ``true``, ``false``, parentheses).  Atomic propositions are region names: ``A``
holds at a letter when some robot is in region A.  A region whose name Spot reads as operators
is written in double quotes: ``"G"``, ``"U"``, ``"TRUE"``, and every name that begins with F, G
or X not followed by a digit (Spot reads ``Goal`` as ``G oal``; ``G1`` is fine), see
:func:`needs_quotes`.  ``A@r1`` holds when robot r1 is in A, ``A@ground`` when some robot of
type ground is (Spot's ``"A@r1"``; the quotes may be left out).  ``count(A) >= 2`` holds
when at least two robots are in A at once (``count(A@ground) == 3``: exactly three ground
robots; comparisons ``>= <= == != > <`` with a non-negative integer, as in Boolean missions, but
no ``final``): it is rewritten with ``>=`` over propositions ``"count(A)>=n"``
(:func:`~petriplan.spec.automata.count_expression`).  Formulas nest at most
:data:`MAX_DEPTH` levels.  PSL/SERE operators are refused
(regular missions have their own syntax, :mod:`petriplan.spec.regex`).

Words are the team's words (:mod:`petriplan.verify.temporal`): the sequence of observed region sets,
each kept once while it lasts, and the last one repeated forever, or a lasso ``u v^omega`` when
the plan ends in a cycle.  ``X`` therefore means "at the next change of the observed set".

Every formula is classified with Spot's Manna-Pnueli hierarchy; a formula in the *guarantee*
class is co-safe: a finite plan is all the planners look for.  See :func:`guarantee_text`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from petriplan.errors import InputError, InternalError, OptionalDependencyError, SpecError
from petriplan.spec.automata import Automaton, proposition_problem

__all__ = [
    "Ltl",
    "LtlFormula",
    "parse_ltl",
    "ltl_automaton",
    "evaluate_lasso",
    "format_ltl",
    "guarantee_text",
    "require_spot",
    "needs_quotes",
    "MAX_DEPTH",
]

_UNARY = ("not", "X", "F", "G")
_BINARY = ("U", "R", "W", "M", "->", "<->", "xor")
_NARY = ("and", "or")

#: how deeply an LTL formula may nest: brackets open at once (checked before Spot reads the
#: text), and the height of the formula Spot reads (checked before it is converted): keeps the
#: recursive passes over the tree (conversion, printing, evaluation) inside Python's limit
MAX_DEPTH = 100
#: names Spot reads as operators or constants, besides those that begin with F, G or X and do
#: not continue with a digit (Spot reads ``Goal`` as ``G oal``): such regions are quoted, "G"
_SPOT_WORDS = frozenset(
    {"U", "R", "W", "M", "V", "xor", "true", "false", "TRUE", "True", "first_match"}
)
_IDENT = re.compile(r"[a-zA-Z_][A-Za-z0-9_]*")
#: a selector written bare, ``Y1@r1``, which Spot reads only in double quotes; quoted text and
#: the word ``count(`` (a count, rewritten over count propositions)
_SELECTOR = re.compile(
    r'(?P<q>"(?:[^"\\]|\\.)*")'
    r"|(?<![A-Za-z0-9_])(?P<sel>[A-Za-z_][A-Za-z0-9_]*@[A-Za-z_][A-Za-z0-9_]*)(?![A-Za-z0-9_])"
    r"|(?<![A-Za-z0-9_])(?P<count>count\s*\()"
)
_LEX = re.compile(
    r'(?P<q>"(?:[^"\\]|\\.)*")|(?P<id>[A-Za-z_][A-Za-z0-9_]*)|(?P<open>[(\[{])'
    r"|(?P<close>[)\]}])|(?P<bin><->|<=>|->|=>|\^)|(?P<nary>&&|\|\||[&|])|(?P<un>[!~])|\S",
)


@dataclass(frozen=True)
class Ltl:
    """A node of an LTL syntax tree: ``op`` is ``"ap"`` (``name`` set), ``"true"``,
    ``"false"``, one of ``not X F G``, ``U R W M -> <-> xor`` (two arguments) or
    ``and or``."""

    op: str
    args: tuple[Ltl, ...] = ()
    name: str | None = None

    def __str__(self) -> str:
        return format_ltl(self)


@dataclass(frozen=True)
class LtlFormula:
    """A parsed LTL mission."""

    text: str
    tree: Ltl
    #: region names used, in order of first appearance
    propositions: tuple[str, ...]
    #: Spot's Manna-Pnueli class ("guarantee", "safety", "obligation", "persistence",
    #: "recurrence", "reactivity"; "guarantee safety" for formulas in both)
    mp_class: str
    #: co-safe: in the guarantee class
    cosafe: bool
    stutter_invariant: bool
    #: Spot's rendering of the formula
    normalized: str = field(default="")

    def __str__(self) -> str:
        return self.normalized or self.text


def require_spot() -> Any:
    """Import Spot, or raise :class:`OptionalDependencyError` saying how to install it."""
    try:
        import spot  # noqa: F401
    except ImportError:
        raise OptionalDependencyError("spottl", "planning an LTL mission", extra="ltl") from None
    import spot

    return spot


def _spot_error(
    text: str,
    message: str,
    source: str | None,
    fld: str | None,
    where: Sequence[int] | None = None,
) -> SpecError:
    """The first error of Spot's report, with its column (``where``: the index in ``text`` of
    every character of the text Spot read, when selectors were quoted for it)."""
    lines = message.split("\n")
    column, what = None, "syntax error"
    for i, line in enumerate(lines):
        if line.startswith(">>> ") and i + 1 < len(lines) and "^" in lines[i + 1]:
            column = lines[i + 1].index("^") - 4 + 1
            rest = [x for x in lines[i + 2 :] if x.strip()]
            if rest:
                what = rest[0].strip()
            break
    if column is not None and where is not None:
        column = where[min(max(column - 1, 0), len(where) - 1)] + 1
    if column is not None:
        column = max(1, min(column, len(text) + 1))
    return SpecError(
        f"LTL syntax error: {what}", text=text, column=column, source=source, field=fld
    )


class _UnsupportedOperator(Exception):
    """A Spot operator that has no :class:`Ltl` node (never raised for an LTL formula)."""


def _convert(f: Any, spot: Any) -> Ltl:
    k = f.kind()
    if k == spot.op_tt:
        return Ltl("true")
    if k == spot.op_ff:
        return Ltl("false")
    if k == spot.op_ap:
        return Ltl("ap", name=f.ap_name())
    simple = {
        spot.op_Not: "not",
        spot.op_X: "X",
        spot.op_F: "F",
        spot.op_G: "G",
        spot.op_U: "U",
        spot.op_R: "R",
        spot.op_W: "W",
        spot.op_M: "M",
        spot.op_Implies: "->",
        spot.op_Equiv: "<->",
        spot.op_Xor: "xor",
        spot.op_And: "and",
        spot.op_Or: "or",
    }
    op = simple.get(k)
    if op is None:
        raise _UnsupportedOperator(f.kindstr())
    return Ltl(op, tuple(_convert(c, spot) for c in f))


def _walk_aps(t: Ltl, out: list[str]) -> None:
    if t.op == "ap" and t.name is not None and t.name not in out:
        out.append(t.name)
    for a in t.args:
        _walk_aps(a, out)


def _column_of(text: str, name: str) -> int | None:
    m = re.search(rf'(?<![A-Za-z0-9_"]){re.escape(name)}(?![A-Za-z0-9_"])', text)
    if m is None:
        m = re.search(rf'"{re.escape(name)}"', text)
    return m.start() + 1 if m else None


def needs_quotes(name: str) -> bool:
    """Must region ``name`` be written in double quotes in an LTL formula?  (Spot reads it as
    operators: ``G``, ``U``, ``Goal`` = ``G oal``, ``TRUE``; names such as ``G1`` are safe.)
    Needs no Spot; quoting a name that does not need it is harmless."""
    if not _IDENT.fullmatch(name) or name in _SPOT_WORDS:
        return True
    return name[0] in "FGX" and not (len(name) > 1 and name[1].isdigit())


def _check_brackets(text: str, source: str | None, fld: str | None) -> None:
    """Refuse more than MAX_DEPTH brackets open at once (before Spot's parser sees them)."""
    depth = 0
    for m in _LEX.finditer(text):
        if m.lastgroup == "open":
            depth += 1
            if depth > MAX_DEPTH:
                raise SpecError(
                    f"the formula nests more than {MAX_DEPTH} brackets deep; write it flatter",
                    text=text,
                    column=m.start() + 1,
                    source=source,
                    field=fld,
                )
        elif m.lastgroup == "close":
            depth = max(0, depth - 1)


def _too_deep(f: Any) -> bool:
    """Is a Spot formula (a shared DAG) more than MAX_DEPTH levels high?  Without recursion,
    and stopping at the first path that is too long."""
    height: dict[int, int] = {}  # id -> height, for the nodes done
    stack = [(f, 1, False)]
    while stack:
        g, depth, done = stack.pop()
        key = g.id()
        if key in height:
            if depth + height[key] - 1 > MAX_DEPTH:
                return True
            continue
        kids = list(g)
        if done or not kids:
            height[key] = 1 + max((height[c.id()] for c in kids), default=0)
            continue
        if depth + 1 > MAX_DEPTH:
            return True
        stack.append((g, depth, True))
        stack.extend((c, depth + 1, False) for c in kids)
    return False


def _deep_column(text: str) -> int:
    """Where the formula gets deepest, by a lexical estimate (brackets, and operators in the
    same bracket): the column of the first place beyond MAX_DEPTH, else of the deepest."""
    levels = [[0, False]]  # per open bracket: operators seen, an '&' or '|' seen
    best, best_col = -1, 1
    for m in _LEX.finditer(text):
        kind = m.lastgroup
        if kind == "open":
            levels.append([0, False])
        elif kind == "close":
            if len(levels) > 1:
                levels.pop()
            continue
        elif kind in ("bin", "un") or (kind == "id" and needs_quotes(m.group())):
            levels[-1][0] += 1
        elif kind == "nary":
            levels[-1][1] = True
        else:
            continue
        est = len(levels) - 1 + sum(n + flag for n, flag in levels)
        if est > MAX_DEPTH:
            return m.start() + 1
        if est > best:
            best, best_col = est, m.start() + 1
    return best_col


def _quote_hint(text: str, region_names: Sequence[str] | None) -> str:
    """A hint for region names that Spot reads as operators, when the text has them unquoted."""
    if not region_names:
        return ""
    found = [
        n
        for n in region_names
        if needs_quotes(n)
        and re.search(rf'(?<![A-Za-z0-9_"@]){re.escape(n)}(?![A-Za-z0-9_"@])', text)
    ]
    if not found:
        return ""
    names = ", ".join(found)
    quoted = ", ".join(f'"{n}"' for n in found)
    if len(found) == 1:
        return (
            f"; note: Spot reads the region name {names} as LTL operators: write it in double "
            f"quotes, {quoted}"
        )
    return (
        f"; note: Spot reads the region names {names} as LTL operators: write them in double "
        f"quotes, {quoted}"
    )


#: a count's text: ``count(Y@NAME) OP N`` (and ``count(final(...)) OP N``, refused later)
_COUNT_TEXT = re.compile(
    r"count\s*\(\s*(?:final\s*\([^()]*\)|[^()]*)\s*\)\s*(?:>=|<=|==|!=|>|<)\s*[0-9]+"
)


def _ltl_of(e: tuple[Any, ...]) -> str:
    """Spot's text of a Boolean expression over proposition names (every name quoted)."""
    op = e[0]
    if op == "name":
        return '"' + str(e[1]) + '"'
    if op == "const":
        return "true" if e[1] else "false"
    if op == "not":
        return f"!{_ltl_of(e[1])}"
    sym = " & " if op == "and" else " | "
    return "(" + sym.join(_ltl_of(a) for a in e[1:]) + ")"


def _quote_selectors(
    text: str,
    source: str | None,
    fld: str | None,
    team: tuple[Sequence[str] | None, Sequence[str] | None, Sequence[str] | None] = (
        None,
        None,
        None,
    ),
) -> tuple[str, list[int] | None]:
    """``text`` with every bare selector ``Y1@r1`` in double quotes (Spot's syntax for such a
    proposition) and every count ``count(Y) >= 2`` rewritten over propositions
    ``"count(Y)>=n"`` (:func:`~petriplan.spec.automata.count_expression`; ``team``: the
    region, robot and type names it is checked against), and the index in ``text`` of every
    character of the result (None when nothing changed)."""
    from petriplan.spec.automata import count_expression

    parts: list[str] = []
    where: list[int] = []
    pos = scan = 0
    while (m := _SELECTOR.search(text, scan)) is not None:
        scan = m.end()
        if m.lastgroup == "count":
            a = m.start()
            c = _COUNT_TEXT.match(text, a)
            if c is None:
                raise SpecError(
                    "expected count(REGION) OP N in a temporal mission, e.g. "
                    "count(Depot@ground) >= 2 (at least 2 ground robots in Depot at once)",
                    text=text,
                    column=a + 1,
                    source=source,
                    field=fld,
                )
            regions, robots, types = team
            expr = count_expression(
                c.group(), regions, robots, types, whole=text, offset=a, source=source, field=fld
            )
            spot_text = _ltl_of(expr)
            parts += [text[pos:a], spot_text]
            where += [*range(pos, a), *([a] * len(spot_text))]
            pos = scan = c.end()
            continue
        if m.lastgroup != "sel":
            continue
        a, b = m.span()
        parts += [text[pos:a], '"', text[a:b], '"']
        where += [*range(pos, a), a, *range(a, b), b - 1]
        pos = b
    if not parts:
        return text, None
    parts.append(text[pos:])
    where += [*range(pos, len(text)), len(text)]
    return "".join(parts), where


def _check_propositions(
    text: str,
    props: Sequence[str],
    region_names: Sequence[str],
    robots: Sequence[str] | None,
    types: Sequence[str] | None,
    source: str | None,
    fld: str | None,
) -> None:
    """Every proposition is a region, or a region and a robot or type (``Y1@r1``)."""
    for p in props:
        problem = proposition_problem(p, region_names, robots, types)
        if problem is None:
            continue
        message, offset = problem
        column = _column_of(text, p)
        if column is not None:
            column += offset + (1 if text[column - 1] == '"' else 0)
        raise SpecError(
            message + _quote_hint(text, region_names),
            text=text,
            column=column,
            source=source,
            field=fld,
        )


def parse_ltl(
    text: str,
    region_names: Sequence[str] | None = None,
    *,
    robots: Sequence[str] | None = None,
    types: Sequence[str] | None = None,
    source: str | None = "ltl",
    field: str | None = None,
) -> LtlFormula:
    """Parse ``text`` with Spot, check its propositions against ``region_names`` (when given)
    and classify it.

    A proposition ``Y1@NAME`` (Spot's ``"Y1@NAME"``; the quotes may be left out) holds when
    robot NAME, or some robot of type NAME, is in region Y1; the names are checked against
    ``robots`` and ``types`` (without them such a proposition is refused).  Raises
    :class:`SpecError` (with the column) for a syntax error, an unknown region, robot or type,
    or a count; :class:`OptionalDependencyError` when Spot is missing."""
    if not isinstance(text, str) or not text.strip():
        raise SpecError("the LTL formula is empty", text=text or "", source=source, field=field)
    _check_brackets(text, source, field)
    spot_text, where = _quote_selectors(text, source, field, (region_names, robots, types))
    spot = require_spot()
    parsed = spot.parse_infix_psl(spot_text)
    os = spot.ostringstream()
    if parsed.format_errors(os):
        exc = _spot_error(text, os.str(), source, field, where)
        exc.message += _quote_hint(text, region_names)
        raise exc
    f = parsed.f
    if _too_deep(f):
        raise SpecError(
            f"the formula nests more than {MAX_DEPTH} levels deep (operators inside "
            "operators); write it flatter",
            text=text,
            column=_deep_column(text),
            source=source,
            field=field,
        )
    if not f.is_ltl_formula():
        raise SpecError(
            "this is a PSL formula (it uses SERE operators such as {..}, ;, [*] or []->); "
            "write the mission in LTL, or as a regular expression (--regex)",
            text=text,
            source=source,
            field=field,
        )
    try:
        tree = _convert(f, spot)
    except _UnsupportedOperator as exc:  # pragma: no cover - every LTL operator is converted
        raise SpecError(f"unsupported operator {exc}", text=text, source=source) from None
    props: list[str] = []
    _walk_aps(tree, props)
    if region_names is not None:
        _check_propositions(text, props, region_names, robots, types, source, field)
    cls = str(spot.mp_class(f, "v"))
    cosafe = "guarantee" in cls.split()
    stutter = bool(f.is_syntactic_stutter_invariant() or spot.is_stutter_invariant(f))
    return LtlFormula(text, tree, tuple(props), cls, cosafe, stutter, str(f))


def ltl_automaton(formula: LtlFormula) -> Automaton:
    """The state-based Büchi automaton of ``formula`` (Spot's ``translate(f, 'BA', 'sbacc')``)
    as a :class:`~petriplan.spec.automata.Automaton` over ``formula.propositions``."""
    from petriplan.spec.automata import from_spot

    spot = require_spot()
    f = spot.formula(formula.normalized or formula.text)
    # a fresh BDD dictionary: Spot's shared one numbers the propositions in the order the
    # process first met them, and the automaton's state numbers (hence the planners' search
    # order) would depend on which formulas were translated before
    aut = spot.translate(f, "BA", "sbacc", dict=spot.make_bdd_dict())
    return from_spot(
        aut,
        formula.propositions,
        kind="ltl",
        source=str(formula),
        stutter_invariant=formula.stutter_invariant,
        cosafe=formula.cosafe,
    )


# --------------------------------------------------------------------------------------------
# Evaluation on lasso words (no Spot needed)


def evaluate_lasso(
    tree: Ltl,
    prefix: Sequence[Iterable[str]],
    cycle: Sequence[Iterable[str]] = (),
) -> bool:
    """Does the word ``prefix . cycle^omega`` satisfy ``tree``?  Letters are sets of region
    names; an empty ``cycle`` repeats the last letter of ``prefix`` forever."""
    pre = [frozenset(x) for x in prefix]
    cyc = [frozenset(x) for x in cycle]
    if not cyc:
        if not pre:
            raise InputError("an empty word: give `prefix` or `cycle` a letter")
        cyc = [pre.pop()]
    word = pre + cyc
    n, loop = len(word), len(pre)
    succ = np.r_[np.arange(1, n), loop]
    memo: dict[Ltl, np.ndarray] = {}

    def fix(phi: np.ndarray | None, psi: np.ndarray, until: bool, least: bool) -> np.ndarray:
        # until: res = psi | (phi & X res);  release: res = psi & (phi | X res)
        res = np.zeros(n, dtype=bool) if least else np.ones(n, dtype=bool)
        for _ in range(n + 2):
            nxt = res[succ]
            if until:
                new = psi | ((phi if phi is not None else True) & nxt)
            else:
                new = psi & ((phi if phi is not None else False) | nxt)
            if np.array_equal(new, res):
                break
            res = new
        return res

    def ev(t: Ltl) -> np.ndarray:
        got = memo.get(t)
        if got is not None:
            return got
        op = t.op
        if op == "true":
            r = np.ones(n, dtype=bool)
        elif op == "false":
            r = np.zeros(n, dtype=bool)
        elif op == "ap":
            r = np.array([t.name in w for w in word], dtype=bool)
        elif op == "not":
            r = ~ev(t.args[0])
        elif op == "and":
            r = np.logical_and.reduce([ev(a) for a in t.args])
        elif op == "or":
            r = np.logical_or.reduce([ev(a) for a in t.args])
        elif op == "->":
            r = ~ev(t.args[0]) | ev(t.args[1])
        elif op == "<->":
            r = ev(t.args[0]) == ev(t.args[1])
        elif op == "xor":
            r = ev(t.args[0]) != ev(t.args[1])
        elif op == "X":
            r = ev(t.args[0])[succ]
        elif op == "F":
            r = fix(None, ev(t.args[0]), until=True, least=True)
        elif op == "G":
            r = fix(None, ev(t.args[0]), until=False, least=False)
        elif op == "U":
            r = fix(ev(t.args[0]), ev(t.args[1]), until=True, least=True)
        elif op == "W":
            r = fix(ev(t.args[0]), ev(t.args[1]), until=True, least=False)
        elif op == "R":
            r = fix(ev(t.args[0]), ev(t.args[1]), until=False, least=False)
        elif op == "M":
            r = fix(ev(t.args[0]), ev(t.args[1]), until=False, least=True)
        else:  # pragma: no cover - the tree is built by _convert
            raise InternalError(f"unknown LTL operator {op}")
        memo[t] = r
        return r

    return bool(ev(tree)[0])


_PREC = {"<->": 1, "xor": 1, "->": 2, "or": 3, "and": 4, "U": 5, "R": 5, "W": 5, "M": 5}


def format_ltl(t: Ltl, parent: int = 0) -> str:
    """Spot-compatible text of a tree (fully parenthesised where precedence needs it)."""
    op = t.op
    if op == "ap":
        name = t.name or ""
        if not needs_quotes(name):
            return name
        return '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if op in ("true", "false"):
        return op
    if op in _UNARY:
        sym = "!" if op == "not" else op
        inner = format_ltl(t.args[0], 6)
        return f"{sym}{inner}" if op == "not" else f"{sym} {inner}"
    prec = _PREC[op]
    sym = {"and": " & ", "or": " | "}.get(op, f" {op} ")
    text = sym.join(format_ltl(a, prec + (1 if op in _BINARY else 0)) for a in t.args)
    return f"({text})" if prec <= parent else text


def guarantee_text(formula: LtlFormula) -> str:
    """What the planners guarantee for ``formula`` (one sentence, for messages and plans)."""
    if formula.cosafe:
        return (
            f"'{formula}' is co-safe ({formula.mp_class}): a finite plan suffices; the robots "
            "stop at its end and the formula holds on the team's word (its last observation "
            "repeated forever); no suffix cycle is ever needed"
        )
    return (
        f"'{formula}' is not co-safe ({formula.mp_class}): a plan either ends with the robots "
        "stopped, the formula holding on the word with the last observation repeated forever "
        "(as in the seed), or ends in a suffix cycle the team repeats forever (a lasso word)"
    )
