"""MITL syntax: precedence, intervals, round trips through format_mitl, and every error with
its column."""

from __future__ import annotations

import random

import pytest

from petriplan.errors import SpecError
from petriplan.spec.mitl import (
    INF,
    MAX_DEPTH,
    Always,
    And,
    Atom,
    Const,
    Eventually,
    Interval,
    Not,
    Or,
    Until,
    atoms,
    conjuncts,
    format_mitl,
    horizon,
    needs_quotes,
    nnf,
    parse_mitl,
    seconds_text,
)

REGIONS = ("Y1", "Y2", "Depot", "G", "Goal")
ROBOTS = ("r1", "r2")
TYPES = ("ground", "air")


def tree(text: str):
    return parse_mitl(text, REGIONS, robots=ROBOTS, types=TYPES).tree


def err(text: str) -> SpecError:
    with pytest.raises(SpecError) as e:
        parse_mitl(text, REGIONS, robots=ROBOTS, types=TYPES, source="mitl")
    return e.value


a, b, c = Atom("Y1"), Atom("Y2"), Atom("Depot")


def test_precedence_low_to_high():
    assert tree("Y1 | Y2 & Depot") == Or((a, And((b, c))))
    assert tree("Y1 & Y2 U Depot") == And((a, Until(Interval(), b, c)))
    assert tree("!Y1 U Y2") == Until(Interval(), Not(a), b)
    assert tree("F Y1 U Y2") == Until(Interval(), Eventually(Interval(), a), b)
    assert tree("Y1 -> Y2 | Depot") == Or((Not(a), Or((b, c))))
    both, neither = And((a, b)), And((Not(a), Not(b)))
    assert tree("Y1 <-> Y2") == Or((both, neither))
    assert tree("Y1 <-> Y2 -> Depot") == tree("Y1 <-> (Y2 -> Depot)")


def test_associativity():
    # U and -> to the right, & and | n-ary
    assert tree("Y1 U Y2 U Depot") == Until(Interval(), a, Until(Interval(), b, c))
    assert tree("Y1 -> Y2 -> Depot") == tree("Y1 -> (Y2 -> Depot)")
    assert tree("Y1 & Y2 & Depot") == And((a, b, c))
    assert tree("(Y1 & Y2) & Depot") == And((And((a, b)), c))


def test_spot_spellings():
    assert tree("Y1 && Y2 || ~Depot") == tree("Y1 & Y2 | !Depot")
    assert tree("Y1 => Y2") == tree("Y1 -> Y2")
    assert tree("Y1 <=> Y2") == tree("Y1 <-> Y2")
    assert tree("true U false") == Until(Interval(), Const(True), Const(False))


def test_intervals():
    assert tree("F[0,60] Depot") == Eventually(Interval(0, 60), c)
    assert tree("G[0.5,10.25] Y1") == Always(Interval(0.5, 10.25), a)
    assert tree("Y1 U[5,20] Y2") == Until(Interval(5, 20), a, b)
    assert tree("F[10,inf) Y1") == Eventually(Interval(10, INF), a)
    assert tree("F[10,oo) Y1") == tree("F[10,inf) Y1")
    assert tree("F Y1") == tree("F[0,inf) Y1") == Eventually(Interval(0, INF), a)
    assert tree("F [ 1 , 2 ] Y1") == Eventually(Interval(1, 2), a)
    assert tree("G[3,3] Y1") == Always(Interval(3, 3), a)  # a point
    assert tree("F[.5,1.] Y1") == Eventually(Interval(0.5, 1.0), a)
    assert tree("G F[0,20] Y1") == Always(Interval(), Eventually(Interval(0, 20), a))


