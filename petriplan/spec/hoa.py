"""The HOA format (Hanoi Omega-Automata, v1) for :class:`~petriplan.spec.automata.Automaton`,
without Spot.

:func:`read_hoa` reads one automaton: Büchi or generalised Büchi acceptance (``Inf(0)``,
``Inf(0)&Inf(1)&...``, or ``t``), acceptance marks on states or on edges, labels on edges or on
states, aliases and several start states.  Generalised and edge-based acceptance is turned into
a state-based Büchi automaton (degeneralisation), and the result is trimmed
(:func:`~petriplan.spec.automata.trim`).  Problems raise :class:`~petriplan.errors.SpecError`
naming their line.  :func:`to_hoa` writes a state-based Büchi automaton that :func:`read_hoa`
reads back.

Both are also importable from :mod:`petriplan.spec.automata`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import NamedTuple

from petriplan.errors import InternalError, SpecError
from petriplan.spec.automata import (
    Automaton,
    BoolExpr,
    Cube,
    Edge,
    Guard,
    bits,
    expr_dnf,
    trim,
)
from petriplan.spec.measure import TreeMeasure

__all__ = ["read_hoa", "to_hoa", "MAX_LABEL_DEPTH", "MAX_LABEL_NODES"]

#: brackets open at once in a label, and the height of a label's tree
MAX_LABEL_DEPTH = 100
#: nodes of all the labels of an automaton together, aliases expanded
MAX_LABEL_NODES = 250_000


# --------------------------------------------------------------------------------------------
# HOA reader (Büchi and generalised Büchi; labels on edges or states)

_HOA_TOKEN = re.compile(
    r"""\s*(?:(?P<comment>/\*.*?\*/)|(?P<string>"(?:[^"\\]|\\.)*")|(?P<header>[A-Za-z_][A-Za-z0-9_-]*:)
        |(?P<body>--BODY--|--END--|--ABORT--)|(?P<int>\d+)|(?P<ident>@?[A-Za-z_][A-Za-z0-9_-]*)
        |(?P<punct>[\[\]{}()&|!]))""",
    re.S | re.X,
)


class _HTok(NamedTuple):
    kind: str
    text: str
    line: int


#: label aliases (``@name``) -> their expression
Aliases = dict[str, BoolExpr]
#: an edge ready for degeneralisation: (src, dst, cubes, acceptance marks)
_MarkedEdge = tuple[int, int, tuple[Cube, ...], set[int]]


def _hoa_tokens(text: str, source: str) -> list[_HTok]:
    out: list[_HTok] = []
    pos = 0
    line = 1
    while pos < len(text):
        m = _HOA_TOKEN.match(text, pos)
        if not m or m.end() == pos:
            rest = text[pos:]
            if not rest.strip():
                break
            skipped = len(rest) - len(rest.lstrip())
            line += text[pos : pos + skipped].count("\n")
            raise SpecError(
                f"unexpected character {rest.lstrip()[0]!r} in the HOA automaton",
                source=source,
                line=line,
            )
        kind = m.lastgroup
        if kind is None:  # every alternative of the token pattern is a named group
            raise InternalError(f"an HOA token without a kind at line {line}")
        line += text[pos : m.start(kind)].count("\n")
        tok = m.group(kind)
        if kind != "comment":
            out.append(_HTok(kind, tok, line))
        line += tok.count("\n")
        pos = m.end()
    return out


class _HoaParser:
    def __init__(self, text: str, source: str):
        self.toks = _hoa_tokens(text, source)
        self.i = 0
        self.source = source
        self.parens = 0
        self.measure = TreeMeasure()  # of the label nodes
        self.counted: set[int] = set()
        self.label_nodes = 0

    def error(self, msg: str, tok: _HTok | None = None) -> SpecError:
        tok = tok or self.peek()
        return SpecError(msg, source=self.source, line=tok.line if tok else None)

    def peek(self) -> _HTok | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def at(self, text: str) -> bool:
        """Is the next token ``text``?  (False at the end.)"""
        t = self.peek()
        return t is not None and t.text == text

    def at_kind(self, *kinds: str) -> bool:
        """Is the next token of one of ``kinds``?  (False at the end.)"""
        t = self.peek()
        return t is not None and t.kind in kinds

    def next(self) -> _HTok:
        t = self.peek()
        if t is None:
            last = self.toks[-1] if self.toks else None
            raise self.error("unexpected end of the HOA automaton", last)
        self.i += 1
        return t

    def expect_int(self, what: str) -> int:
        t = self.next()
        if t.kind != "int":
            raise self.error(f"expected {what} (a number), found {t.text!r}", t)
        return int(t.text)

    # label expressions: or := and ("|" and)*; and := not ("&" not)*; not := "!" not | atom.
    # Bounded: MAX_LABEL_DEPTH brackets and tree levels, MAX_LABEL_NODES nodes in all labels
    # together (aliases expanded: an alias may use earlier aliases, doubling each time).
    def mk(self, tok: _HTok | None, node: BoolExpr, children: Iterable[object]) -> BoolExpr:
        height, size = self.measure.add(node, children)
        if height > MAX_LABEL_DEPTH:
            raise self.error(f"a label nests more than {MAX_LABEL_DEPTH} levels deep", tok)
        if size > MAX_LABEL_NODES:
            raise self.error(
                f"a label has more than {MAX_LABEL_NODES:,} parts once its aliases are expanded",
                tok,
            )
        return node

    def label(self, aliases: Aliases, n_ap: int) -> BoolExpr:
        t = self.next()
        if t.text != "[":
            raise self.error(f"expected '[' to open a label, found {t.text!r}", t)
        e = self._or(aliases, n_ap)
        t = self.next()
        if t.text != "]":
            raise self.error(f"expected ']' to close the label, found {t.text!r}", t)
        if id(e) not in self.counted:
            self.counted.add(id(e))
            self.label_nodes += self.measure.of(e)[1]
            if self.label_nodes > MAX_LABEL_NODES:
                raise self.error(
                    f"the labels have more than {MAX_LABEL_NODES:,} parts in all once their "
                    "aliases are expanded",
                    t,
                )
        return e

    def _or(self, aliases: Aliases, n_ap: int) -> BoolExpr:
        tok = self.peek()
        args = [self._and(aliases, n_ap)]
        while self.at("|"):
            self.next()
            args.append(self._and(aliases, n_ap))
        return args[0] if len(args) == 1 else self.mk(tok, ("or", *args), args)

    def _and(self, aliases: Aliases, n_ap: int) -> BoolExpr:
        tok = self.peek()
        args = [self._not(aliases, n_ap)]
        while self.at("&"):
            self.next()
            args.append(self._not(aliases, n_ap))
        return args[0] if len(args) == 1 else self.mk(tok, ("and", *args), args)

    def _not(self, aliases: Aliases, n_ap: int) -> BoolExpr:
        nots: list[_HTok] = []
        while self.at("!"):
            nots.append(self.next())
            if len(nots) >= MAX_LABEL_DEPTH:
                raise self.error(f"a label nests more than {MAX_LABEL_DEPTH} levels deep")
        e = self._atom(aliases, n_ap)
        while nots:
            e = self.mk(nots.pop(), ("not", e), (e,))
        return e

    def _atom(self, aliases: Aliases, n_ap: int) -> BoolExpr:
        t = self.next()
        if t.text == "(":
            self.parens += 1
            if self.parens > MAX_LABEL_DEPTH:
                raise self.error(f"a label nests more than {MAX_LABEL_DEPTH} levels deep", t)
            e = self._or(aliases, n_ap)
            self.parens -= 1
            c = self.next()
            if c.text != ")":
                raise self.error(f"expected ')', found {c.text!r}", c)
            return e
        if t.kind == "int":
            g = int(t.text)
            if g >= n_ap:
                raise self.error(f"proposition {g} is not declared (AP: has {n_ap})", t)
            return ("var", g)
        if t.text == "t":
            return ("const", True)
        if t.text == "f":
            return ("const", False)
        if t.text.startswith("@"):
            if t.text not in aliases:
                raise self.error(f"undefined alias {t.text}", t)
            return aliases[t.text]
        raise self.error(f"unexpected {t.text!r} in a label", t)

    def marks(self) -> set[int]:
        out: set[int] = set()
        if self.at("{"):
            self.next()
            while True:
                t = self.next()
                if t.text == "}":
                    break
                if t.kind != "int":
                    raise self.error(f"expected an acceptance set number, found {t.text!r}", t)
                out.add(int(t.text))
        return out


def _parse_acceptance(tokens: list[_HTok], n_sets: int, p: _HoaParser) -> int | None:
    """Number k of Inf sets of a generalised Büchi condition ``Inf(0)&...&Inf(k-1)``
    (in any order), or None for ``t`` (every run is accepting)."""
    text = " ".join(t.text for t in tokens)
    compact = text.replace(" ", "")
    if compact == "t":
        return None
    sets = re.findall(r"Inf\((\d+)\)", compact)
    if sets and re.fullmatch(r"Inf\(\d+\)(&Inf\(\d+\))*", compact):
        ids = sorted(int(s) for s in sets)
        if ids == list(range(n_sets)):
            return n_sets
    line = tokens[0].line if tokens else None
    raise SpecError(
        f"unsupported acceptance condition '{compact}': only Büchi (Inf(0)), generalised Büchi "
        "(Inf(0)&Inf(1)&...) and t are supported",
        source=p.source,
        line=line,
    )


class _Headers(NamedTuple):
    """What the header of an HOA automaton declares."""

    items: dict[str, list[_HTok]]
    aliases: Aliases
    starts: list[int]
    ap: list[str]
    n_states: int | None


def _read_headers(p: _HoaParser, source: str) -> _Headers:
    """The header items up to ``--BODY--`` (aliases parsed, start states collected)."""
    headers: dict[str, list[_HTok]] = {}
    aliases: Aliases = {}
    starts: list[int] = []
    ap: list[str] = []
    n_states = None
    while True:
        t = p.next()
        if t.kind == "body" and t.text == "--BODY--":
            break
        if t.kind != "header":
            raise p.error(f"expected a header item or --BODY--, found {t.text!r}", t)
        name = t.text[:-1]
        vals: list[_HTok] = []
        while p.peek() is not None and not p.at_kind("header", "body"):
            vals.append(p.next())
        if name == "Start":
            if any(v.text == "&" for v in vals):
                raise p.error(
                    "alternating automata (a conjunction of start states) are not supported", t
                )
            starts.extend(int(v.text) for v in vals if v.kind == "int")
        elif name == "States":
            n_states = int(vals[0].text) if vals and vals[0].kind == "int" else None
        elif name == "AP":
            if not vals or vals[0].kind != "int":
                raise p.error("AP: needs a count and the names", t)
            ap = [v.text[1:-1].encode().decode("unicode_escape") for v in vals[1:]]
            if len(ap) != int(vals[0].text):
                raise p.error(f"AP: announces {vals[0].text} propositions and names {len(ap)}", t)
        elif name == "Alias":
            sub = _HoaParser("", source)
            sub.measure = p.measure  # aliases keep their size when used in later labels
            sub.toks = [_HTok("punct", "[", t.line), *vals[1:], _HTok("punct", "]", t.line)]
            aliases[vals[0].text] = sub.label(aliases, len(ap) if ap else 10**9)
        headers[name] = vals
    return _Headers(headers, aliases, starts, ap, n_states)


#: an edge as read: (label, destination, acceptance marks)
_RawEdge = tuple[BoolExpr, int, set[int]]


class _Body(NamedTuple):
    """The states of an HOA body: each one's edges and acceptance marks."""

    edges: dict[int, list[_RawEdge]]
    marks: dict[int, set[int]]


