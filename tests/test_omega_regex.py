"""Omega-regular missions (``--omega-regex``): parsing and its errors, the Büchi automaton
against hand-written lassos and an independent reference matcher, and plans on the seed through
the command line, verified, with the cost of equivalent LTL missions."""

from __future__ import annotations

import itertools
import json
import re
from pathlib import Path

import pytest

from petriplan.cli import main
from petriplan.errors import SpecError
from petriplan.spec.automata import accepts_lasso, letter_mask
from petriplan.spec.omega import is_omega, omega_automaton, parse_omega_regex
from petriplan.spec.regex import parse_regex
from petriplan.verify.temporal import mission_word

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SEED = str(EXAMPLES / "seed.yaml")
REGIONS = ("Y1", "Y2", "Y3", "Y4", "Y5")


# --------------------------------------------------------------------------------------------
# parsing


def test_juxtaposition_is_concatenation():
    a = parse_omega_regex("(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w", REGIONS)
    b = parse_omega_regex("[!Y2]* ; Y1 ; ((Y3 | Y4) ; [!Y2]*)^w", REGIONS)
    assert a.tree == b.tree
    assert a.propositions == ("Y2", "Y1", "Y3", "Y4")
    assert a.tree[0] == "cat" and a.tree[-1][0] == "omega" and is_omega(a.tree)
    assert str(a) == "(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w"


def test_plain_regular_expressions_read_juxtaposition_too():
    """Juxtaposition is new syntax for the regular missions: text that parsed before keeps its
    tree, and ``A B`` (an error before) is ``A ; B``."""
    assert parse_regex("Y1 Y2* !Y3", REGIONS).tree == parse_regex("Y1 ; Y2* ; !Y3", REGIONS).tree
    assert parse_regex("(Y1 | Y2) [Y3 & Y4]", REGIONS).tree == (
        parse_regex("(Y1 | Y2) ; [Y3 & Y4]", REGIONS).tree
    )
    with pytest.raises(SpecError, match="in brackets") as err:
        parse_regex("Y1 & Y2", REGIONS)
    assert err.value.column == 4
    with pytest.raises(SpecError, match="unexpected character") as err:
        parse_regex("Y1^w", REGIONS)  # ^w is no regex operator
    assert err.value.column == 3


def test_unions_and_nested_terms():
    m = parse_omega_regex("Y1 (Y2^w | Y3 ; Y4^w) | .* ; (Y5)^w", REGIONS)
    assert m.tree[0] == "alt" and all(is_omega(t) for t in m.tree[1:])
    # selectors parse as in the other missions
    team = parse_omega_regex("(.* ; Y1@r1)^w", REGIONS, robots=("r1", "r2"), types=("ground",))
    assert team.propositions == ("Y1@r1",)


ERRORS = [
    ("Y1 ; Y2", 1, "ends with an omega iteration"),
    ("Y1 | Y2^w", 1, "omega term without ^w"),
    ("Y1^w | Y2", 8, "omega term without ^w"),
    ("Y1^w ; Y2", 8, "nothing can follow an omega iteration"),
    ("Y1^w Y2^w", 6, "nothing can follow an omega iteration"),
    ("(Y1^w)*", 7, "cannot repeat an infinite word"),
    ("Y1^w+", 5, "cannot repeat an infinite word"),
    ("(Y1 ; Y2^w){2}", 12, "cannot repeat an infinite word"),
    ("(Y1^w)^w", 7, "^w under another ^w"),
    ("Y1^w^w", 5, "^w under another ^w"),
    ("(Y1{0})^w", 8, "only the empty word"),
    ("((Y1 ; Y2){0})*^w", 16, "only the empty word"),
    ("[false]^w", 8, "no word at all"),
    ("Y1^x", 3, "the omega iteration is ^w"),
    ("y1 ; Y2^w", 1, "did you mean 'Y1'"),
    ("Y1 ; [Y9]^w", 7, "unknown region 'Y9'"),
    ("Y1 ; (Y2^w", 11, "expected ')'"),
    ("Y1 ; & Y2^w", 6, "expected a letter"),
    ("Y1 $ Y2^w", 4, "unexpected character"),
    ("", 1, "empty"),
]


@pytest.mark.parametrize(("text", "column", "fragment"), ERRORS)
def test_errors_name_the_column(text, column, fragment):
    with pytest.raises(SpecError) as err:
        parse_omega_regex(text, REGIONS)
    assert err.value.column == column
    assert fragment in str(err.value)


@pytest.mark.parametrize(("text", "column", "fragment"), ERRORS[::3])
def test_errors_exit_2_on_the_command_line(text, column, fragment, capsys):
    assert main(["plan", SEED, "--omega-regex", text, "-q"]) == 2
    err = capsys.readouterr().err
    assert "--omega-regex" in err and fragment in err and f"(column {column})" in err
    assert "Traceback" not in err


