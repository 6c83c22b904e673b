"""LTL missions: parsing and classification through Spot, evaluation on lasso words, automata
(from Spot and from HOA text), and the message when Spot is missing."""

from __future__ import annotations

import itertools
import sys
from pathlib import Path

import numpy as np
import pytest

from petriplan.errors import OptionalDependencyError, SpecError
from petriplan.spec.automata import (
    Guard,
    accepts_lasso,
    letter_mask,
    stay_guards,
    stay_states,
)
from petriplan.spec.hoa import read_hoa

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
REGIONS = ("A", "B", "C")


def test_missing_spot_gives_a_clear_message(monkeypatch):
    from petriplan.spec.ltl import parse_ltl

    monkeypatch.setitem(sys.modules, "spot", None)  # importing it now fails
    with pytest.raises(OptionalDependencyError) as err:
        parse_ltl("F A", REGIONS)
    msg = str(err.value)
    assert "planning an LTL mission needs" in msg and "spottl" in msg and "petriplan[ltl]" in msg
    assert isinstance(err.value, ImportError)


def test_missing_spot_in_the_pipeline_is_an_input_level_error(monkeypatch, seed_scenario):
    """The CLI maps OptionalDependencyError to exit 2 with one line: the pipeline must raise
    exactly that, before any work, for LTL; regular missions need no Spot."""
    from petriplan.pipeline.temporal import plan_ltl_mission

    monkeypatch.setitem(sys.modules, "spot", None)
    with pytest.raises(OptionalDependencyError):
        plan_ltl_mission(seed_scenario, "F Y1")
    result = plan_ltl_mission(seed_scenario, ".* ; Y1", kind="regex")
    assert result.verdict is not None and result.verdict.ok