def _read_body(p: _HoaParser, aliases: Aliases, n_ap: int) -> _Body:
    """The states and edges from ``--BODY--`` to ``--END--``."""
    state_edges: dict[int, list[_RawEdge]] = {}
    state_marks: dict[int, set[int]] = {}
    while True:
        t = p.next()
        if t.kind == "body" and t.text == "--END--":
            break
        if t.kind == "body" and t.text == "--ABORT--":
            raise p.error("the automaton was aborted (--ABORT--)", t)
        if t.text != "State:":
            raise p.error(f"expected 'State:' or --END--, found {t.text!r}", t)
        slabel = None
        if p.at("["):
            slabel = p.label(aliases, n_ap)
        s = p.expect_int("a state number")
        if p.at_kind("string"):
            p.next()
        state_marks[s] = p.marks()
        lst = state_edges.setdefault(s, [])
        while p.peek() is not None and not p.at("State:") and not p.at_kind("body"):
            lab = slabel
            if p.at("["):
                if slabel is not None:
                    raise p.error("labels on both a state and its edges")
                lab = p.label(aliases, n_ap)
            elif slabel is None:
                raise p.error("implicit (unlabelled) edges are not supported; label every edge")
            if lab is None:  # one of the two branches above set it
                raise InternalError("an HOA edge without a label")
            dst = p.expect_int("a destination state")
            if p.at("&"):
                raise p.error("alternating automata (universal edges) are not supported")
            lst.append((lab, dst, p.marks()))
    return _Body(state_edges, state_marks)