# --------------------------------------------------------------------------------------------
# the automaton


def _accepts(text, prefix, cycle=()):
    m = parse_omega_regex(text, REGIONS)
    aut = omega_automaton(m)
    props = aut.propositions
    return accepts_lasso(
        aut, [letter_mask(x, props) for x in prefix], [letter_mask(x, props) for x in cycle]
    )


LASSOS = [
    # (expression, prefix, cycle, accepted)
    ("(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w", [[], ["Y1"]], [["Y3"], []], True),
    ("(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w", [[], ["Y1"], ["Y4"]], [], True),  # Y4 forever
    ("(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w", [[], ["Y1"]], [["Y3"], ["Y2"]], False),
    ("(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w", [["Y2"], ["Y1"]], [["Y3"]], False),
    ("(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w", [[], ["Y1"]], [[]], False),  # no more Y3 / Y4
    ("(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w", [[], ["Y1"], ["Y3"]], [[], ["Y4"], []], True),
    ("(.* ; Y1 ; .* ; Y3)^w", [[]], [["Y1"], [], ["Y3"], []], True),
    ("(.* ; Y1 ; .* ; Y3)^w", [[]], [["Y1"], []], False),
    ("(.* ; Y1 ; .* ; Y3)^w", [["Y1", "Y3"]], [], True),
    ("(.* ; Y1 ; .* ; Y3)^w", [["Y1"], ["Y3"]], [], False),  # Y1 only once
    (".* ; (Y4)^w", [[], ["Y1"], ["Y4"]], [], True),
    (".* ; (Y4)^w", [["Y4"]], [[], ["Y4"]], False),
    ("(Y1 ; !Y1)^w", [["Y1"]], [[], ["Y1"]], True),
    ("(Y1 ; !Y1)^w", [[]], [["Y1"], []], False),  # the first letter is no Y1
    ("(Y1*)^w", [["Y1"]], [], True),  # the empty word of Y1* is dropped
    ("(Y1*)^w", [["Y1"]], [[], ["Y1"]], False),
    ("Y1^w | Y2 (Y3)^w", [["Y2"], ["Y3"]], [], True),
    ("Y1^w | Y2 (Y3)^w", [["Y1"], ["Y3"]], [], False),
    ("Y1 (Y2^w | Y3 ; Y4^w)", [["Y1"], ["Y3"], ["Y4"]], [], True),
    ("Y1 (Y2^w | Y3 ; Y4^w)", [["Y1"], ["Y2"], ["Y4"]], [], False),
    ("[!Y2]* ; Y1 ; .^w", [[], ["Y1"], ["Y2"]], [], True),
    ("[!Y2]* ; Y1 ; .^w", [[], ["Y2"], ["Y1"]], [], False),
    ("(Y1 ; Y2{2})^w", [["Y1"], ["Y2"], ["Y2"]], [["Y1"], ["Y2"], ["Y2"]], True),
    ("(Y1 ; Y2{2})^w", [["Y1"], ["Y2"]], [["Y1"], ["Y2"]], False),
]


@pytest.mark.parametrize(("text", "prefix", "cycle", "accepted"), LASSOS)
def test_the_automaton_on_hand_written_lassos(text, prefix, cycle, accepted):
    assert _accepts(text, prefix, cycle) is accepted


def test_cosafe_when_the_accepting_states_accept_everything():
    assert omega_automaton(parse_omega_regex("[!Y2]* ; Y1 ; .^w", REGIONS)).cosafe
    assert not omega_automaton(parse_omega_regex(".* ; (Y4)^w", REGIONS)).cosafe
    assert not omega_automaton(parse_omega_regex("(.* ; Y1 ; .* ; Y3)^w", REGIONS)).cosafe


# a reference independent of the automaton: Python's re on one character per letter, and the
# lasso's positions as a graph (w[p:] is in V^omega when a cycle of V-segments is reachable)


def _char_class(pred, letters, props):
    def holds(e, letter):
        op = e[0]
        if op == "name":
            return e[1] in letter
        if op == "const":
            return bool(e[1])
        if op == "not":
            return not holds(e[1], letter)
        if op == "and":
            return all(holds(a, letter) for a in e[1:])
        return any(holds(a, letter) for a in e[1:])

    chars = [chr(65 + m) for m, x in enumerate(letters) if holds(pred, set(x))]
    return "[" + "".join(chars) + "]" if chars else "(?!)"


POSTFIX = {"star": "*", "plus": "+", "opt": "?"}