def test_names_quotes_and_selectors():
    assert tree('F "G"') == Eventually(Interval(), Atom("G"))
    assert tree("Goal") == Atom("Goal")  # a word, not G oal
    assert tree("Y1@r1 & Y2@ground") == And((Atom("Y1@r1"), Atom("Y2@ground")))
    assert tree('"Y1@air"') == Atom("Y1@air")
    f = parse_mitl("F Y1 & G !Y2 & F (Y1 & Depot)", REGIONS)
    assert f.propositions == ("Y1", "Y2", "Depot")
    assert parse_mitl("F Y7", None).propositions == ("Y7",)  # no names: nothing checked
    assert needs_quotes("G") and needs_quotes("a b") and needs_quotes("1x")
    assert not needs_quotes("Goal") and not needs_quotes("Y1@r1")


@pytest.mark.parametrize(
    "text",
    [
        "F[0,60] Depot & G[0,300] !Y2 & F (Y1 & G[0,10] Y1)",
        "Y1 U (Y2 U Depot)",
        "(Y1 U Y2) U Depot",
        "!(Y1 U[1,2] Y2) | F[0.1,0.30000000000000004] Y1",
        'G[0,100] F[0,20] "G"',
        "F[0,1234567.125] Y1 & G[1e-3 ,2] Y2".replace("1e-3 ", "0.001"),
        "F[0,100000000000000000000] Y1",
        "Y1 <-> Y2",
        "!!F !G Y1",
        "true & !false",
    ],
)
def test_round_trip_through_format(text):
    t = tree(text)
    assert tree(format_mitl(t)) == t


def _random_tree(rng: random.Random, depth: int):
    if depth == 0 or rng.random() < 0.2:
        return rng.choice([Atom("Y1"), Atom("Y2"), Atom("G"), Atom("Y1@r2"), Const(True)])
    bounds = [0, 0.5, 1, 2.25, 10, INF]
    lo = rng.choice(bounds[:-1])
    iv = Interval(lo, rng.choice([x for x in bounds if x >= lo]))
    k = rng.randrange(6)
    if k == 0:
        return Not(_random_tree(rng, depth - 1))
    if k in (1, 2):
        kids = tuple(_random_tree(rng, depth - 1) for _ in range(rng.randint(2, 3)))
        return And(kids) if k == 1 else Or(kids)
    if k == 3:
        return Eventually(iv, _random_tree(rng, depth - 1))
    if k == 4:
        return Always(iv, _random_tree(rng, depth - 1))
    return Until(iv, _random_tree(rng, depth - 1), _random_tree(rng, depth - 1))


def test_random_trees_round_trip():
    rng = random.Random(13)
    for _ in range(300):
        t = _random_tree(rng, 4)
        assert tree(format_mitl(t)) == t, format_mitl(t)


def test_seconds_text_reads_back_exactly():
    for x in (0.0, 60.0, 0.1, 72.3, 1e20, 1e-7, 123456.789, 2.5e-12):
        assert float(seconds_text(x)) == x
        assert "e" not in seconds_text(x)
    assert seconds_text(60.0) == "60" and seconds_text(0.5) == "0.5"


def test_helpers():
    t = tree("F[0,60] Depot & (G[0,300] !Y2 & F[1,2] (Y1 U[0,3] Y2))")
    assert len(conjuncts(t)) == 3 and conjuncts(Atom("Y1")) == (Atom("Y1"),)
    assert atoms(t) == ("Depot", "Y2", "Y1")
    assert horizon(t) == 300 and horizon(tree("F[0,2] G[1,3] Y1")) == 5
    assert horizon(tree("F Y1")) == INF
    assert nnf(tree("!F[0,5] (Y1 & !Y2)")) == tree("G[0,5] (!Y1 | Y2)")


# --------------------------------------------------------------------------------------------
# errors, each with its column


