"""Regular missions: syntax, errors, the automaton (Thompson construction, no Spot) against a
direct simulation, and planning one on the seed-like example."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from petriplan.errors import SpecError
from petriplan.spec.automata import accepts_lasso, letter_mask
from petriplan.spec.regex import parse_regex, regex_automaton, regex_matches

REGIONS = ("y1", "y2", "y3", "y4")


def words(props, max_len):
    letters = [
        frozenset(c) for k in range(len(props) + 1) for c in itertools.combinations(props, k)
    ]
    for n in range(1, max_len + 1):
        for w in itertools.product(letters, repeat=n):
            if all(a != b for a, b in zip(w, w[1:], strict=False)):  # team words never repeat
                yield list(w)


def test_visit_then_visit():
    r = parse_regex(".* ; y1 ; .* ; y2", REGIONS)
    assert r.propositions == ("y1", "y2")
    assert regex_matches(r, [[], ["y1"], [], ["y2"]])
    assert regex_matches(r, [["y1"], ["y1", "y2"]])
    assert not regex_matches(r, [[], ["y2"], [], ["y1"]])
    # the last letter repeats forever: a prefix ending in it counts
    assert regex_matches(r, [["y1"], ["y2"]])
    # lasso: the cycle brings y2 after y1
    assert regex_matches(r, [[]], [["y1"], [], ["y2"], []])


def test_from_y1_to_y2_then_y3_avoiding_the_rest():
    r = parse_regex("y1 ; [!y3 & !y4]* ; y2 ; [!y4]* ; y3", REGIONS)
    assert regex_matches(r, [["y1"], [], ["y2"], [], ["y3"]])
    assert not regex_matches(r, [["y1"], ["y4"], ["y2"], ["y3"]])
    assert not regex_matches(r, [[], ["y1"], ["y2"], ["y3"]])  # must start in y1
    assert not regex_matches(r, [["y1"], ["y3"], ["y2"], ["y3"]])


def test_operators():
    r = parse_regex("(y1 | y2){2} ; y3? ; [y4 -> y1]+ ; !y1", REGIONS)
    assert regex_matches(r, [["y1"], ["y2"], ["y3"], [], ["y1", "y4"], []])
    assert not regex_matches(r, [["y1"], ["y3"], [], []])
    assert regex_matches(parse_regex("y1{1,}", REGIONS), [["y1"], ["y1", "y2"]])
    assert regex_matches(parse_regex("true", REGIONS), [[]])
    assert not regex_matches(parse_regex("false", REGIONS), [[]], [["y1"]])
    assert regex_matches(parse_regex("[y1 <-> y2]", REGIONS), [["y1", "y2"]])
    assert regex_matches(parse_regex("y1?", REGIONS), [[]])  # the empty prefix


@pytest.mark.parametrize(
    "text",
    [
        ".* ; y1 ; .* ; y2",
        "y1 ; [!y3]* ; y2 ; [!y3]* ; y3",
        "(y1 | y2)+ ; [y1 & y2]",
        "(. ; y1){2,3} ; !y2",
        "[!y1]* ; (y2 | y3) ; y1?",
    ],
)
def test_automaton_agrees_with_direct_simulation(text):
    """Every team word of up to 4 letters over 3 regions, as a stop and as a lasso: the Büchi
    automaton and the direct Thompson simulation give the same answer."""
    r = parse_regex(text, REGIONS)
    aut = regex_automaton(r)
    assert aut.cosafe and not aut.stutter_invariant
    props = r.propositions

    def m(w):
        return [letter_mask(x, aut.propositions) for x in w]

    for w in words(props, 4):
        assert regex_matches(r, w) == accepts_lasso(aut, m(w)), w
    rng = np.random.default_rng(1)
    all_words = list(words(props, 3))
    for _ in range(100):
        pre = all_words[rng.integers(len(all_words))]
        cyc = all_words[rng.integers(len(all_words))]
        assert regex_matches(r, pre, cyc) == accepts_lasso(aut, m(pre), m(cyc))


@pytest.mark.parametrize(
    ("text", "column", "fragment"),
    [
        ("y1 & y2", 4, "in brackets"),
        ("y1 ;", 5, "expected a letter"),
        ("[y1 & ]", 7, "expected a region"),
        ("y1{3,1}", 7, "max < min"),
        ("(y1", 4, "expected ')'"),
        ("y9", 1, "unknown region 'y9'"),
        ("", 1, "empty"),
        ("y1 $ y2", 4, "unexpected character"),
    ],
)
def test_errors_name_the_column(text, column, fragment):
    with pytest.raises(SpecError) as err:
        parse_regex(text, REGIONS)
    assert err.value.column == column
    assert fragment in str(err.value)


def test_did_you_mean():
    with pytest.raises(SpecError, match="did you mean 'y1'"):
        parse_regex(".* ; Y1", REGIONS)


def test_plan_a_regular_mission_without_spot(monkeypatch, seed_scenario):
    """Regular missions need no Spot: planned on the seed-like example, verified on the timed
    trajectories; the word visits Y1, then Y3, and never Y2 in between."""
    import sys

    from petriplan.pipeline.temporal import plan_ltl_mission

    monkeypatch.setitem(sys.modules, "spot", None)
    r = plan_ltl_mission(seed_scenario, ".* ; Y1 ; [!Y2]* ; Y3", kind="regex")
    assert r.plan.status.has_plan and r.verdict.ok
    word = [set(x) for x in r.verdict.word]
    i = next(j for j, x in enumerate(word) if "Y1" in x)
    k = next(j for j in range(i, len(word)) if "Y3" in word[j])
    assert all("Y2" not in x for x in word[i : k + 1])
    assert regex_matches(r.spec, r.verdict.word)