def _python_re(tree, letters, props):
    op = tree[0]
    if op == "pred":
        return _char_class(tree[1], letters, props)
    sub = [_python_re(t, letters, props) for t in tree[1:] if isinstance(t, tuple)]
    if op == "cat":
        return "".join(f"(?:{s})" for s in sub)
    if op == "alt":
        return "|".join(f"(?:{s})" for s in sub)
    if op in POSTFIX:
        return f"(?:{sub[0]}){POSTFIX[op]}"
    if op == "rep":
        n, m = tree[2], tree[3]
        return f"(?:{sub[0]}){{{n},{'' if m is None else m}}}"
    raise AssertionError(op)


def _terms(tree):
    """(U or None, V) pairs, distributed by hand (not the library's omega_terms)."""
    if tree[0] == "omega":
        return [(None, tree[1])]
    if tree[0] == "alt":
        return [t for sub in tree[1:] for t in _terms(sub)]
    out = []
    for u, v in _terms(tree[-1]):
        out.append((("cat", *tree[1:-1], *([u] if u else [])), v))
    return out


def _reference(mission, prefix, cycle, wraps=8):
    props = mission.propositions
    letters = [
        tuple(p for p, b in zip(props, bits, strict=True) if b)
        for bits in itertools.product((False, True), repeat=len(props))
    ]
    code = {frozenset(x): chr(65 + i) for i, x in enumerate(letters)}
    pre = [code[frozenset(x) & frozenset(props)] for x in prefix]
    cyc = [code[frozenset(x) & frozenset(props)] for x in cycle] or [pre.pop()]
    n, loop = len(pre) + len(cyc), len(pre)
    horizon = n + wraps * len(cyc)
    word = "".join(pre + cyc * (wraps + 2 + horizon // len(cyc)))

    def node(i):
        return i if i < n else loop + (i - loop) % len(cyc)

    for u, v in _terms(mission.tree):
        vre = re.compile(_python_re(v, letters, props))
        step = {
            p: {node(p + k) for k in range(1, horizon) if vre.fullmatch(word, p, p + k)}
            for p in range(n)
        }
        ure = re.compile(_python_re(u, letters, props)) if u is not None else re.compile("")
        starts = {node(i) for i in range(horizon) if ure.fullmatch(word, 0, i)}
        # a cycle of V-segments reachable from a start
        reach, frontier = set(starts), list(starts)
        while frontier:
            p = frontier.pop()
            for q in step[p]:
                if q not in reach:
                    reach.add(q)
                    frontier.append(q)
        for p in reach:
            seen, frontier = set(), [p]
            while frontier:
                q = frontier.pop()
                for r in step[q]:
                    if r == p:
                        return True
                    if r not in seen:
                        seen.add(r)
                        frontier.append(r)
    return False


REFERENCE_EXPRESSIONS = [
    "(!Y2)* Y1 ((Y1 | Y3) (!Y2)*)^w",
    "(.* ; Y1 ; .* ; Y3)^w",
    ".* ; (Y3)^w",
    "(Y1 ; !Y1)^w | Y3 ; (.)^w",
    "(Y1* ; Y3)^w",
    "Y1? (Y3 (Y1 | Y2)? | Y1{2})^w",
    "[Y1 -> Y3]* ; ([Y1 & !Y3] ; .{1,2})^w",
    "(Y1 (Y2 Y3^w | .^w) | [!Y1]+ ; Y2^w)",
]


@pytest.mark.parametrize("text", REFERENCE_EXPRESSIONS)
def test_the_automaton_agrees_with_a_reference_matcher(text):
    m = parse_omega_regex(text, REGIONS)
    aut = omega_automaton(m)
    props = aut.propositions
    alphabet = [
        [p for p, b in zip(props, bits, strict=True) if b]
        for bits in itertools.product((False, True), repeat=len(props))
    ]
    words = [list(w) for k in range(3) for w in itertools.product(alphabet, repeat=k)]
    cycles = [w for w in words if w]
    agree = accepted = 0
    for pre in words:
        for cyc in cycles:
            got = accepts_lasso(
                aut, [letter_mask(x, props) for x in pre], [letter_mask(x, props) for x in cyc]
            )
            assert got == _reference(m, pre, cyc), (pre, cyc)
            agree += 1
            accepted += got
    assert 0 < accepted < agree  # both answers occur


# --------------------------------------------------------------------------------------------
# plans through the command line


def _plan(tmp_path, *args):
    out = tmp_path / "plan.json"
    code = main(["plan", SEED, *args, "--out", str(out), "-q"])
    return code, out


@pytest.mark.parametrize(
    "text",
    [
        "(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w",
        ".* ; (Y1 ; !Y1)^w",
        ".* ; Y1 ; (!Y2)^w",
        ".* ; Y1 ; [count(Y3) >= 2]^w",  # then two robots in Y3 for ever
    ],
)
def test_plans_are_verified_and_verify_again(tmp_path, capsys, text):
    code, out = _plan(tmp_path, "--omega-regex", text)
    assert code == 0
    raw = json.loads(out.read_text())
    temporal = raw["temporal"]
    assert temporal["kind"] == "omega" and temporal["mission"] == text
    m = parse_omega_regex(text, REGIONS)
    word, cycle = mission_word(m, temporal["word"], temporal["cycle_word"])
    assert _accepts(text, word, cycle) and _reference(m, word, cycle)
    if text.startswith(".* ; (Y1"):  # in and out of Y1 forever: a suffix cycle
        assert temporal["lasso"] and all("timed_cycle" in r for r in raw["robots"])
    capsys.readouterr()
    assert main(["verify", SEED, str(out)]) == 0
    assert "meets the mission" in capsys.readouterr().out
    # the same trajectories judged against a mission they do not meet
    temporal["mission"] = "[!Y1]* ; (Y2)^w"
    out.write_text(json.dumps(raw))
    assert main(["verify", SEED, str(out), "-q"]) == 3


@pytest.mark.parametrize("planner", ["petri", "product"])
@pytest.mark.parametrize(
    "text",
    [
        "(Y1 ; !Y1)^w",  # the robots start outside Y1: the first letter is no Y1
        ".* ; [Y1 & Y2 & Y3 & Y4] ; .^w",  # four disjoint regions at once, three robots
    ],
)
def test_an_infeasible_mission_exits_3(tmp_path, planner, text):
    code, out = _plan(tmp_path, "--omega-regex", text, "--planner", planner)
    assert code == 3
    raw = json.loads(out.read_text())
    assert raw["status"] == "infeasible" and raw["temporal"]["kind"] == "omega"


EQUIVALENT = [
    ("[!Y2]* ; Y1 ; .^w", "!Y2 U Y1"),
    ("(.* ; Y1 ; .* ; Y3)^w", "G F Y1 & G F Y3"),
    (".* ; (Y4)^w", "F G Y4"),
    (".* ; (!Y1 ; Y1)^w", "G F Y1 & G F !Y1"),
    ("[!Y2]* ; Y1 ; [!Y2]* ; Y3 ; ([!Y2])^w", "F (Y1 & F Y3) & G !Y2"),
    (".* ; [Y2 & Y4]^w | .* ; (Y1)^w", "F G (Y2 & Y4) | F G Y1"),
]


#: the product's lasso search tries every accepting product state cheaper than the best plan:
#: over 10 s for this automaton, whose accepting state begins every V block
SLOW = {("(.* ; Y1 ; .* ; Y3)^w", "product")}


@pytest.mark.parametrize(
    ("omega", "ltl", "planner"),
    [
        pytest.param(o, f, p, marks=[pytest.mark.slow] if (o, p) in SLOW else [])
        for o, f in EQUIVALENT
        for p in ("petri", "product")
    ],
)
def test_equivalent_ltl_missions_cost_the_same(omega, ltl, planner):
    """An omega-regular expression and the LTL formula of the same language get plans of the
    same cost (the product baseline's are optimal for both; the Petri-net planner finds the
    same plans).  A lasso's cost, prefix to an accepting state plus one period, depends on
    where the automaton accepts: ``.* ; (Y1 ; !Y1)^w``, the same language again, gets a
    prefix one crossing longer from the product (docs/ltl.md)."""
    pytest.importorskip("spot")
    from petriplan.pipeline.temporal import plan_temporal
    from petriplan.scenario import load_scenario

    scenario = load_scenario(SEED)
    a = plan_temporal(scenario, omega_regex=omega, planner=planner)
    b = plan_temporal(scenario, ltl=ltl, planner=planner)
    assert a.plan.has_plan and b.plan.has_plan and a.verdict.ok and b.verdict.ok
    assert a.plan.status == b.plan.status and a.plan.is_lasso == b.plan.is_lasso
    cost_a, cost_b = (r.plan.stats.metrics.distance for r in (a, b))
    assert cost_a == pytest.approx(cost_b, rel=1e-9)
    cycles = [getattr(r.plan.stats, "cycle", None) for r in (a, b)]
    if a.plan.is_lasso:
        assert cycles[0].distance == pytest.approx(cycles[1].distance, rel=1e-9)


def test_one_mission_at_a_time(seed_scenario):
    from petriplan.errors import InputError
    from petriplan.pipeline.temporal import plan_temporal

    with pytest.raises(InputError, match="exactly one of"):
        plan_temporal(seed_scenario, regex="Y1", omega_regex="Y1^w")