def _count_states(n_states: int | None, body: _Body, starts: list[int], source: str) -> int:
    """The number of states (declared, or one more than the largest used), checked against
    every state, edge and start state."""
    n = n_states if n_states is not None else (max([*body.edges, -1]) + 1)
    for s, edges in body.edges.items():
        if s >= n:
            raise SpecError(f"state {s} is beyond 'States: {n}'", source=source)
        for _, d, _ in edges:
            if d >= n:
                raise SpecError(f"edge {s} -> {d} leads beyond 'States: {n}'", source=source)
    if not starts:
        raise SpecError(
            "missing 'Start:' header (the automaton has no initial state)", source=source
        )
    for s0 in starts:
        if s0 >= n:
            raise SpecError(f"start state {s0} is beyond 'States: {n}'", source=source)
    return n


def _marked_edges(body: _Body, source: str) -> list[_MarkedEdge]:
    """``(src, dst, cubes, marks)`` of every satisfiable edge, with its state's marks."""
    raw: list[_MarkedEdge] = []
    dnf: dict[int, tuple[Cube, ...]] = {}  # a label shared by edges (an alias) is expanded once
    for s, edges in body.edges.items():
        for lab, d, marks in edges:
            cubes = dnf.get(id(lab))
            if cubes is None:
                cubes = dnf[id(lab)] = expr_dnf(lab, source)
            if cubes:
                raw.append((s, d, cubes, marks | body.marks.get(s, set())))
    return raw