@pytest.mark.parametrize(
    ("text", "column", "words"),
    [
        ("F[0,inf] Y1", 8, "close it with ')'"),
        ("F[0,oo] Y1", 7, "[0,oo)"),
        ("F[0,10) Y1", 7, "intervals are closed"),
        ("F(0,10) Y1", 2, "square brackets"),
        ("F(-1,10) Y1", 2, "square brackets"),
        ("F[,10] Y1", 3, "lower bound is missing"),
        ("F[5,] Y1", 5, "upper bound is missing"),
        ("F[5] Y1", 4, "expected ','"),
        ("F[] Y1", 3, "lower bound is missing"),
        ("F[20,5] Y1", 3, "ends before it begins"),
        ("G[3,2.5] Y1", 3, "ends before it begins"),
        ("F[-1,5] Y1", 3, "not negative"),
        ("F[0,-5] Y1", 5, "not negative"),
        ("F[inf,inf) Y1", 3, "finite"),
        ("F[0," + "9" * 400 + "] Y1", 5, "too large"),
        ("F[0,1e3] Y1", 5, "without an exponent"),
        ("F[0,5 Y1", 7, "expected ']'"),
        ("F[0,x] Y1", 5, "expected the interval's upper bound"),
        ("X Y1", 1, "no next instant"),
        ("Y1 & X[0,1] Y2", 6, "no next instant"),
        ("F Y3", 3, "unknown region 'Y3'"),
        ("F Depo", 3, "did you mean 'Depot'"),
        ("Y1@bob", 4, "unknown robot or type 'bob'"),
        ('F "Y1@bob"', 7, "unknown robot or type 'bob'"),
        ("GF Y1", 1, "write temporal operators apart"),
        ("FY1", 1, "write the operator apart"),
        ("F G", 4, "expected a formula"),
        ("F", 2, "expected a formula"),
        ("G & Y1", 3, "expected a formula"),
        ("Y1 R Y2", 4, "write p R q as !(!p U !q)"),
        ("Y1 Y2", 4, "expected &, |"),
        ("(Y1", 4, "to close the '(' at column 1"),
        ("Y1)", 3, "no '(' is open"),
        ("Y1 [0,3]", 4, "right after its operator"),
        ("Y1 & ", 6, "expected a formula"),
        ('"Y1', 1, "not closed"),
        ('F ""', 3, "empty"),
        ("Y1 # Y2", 4, "unexpected character '#'"),
        ("count(Y1) >= 2", 1, "counts"),
        ("U Y1", 1, "expected a formula"),
    ],
)
def test_errors_say_what_and_where(text, column, words):
    e = err(text)
    assert e.column == column, str(e)
    assert words in e.message, e.message
    assert e.source == "mitl" and e.text == text


def test_a_region_named_like_an_operator_gets_the_quote_hint():
    e = err("F G")
    assert '"G"' in e.message  # G is a region of the scenario: quote it


def test_empty_and_not_text():
    for bad in ("", "   "):
        with pytest.raises(SpecError, match="empty"):
            parse_mitl(bad, REGIONS)
    with pytest.raises(SpecError, match="empty"):
        parse_mitl(None, REGIONS)  # type: ignore[arg-type]  # a caller's mistake, refused


def test_nesting_is_capped_like_the_other_parsers():
    ok = "(" * (MAX_DEPTH - 1) + "Y1" + ")" * (MAX_DEPTH - 1)
    assert tree(ok) == a
    e = err("(" * (MAX_DEPTH + 1) + "Y1" + ")" * (MAX_DEPTH + 1))
    assert "brackets deep" in e.message and e.column == MAX_DEPTH + 1
    assert "levels deep" in err("!" * (MAX_DEPTH + 1) + "Y1").message
    assert "levels deep" in err("F " * (MAX_DEPTH + 1) + "Y1").message
    assert "levels deep" in err(" U ".join(["Y1"] * (MAX_DEPTH + 2))).message
    assert "levels deep" in err(" -> ".join(["Y1"] * (MAX_DEPTH + 2))).message
    assert "parts" in err(" <-> ".join(["Y1"] * 20)).message


def test_selectors_without_a_team_are_refused():
    with pytest.raises(SpecError, match="unknown robot or type 'r1'"):
        parse_mitl("F Y1@r1", REGIONS)
