"""The CTL / CTL* model checker against independent textbook references written here."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from petriplan.errors import InputError, SpecError
from petriplan.planners.branching import Lasso, check, kripke_from_edges
from petriplan.spec.ctl import parse_ctl
from petriplan.verify.ctl import ReferenceLabelling, evaluate_path, run_problems

PROPS = ("p", "q", "r")


def ref_sat(k, t):
    """Textbook set-based fixpoints, written apart from both the checker and the verifier."""
    n = k.n_states
    succ = [set(k.successors(s).tolist()) for s in range(n)]

    def pre(x):
        return {s for s in range(n) if succ[s] & x}

    def eu(f, g):
        z = set()
        while True:
            nz = g | (f & pre(z))
            if nz == z:
                return z
            z = nz

    def eg(f):
        z = set(range(n))
        while True:
            nz = f & pre(z)
            if nz == z:
                return z
            z = nz

    every = set(range(n))

    def s_(t):
        op, a = t.op, t.args
        if op == "ap":
            g = PROPS.index(t.name)
            return {s for s in range(n) if (int(k.labels[s]) >> g) & 1}
        if op == "true":
            return every
        if op == "false":
            return set()
        if op == "not":
            return every - s_(a[0])
        if op == "and":
            return set.intersection(*[s_(x) for x in a])
        if op == "or":
            return set.union(*[s_(x) for x in a])
        if op == "->":
            return (every - s_(a[0])) | s_(a[1])
        if op == "<->":
            x, y = s_(a[0]), s_(a[1])
            return (x & y) | ((every - x) & (every - y))
        p = a[0]
        f = [s_(x) for x in p.args]
        if op == "E":
            if p.op == "X":
                return pre(f[0])
            if p.op == "F":
                return eu(every, f[0])
            if p.op == "G":
                return eg(f[0])
            if p.op == "U":
                return eu(f[0], f[1])
            return eu(f[1], f[0] & f[1]) | eg(f[1])
        # A: duals
        if p.op == "X":
            return every - pre(every - f[0])
        if p.op == "F":
            return every - eg(every - f[0])
        if p.op == "G":
            return every - eu(every, every - f[0])
        if p.op == "U":
            nf, ng = every - f[0], every - f[1]
            return every - (eu(ng, nf & ng) | eg(ng))
        return every - eu(every - f[0], every - f[1])

    return s_(t)


def small():
    # 0:{p} -> 1 ; 1:{q} -> 2, 0 ; 2:{r} -> 2 ; 3:{p,q} -> 0, 3 ; 4:{} -> 3, 2
    labels = np.array([1, 2, 4, 3, 0])
    src = np.array([0, 1, 1, 2, 3, 3, 4, 4])
    dst = np.array([1, 2, 0, 2, 0, 3, 3, 2])
    return kripke_from_edges(PROPS, labels, src, dst, 4)


FORMULAS = [
    "EX q",
    "AX q",
    "EF r",
    "AF r",
    "EG p",
    "AG !r",
    "EG !r",
    "E[p U q]",
    "A[p U q]",
    "E[!r U q]",
    "A[!q U r]",
    "E[p R q]",
    "A[q R !r]",
    "AG EF r",
    "EF AG r",
    "AG (p -> AF q)",
    "EF (q & EX p)",
    "A[EF p U AG r]",
    "E[!AX q U (p & EG !r)]",
    "AX AX AX r",
    "EF EG (p | q)",
    "AG (q <-> !p) | EX EX r",
    "!E[true U (p & q)] -> AF r",
    "AF AG r & EF p",
]


@pytest.mark.parametrize("text", FORMULAS)
def test_ctl_equals_textbook_on_a_hand_built_structure(text):
    k = small()
    f = parse_ctl(text, star=False)
    assert f.is_ctl
    holds, ev, lab = check(k, f.tree)
    want = ref_sat(k, f.tree)
    got = set(np.flatnonzero(lab.sat(f.tree)).tolist())
    assert got == want
    assert holds == (k.initial in want)
    if ev is not None:  # the evidence checks out apart from the checker
        assert ev.kind == ("witness" if holds else "counterexample")
        assert run_problems(k, ev.lasso) == []
        assert evaluate_path(ev.path, ev.lasso, ReferenceLabelling(k).sat)


def random_structure(rng, n):
    labels = rng.integers(0, 8, n)
    src, dst = [], []
    for s in range(n):
        for t in rng.choice(n, rng.integers(1, 3), replace=False):
            src.append(s)
            dst.append(int(t))
    return kripke_from_edges(PROPS, labels, np.array(src), np.array(dst), 0)


def test_ctl_equals_textbook_on_random_structures():
    rng = np.random.default_rng(7)
    texts = FORMULAS[:18]
    for _ in range(15):
        k = random_structure(rng, int(rng.integers(2, 12)))
        for text in texts:
            f = parse_ctl(text)
            holds, ev, lab = check(k, f.tree)
            assert set(np.flatnonzero(lab.sat(f.tree)).tolist()) == ref_sat(k, f.tree), text
            if ev is not None:
                assert run_problems(k, ev.lasso) == []
                assert evaluate_path(ev.path, ev.lasso, ReferenceLabelling(k).sat), text


def test_a_tampered_witness_is_rejected():
    k = small()
    f = parse_ctl("EG !r")
    _, ev, _ = check(k, f.tree)
    assert ev is not None
    ref = ReferenceLabelling(k).sat
    assert evaluate_path(ev.path, ev.lasso, ref)
    # into r: the path formula fails; a jump along no edge: not a run
    bad = Lasso((4, 2), 1)
    assert not evaluate_path(ev.path, bad, ref)
    assert run_problems(k, Lasso((4, 0, 1), 0))  # 1 -> 4 is no edge, 4 -> 0 neither


# --- CTL*: a brute-force reference on tiny structures -------------------------------------------


def lassos(k, s, max_len):
    """Every simple lasso from ``s`` of at most ``max_len`` states."""
    out = []

    def grow(path):
        for t in k.successors(path[-1]).tolist():
            if t in path:
                out.append(Lasso(tuple(path), path.index(t)))
            elif len(path) < max_len:
                grow(path + [t])

    grow([s])
    return out


def brute_sat(k, t):
    """CTL* by enumeration: E phi holds at s when some lasso from s satisfies phi (on a
    structure of n states, an ultimately periodic witness exists among lassos of length
    at most n times the automaton's size; here the formulas need few unrollings)."""
    n = k.n_states

    def sat(u):
        op = u.op
        if op in ("E", "A"):
            phi = u.args[0] if op == "E" else _neg(u.args[0])
            res = np.zeros(n, dtype=bool)
            for s in range(n):
                res[s] = any(evaluate_path(phi, lz, sat) for lz in unrolled(k, s))
            return res if op == "E" else ~res
        if op == "ap":
            return k.holds(u.name)
        return ReferenceLabelling(k).sat(u) if op in ("true", "false") else _bool(u, sat, n)

    return sat(t)


def unrolled(k, s):
    """Lassos and their cycles unrolled twice (enough for the formulas here)."""
    out = []
    for lz in lassos(k, s, k.n_states):
        out.append(lz)
        cyc = lz.cycle
        out.append(Lasso(lz.states + cyc, lz.loop + len(cyc)))
    return out


def _neg(t):
    from petriplan.spec.ctl import Ctl

    return Ctl("not", (t,))


def _bool(u, sat, n):
    a = [sat(x) for x in u.args]
    op = u.op
    if op == "not":
        return ~a[0]
    if op == "and":
        return np.logical_and.reduce(a)
    if op == "or":
        return np.logical_or.reduce(a)
    if op == "->":
        return ~a[0] | a[1]
    return a[0] == a[1]


STAR = [
    "E (F G p)",
    "AG E (F G r)",
    "E (G F p & G !r)",
    "A (G F p -> F q)",
    "E (X p U (q & X r))",
    "E (F (q & X EG p))",
    "A (F G r | G F p)",
    "EF E (G (p | q) & F q)",
]


@pytest.mark.parametrize(("seed", "text"), list(enumerate(STAR)))
def test_ctlstar_equals_brute_force(seed, text):
    rng = np.random.default_rng(seed)
    f = parse_ctl(text)
    for _ in range(6):
        k = random_structure(rng, int(rng.integers(2, 6)))
        holds, ev, lab = check(k, f.tree)
        assert np.array_equal(lab.sat(f.tree), brute_sat(k, f.tree)), text
        if ev is not None:
            assert run_problems(k, ev.lasso) == []
            assert evaluate_path(ev.path, ev.lasso, ReferenceLabelling(k).sat)


def test_classification():
    assert parse_ctl("AG EF p").is_ctl and parse_ctl("AG EF p").quantifier is None
    f = parse_ctl("E[!q U p]")
    assert f.is_ctl and f.quantifier == "E"
    g = parse_ctl("A (G F p -> F q)")
    assert not g.is_ctl and g.quantifier == "A"
    h = parse_ctl("AG E (F G p)")
    assert not h.is_ctl and h.quantifier is None


@pytest.mark.parametrize(
    ("text", "column"),
    [("F p", 1), ("E[p U", 6), ("AG (EF p & E (F G q))", 12), ("p & $", 5), ("E p U q", 5)],
)
def test_syntax_errors_carry_the_column(text, column):
    with pytest.raises(SpecError) as e:
        parse_ctl(text, star=False)
    assert e.value.column == column


def test_unknown_region_has_its_column():
    with pytest.raises(SpecError) as e:
        parse_ctl("AG EF Y9", ["Y1", "Y2"])
    assert e.value.column == 7


def test_a_deadlock_is_refused():
    with pytest.raises(InputError):
        kripke_from_edges(PROPS, np.array([0, 0]), np.array([0]), np.array([1]))


def test_formatting_round_trips():
    for text in FORMULAS + STAR:
        t = parse_ctl(text).tree
        assert parse_ctl(str(t)).tree == t


def test_all_small_formula_pairs_agree():
    k = small()
    atoms = ["p", "q", "EX r", "AG !p"]
    for a, b in itertools.product(atoms, repeat=2):
        for text in (f"E[{a} U {b}]", f"A[{a} U {b}]", f"E[{a} R {b}]"):
            t = parse_ctl(text).tree
            _, _, lab = check(k, t)
            assert set(np.flatnonzero(lab.sat(t)).tolist()) == ref_sat(k, t), text