def read_hoa(text: str, *, source: str = "<hoa>") -> Automaton:
    """Read one automaton in the HOA format (v1).

    Büchi or generalised Büchi acceptance with marks on states or on edges, labels on edges
    (``[0 & !1]``) or on states, aliases, several start states.  Generalised and edge-based
    acceptance is turned into a state-based Büchi automaton (degeneralisation).

    Parameters
    ----------
    text : str
        The automaton.
    source : str
        What to call it in messages (a file name).

    Returns
    -------
    Automaton
        A state-based Büchi automaton over the ``AP:`` names, trimmed.

    Raises
    ------
    SpecError
        Naming the line of a problem (syntax, an unsupported feature, a state out of range).
    """
    p = _HoaParser(text, source)
    first = p.peek()
    if first is None or first.text != "HOA:":
        raise p.error("not an HOA automaton (it must begin with 'HOA: v1')", first)
    head = _read_headers(p, source)
    if "Acceptance" not in head.items:
        raise p.error("missing 'Acceptance:' header", first)
    acc_vals = head.items["Acceptance"]
    n_sets = int(acc_vals[0].text) if acc_vals and acc_vals[0].kind == "int" else 0
    k_sets = _parse_acceptance(acc_vals[1:], n_sets, p)
    body = _read_body(p, head.aliases, len(head.ap))
    n = _count_states(head.n_states, body, head.starts, source)
    raw = _marked_edges(body, source)
    props = tuple(head.ap)
    stutter = "stutter-invariant" in {v.text for v in head.items.get("properties", [])}
    return _build_buchi(n, head.starts, raw, k_sets, body.marks, props, source, stutter)