def test_cli_prints_one_line_without_spot(monkeypatch, capsys, tmp_path):
    """`petriplan plan SCENARIO --ltl ...` without Spot: one line naming the extra, exit 2, no
    plan file; a regular mission on the same command line needs no Spot."""
    from petriplan.cli import main

    monkeypatch.setitem(sys.modules, "spot", None)
    out = tmp_path / "plan.json"
    code = main(["plan", str(EXAMPLES / "seed.yaml"), "--ltl", "F Y1", "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and "spottl" in err[0] and "petriplan[ltl]" in err[0]
    assert not out.exists()
    code = main(["plan", str(EXAMPLES / "seed.yaml"), "--regex", ".* ; Y1", "-q"])
    assert code == 0


# --------------------------------------------------------------------------------------------
# parsing and classification


def test_parse_and_classify():
    pytest.importorskip("spot")
    from petriplan.spec.ltl import parse_ltl

    f = parse_ltl("F (A & F B) & G !C", REGIONS)
    assert f.propositions == ("A", "B", "C")
    assert f.mp_class == "obligation" and not f.cosafe and f.stutter_invariant
    g = parse_ltl("F A & (!B U C)", REGIONS)
    assert g.mp_class == "guarantee" and g.cosafe
    assert parse_ltl("G F A", REGIONS).mp_class == "recurrence"
    assert parse_ltl("F G A", REGIONS).mp_class == "persistence"
    x = parse_ltl("X A", REGIONS)
    assert x.cosafe and not x.stutter_invariant
    # a formula in both the safety and the guarantee class is co-safe
    assert parse_ltl("A", REGIONS).cosafe


def test_syntax_errors_carry_spots_column():
    pytest.importorskip("spot")
    from petriplan.spec.ltl import parse_ltl

    with pytest.raises(SpecError) as err:
        parse_ltl("F (A & ", REGIONS)
    assert err.value.column == 8
    assert "LTL syntax error" in str(err.value)
    with pytest.raises(SpecError) as err:
        parse_ltl("F A &&& B", REGIONS)
    assert err.value.column == 7


def test_unknown_region_is_named_with_its_column():
    pytest.importorskip("spot")
    from petriplan.spec.ltl import parse_ltl

    with pytest.raises(SpecError) as err:
        parse_ltl("F A & G !Bb", REGIONS)
    e = err.value
    assert e.column == 10 and "unknown region 'Bb'" in str(e) and "did you mean 'B'" in str(e)


def test_psl_is_refused_and_empty_text_too():
    pytest.importorskip("spot")
    from petriplan.spec.ltl import parse_ltl

    with pytest.raises(SpecError, match="PSL"):
        parse_ltl("{A ; B}[]-> C", REGIONS)
    with pytest.raises(SpecError, match="empty"):
        parse_ltl("  ", REGIONS)


def test_quoted_region_names_that_look_like_operators():
    pytest.importorskip("spot")
    from petriplan.spec.ltl import evaluate_lasso, parse_ltl

    f = parse_ltl('F "G" & G !X1', ("G", "X1"))
    assert f.propositions == ("G", "X1")
    assert evaluate_lasso(f.tree, [[], ["G"]])
    assert not evaluate_lasso(f.tree, [["X1"], ["G"]])


# --------------------------------------------------------------------------------------------
# evaluation on lasso words: exact answers, and agreement with Spot's automata


def _letters(props):
    return [frozenset(c) for k in range(len(props) + 1) for c in itertools.combinations(props, k)]


def test_evaluate_lasso_exact_answers():
    pytest.importorskip("spot")
    from petriplan.spec.ltl import evaluate_lasso, parse_ltl

    f = parse_ltl("F (A & F B) & G !C", REGIONS).tree
    assert evaluate_lasso(f, [[], ["A"], [], ["B"]])
    assert not evaluate_lasso(f, [[], ["B"], ["A"]])  # B before A only
    assert not evaluate_lasso(f, [["A"], ["C"], ["B"]])  # C seen
    assert evaluate_lasso(f, [["A", "B"]])  # one letter with both, forever
    g = parse_ltl("G F A & G F B", REGIONS).tree
    assert evaluate_lasso(g, [[]], [["A"], ["B"]])
    assert not evaluate_lasso(g, [[]], [["A"], []])
    assert evaluate_lasso(g, [["A", "B"]])
    u = parse_ltl("!A U B", REGIONS).tree
    assert evaluate_lasso(u, [[], ["B"]]) and not evaluate_lasso(u, [["A"], ["B"]])
    assert not evaluate_lasso(u, [[]])  # B never comes
    w = parse_ltl("!A W B", REGIONS).tree
    assert evaluate_lasso(w, [[]])  # weak until: B may never come
    x = parse_ltl("X A", REGIONS).tree
    assert evaluate_lasso(x, [[], ["A"]]) and not evaluate_lasso(x, [["A"], []])
    r = parse_ltl("A R B", REGIONS).tree
    assert evaluate_lasso(r, [["B"]]) and evaluate_lasso(r, [["B"], ["A", "B"], []])
    assert not evaluate_lasso(r, [["B"], []])
    m = parse_ltl("A M B", REGIONS).tree
    assert not evaluate_lasso(m, [["B"]]) and evaluate_lasso(m, [["B"], ["A", "B"], []])


@pytest.mark.parametrize(
    "text",
    [
        "F (A & F B) & G !C",
        "G F A & G F B",
        "!A U (B & X C)",
        "F G A | G F (B <-> C)",
        "(A R B) xor (C W A)",
        "A M (X B -> F C)",
    ],
)
def test_evaluator_agrees_with_spots_automaton(text):
    """On all lasso words over 3 regions with short prefix and cycle: the evaluator (no Spot)
    and acceptance by Spot's Büchi automaton (converted) give the same answer."""
    pytest.importorskip("spot")
    from petriplan.spec.ltl import evaluate_lasso, ltl_automaton, parse_ltl

    f = parse_ltl(text, REGIONS)
    aut = ltl_automaton(f)
    letters = _letters(f.propositions)
    rng = np.random.default_rng(7)
    for _ in range(150):
        pre = [letters[i] for i in rng.integers(len(letters), size=rng.integers(0, 4))]
        cyc = [letters[i] for i in rng.integers(len(letters), size=rng.integers(1, 4))]
        masks = [letter_mask(x, aut.propositions) for x in pre]
        cmask = [letter_mask(x, aut.propositions) for x in cyc]
        assert evaluate_lasso(f.tree, pre, cyc) == accepts_lasso(aut, masks, cmask), (pre, cyc)


def test_stay_guards_match_stay_states():
    pytest.importorskip("spot")
    from petriplan.spec.ltl import ltl_automaton, parse_ltl

    aut = ltl_automaton(parse_ltl("F (A & F B) & G !C", REGIONS))
    guards = stay_guards(aut)
    for letter in range(8):
        states = stay_states(aut, letter)
        assert [g.holds(letter) for g in guards] == states.tolist()


# --------------------------------------------------------------------------------------------
# HOA (no Spot needed to read it)

HOA_FAB = """HOA: v1
States: 3
Start: 1
AP: 3 "A" "B" "C"
acc-name: Buchi
Acceptance: 1 Inf(0)
properties: trans-labels explicit-labels state-acc stutter-invariant
--BODY--
State: 0
[!1&!2] 0
[1&!2] 2
State: 1
[0&!1&!2] 0
[!0&!2] 1
[0&1&!2] 2
State: 2 {0}
[!2] 2
--END--
"""


def test_read_hoa_buchi():
    aut = read_hoa(HOA_FAB, source="fab.hoa")
    assert aut.propositions == REGIONS and aut.n_states == 3 and aut.stutter_invariant
    L = {"": 0, "A": 1, "B": 2, "C": 4, "AB": 3}
    assert accepts_lasso(aut, [L[""], L["A"], L[""], L["B"]], [])
    assert not accepts_lasso(aut, [L["B"], L["A"]], [])
    assert not accepts_lasso(aut, [L["A"], L["C"], L["B"]], [])
    assert aut.kind == "hoa" and not aut.cosafe


def test_read_hoa_generalised_transition_based():
    text = """HOA: v1
States: 1
Start: 0
AP: 2 "a" "b"
Acceptance: 2 Inf(0)&Inf(1)
--BODY--
State: 0
[!0&!1] 0
[!0&1] 0 {0}
[0&!1] 0 {1}
[0&1] 0 {0 1}
--END--"""
    aut = read_hoa(text)
    a, b = 1, 2
    assert accepts_lasso(aut, [0], [a, b])
    assert accepts_lasso(aut, [0], [a | b])
    assert not accepts_lasso(aut, [0], [a, 0])
    assert not accepts_lasso(aut, [a])


def test_read_hoa_aliases_state_labels_and_several_starts():
    text = """HOA: v1
States: 2
Start: 0
Start: 1
AP: 1 "a"
Alias: @a 0
Acceptance: 1 Inf(0)
--BODY--
State: [@a] 0 {0}
0
State: [!@a] 1
1
--END--"""
    aut = read_hoa(text)
    assert accepts_lasso(aut, [1], []) and not accepts_lasso(aut, [1, 0], [])
    # state 1 is not accepting: "never a" is rejected
    assert not accepts_lasso(aut, [0], [])


@pytest.mark.parametrize(
    ("text", "fragment", "line"),
    [
        ("States: 1\n", "must begin with 'HOA: v1'", 1),
        ('HOA: v1\nStart: 0\nAP: 1 "a"\nAcceptance: 1 Fin(0)\n--BODY--\n--END--', "Fin(0)", 4),
        (
            'HOA: v1\nStates: 1\nStart: 0\nAP: 1 "a"\nAcceptance: 1 Inf(0)\n--BODY--\n'
            "State: 0\n[0 & 3] 0\n--END--",
            "proposition 3 is not declared",
            8,
        ),
        (
            'HOA: v1\nStates: 1\nStart: 0\nAP: 1 "a"\nAcceptance: 1 Inf(0)\n--BODY--\n'
            "State: 0\n0\n--END--",
            "implicit",
            8,
        ),
        (
            'HOA: v1\nStates: 1\nStart: 0\nAP: 1 "a"\nAcceptance: 1 Inf(0)\n--BODY--\n'
            "State: 0\n[0] 4\n--END--",
            "beyond",
            None,
        ),
    ],
)
def test_hoa_errors_name_the_problem_and_the_line(text, fragment, line):
    with pytest.raises(SpecError) as err:
        read_hoa(text, source="bad.hoa")
    assert fragment in str(err.value) and "bad.hoa" in str(err.value)
    assert err.value.line == line


def test_hoa_round_trip_through_spot_agrees():
    spot = pytest.importorskip("spot")
    from petriplan.spec.automata import from_spot

    for text in ("F (a & F b) & G !c", "G F a & F G !b", "a U (b R c)"):
        sa = spot.translate(spot.formula(text), "BA", "sbacc")
        mine = read_hoa(sa.to_str("hoa"))
        theirs = from_spot(
            sa, ("c", "b", "a"), kind="ltl", source=text, stutter_invariant=True, cosafe=False
        )
        letters = _letters(("a", "b", "c"))
        rng = np.random.default_rng(3)
        for _ in range(100):
            pre = [letters[i] for i in rng.integers(len(letters), size=rng.integers(0, 3))]
            cyc = [letters[i] for i in rng.integers(len(letters), size=rng.integers(1, 3))]

            def masks(word, aut):
                return [letter_mask(x, aut.propositions) for x in word]

            assert accepts_lasso(mine, masks(pre, mine), masks(cyc, mine)) == accepts_lasso(
                theirs, masks(pre, theirs), masks(cyc, theirs)
            )


def test_guard_basics():
    g = Guard.of([(1, 2), (1, 0), (4, 4)])  # (a & !b) | a | (c & !c)
    assert g.cubes == ((1, 0),)
    assert g.holds(1) and g.holds(3) and not g.holds(2)
    assert Guard.of([(0, 0), (1, 0)]).is_true and Guard.of([]).is_false
    assert g.format(("a", "b")) == "a"