def _build_buchi(
    n: int,
    starts: list[int],
    raw: list[_MarkedEdge],
    k_sets: int | None,
    state_marks: dict[int, set[int]],
    props: tuple[str, ...],
    source: str,
    stutter: bool,
) -> Automaton:
    """State-based Büchi automaton from edges with acceptance marks (degeneralising)."""
    state_based = k_sets == 1 and all(not (m - state_marks.get(s, set())) for s, _, _, m in raw)
    if k_sets is None or state_based:
        if k_sets is None:
            accepting = frozenset(range(n))
        else:
            accepting = frozenset(s for s in range(n) if 0 in state_marks.get(s, set()))
        edges = [Edge(s, d, Guard(c)) for s, d, c, _ in raw]
        nodes = n
        init = starts[0]
    else:
        # (state, level) for level 0..k; level k is accepting and resets
        k = k_sets

        def nid(s: int, j: int) -> int:
            return s * (k + 1) + j

        edges = []
        for s, d, c, marks in raw:
            for j in range(k + 1):
                jj = 0 if j == k else j
                while jj < k and jj in marks:
                    jj += 1
                edges.append(Edge(nid(s, j), nid(d, jj), Guard(c)))
        nodes = n * (k + 1)
        accepting = frozenset(nid(s, k) for s in range(n))
        init = nid(starts[0], 0)
        starts = [nid(s, 0) for s in starts]
    if len(starts) > 1:  # a fresh initial state with the edges of every start state
        fresh = nodes
        nodes += 1
        edges += [Edge(fresh, e.dst, e.guard) for e in list(edges) if e.src in starts]
        init = fresh
    aut = Automaton(props, nodes, init, accepting, tuple(edges), "hoa", source, stutter, False)
    aut = trim(aut)
    return Automaton(
        aut.propositions,
        aut.n_states,
        aut.initial,
        aut.accepting,
        aut.edges,
        aut.kind,
        aut.source,
        aut.stutter_invariant,
        aut.is_terminal,
    )


# --------------------------------------------------------------------------------------------
# HOA writer


def to_hoa(aut: Automaton, name: str | None = None) -> str:
    """The automaton in the HOA format (state-based Büchi; :func:`read_hoa` reads it back)."""
    props = aut.propositions

    def label(g: Guard) -> str:
        if g.is_true:
            return "t"
        terms = []
        for p, n in g.cubes:
            lits = [str(i) for i in bits(p)] + [f"!{i}" for i in bits(n)]
            terms.append("&".join(lits) if lits else "t")
        return " | ".join(terms) if terms else "f"

    quoted = " ".join('"' + p.replace("\\", "\\\\").replace('"', '\\"') + '"' for p in props)
    lines = ["HOA: v1"]
    if name:
        lines.append('name: "' + name.replace('"', "'") + '"')
    lines += [
        f"States: {aut.n_states}",
        f"Start: {aut.initial}",
        f"AP: {len(props)} {quoted}".rstrip(),
        "acc-name: Buchi",
        "Acceptance: 1 Inf(0)",
        "properties: trans-labels explicit-labels state-acc"
        + (" stutter-invariant" if aut.stutter_invariant else ""),
        "--BODY--",
    ]
    for s in range(aut.n_states):
        lines.append(f"State: {s}" + (" {0}" if s in aut.accepting else ""))
        for i in aut.out_edges[s]:
            e = aut.edges[i]
            lines.append(f"[{label(e.guard)}] {e.dst}")
    lines.append("--END--")
    return "\n".join(lines) + "\n"
