"""Selectors (``Y1@r1``) and counts (``count(final(Y1@ground)) >= 2``) in Boolean missions:
parsing, printing, team semantics, canonical counts and clause forms."""

from __future__ import annotations

import itertools

import pytest

from petriplan.errors import InputError, SpecError
from petriplan.spec import (
    And,
    Const,
    Count,
    Final,
    Formula,
    Iff,
    Implies,
    Not,
    Or,
    Visit,
    atoms,
    canonical_counts,
    evaluate,
    evaluate_team,
    format_formula,
    parse,
    regions_used,
    selectors_used,
    to_clauses,
)
from petriplan.spec.boolean import COMPARISONS, KEYWORDS, MAX_COUNT, MAX_DEPTH, rename_regions
from petriplan.spec.clauses import atom_key, is_literal, simplify, to_nnf

REGIONS = ["Y1", "Y2", "Y3"]
ROBOTS = ["r0", "r1", "r2"]
TYPES = ["ground", "drone"]
#: the team every semantic test uses: two ground robots and a drone
TEAM = {"r0": "ground", "r1": "drone", "r2": "ground"}


def p(text: str) -> Formula:
    return parse(text, REGIONS, robots=ROBOTS, types=TYPES)


def observations(regions: tuple[str, ...] = ("Y1",)):
    """Every (visits, finals) of TEAM over ``regions``: each robot visits a subset and ends in
    a subset of what it visited."""
    per_robot = []
    for vis_bits in itertools.product([False, True], repeat=len(regions)):
        vis = frozenset(r for r, b in zip(regions, vis_bits, strict=True) if b)
        for fin_bits in itertools.product([False, True], repeat=len(vis)):
            fin = frozenset(r for r, b in zip(sorted(vis), fin_bits, strict=True) if b)
            per_robot.append((vis, fin))
    for combo in itertools.product(per_robot, repeat=len(TEAM)):
        visits = {r: v for r, (v, _) in zip(TEAM, combo, strict=True)}
        finals = {r: f for r, (_, f) in zip(TEAM, combo, strict=True)}
        yield visits, finals


# --------------------------------------------------------------------------------------------
# nodes


def test_atoms_with_selectors_are_structural():
    assert Visit("Y1") == Visit("Y1", None) and Visit("Y1").who is None
    assert Visit("Y1", "r1") == Visit("Y1", who="r1") != Visit("Y1")
    assert hash(Final("Y1", "ground")) == hash(Final("Y1", "ground"))
    assert Final("Y1", "r1") != Visit("Y1", "r1")
    c = Count(Final("Y1", "ground"), ">=", 2)
    assert c == Count(Final("Y1", "ground"), ">=", 2) and hash(c) == hash(Count(c.atom, ">=", 2))
    assert len({c, Count(c.atom, ">=", 3), Count(c.atom, ">", 2)}) == 3


@pytest.mark.parametrize(
    "atom, op, n, needle",
    [
        (Count(Visit("Y1"), ">=", 1), ">=", 1, "a Visit or a Final"),
        (Visit("Y1"), "=>", 1, "unknown comparison"),
        (Visit("Y1"), ">=", -1, "non-negative integer"),
        (Visit("Y1"), ">=", True, "non-negative integer"),
        (Visit("Y1"), ">=", 1.0, "non-negative integer"),
    ],
)
def test_count_refuses_bad_parts(atom, op, n, needle):
    with pytest.raises(SpecError, match=needle):
        Count(atom, op, n)


# --------------------------------------------------------------------------------------------
# parsing

Y1, Y2 = Visit("Y1"), Visit("Y2")


@pytest.mark.parametrize(
    "text, tree",
    [
        ("Y1@r1", Visit("Y1", "r1")),
        ("Y1 @ r1", Visit("Y1", "r1")),
        ("Y1@ground", Visit("Y1", "ground")),
        ("final(Y1@r1)", Final("Y1", "r1")),
        ("final( Y1 @drone )", Final("Y1", "drone")),
        ("!Y1@r1", Not(Visit("Y1", "r1"))),
        ("Y1@r0 & Y2", And((Visit("Y1", "r0"), Y2))),
        ("count(Y1) >= 2", Count(Y1, ">=", 2)),
        ("count(Y1)>=2", Count(Y1, ">=", 2)),
        ("!count(Y1) >= 2", Not(Count(Y1, ">=", 2))),
        ("count(final(Y1@ground)) == 0", Count(Final("Y1", "ground"), "==", 0)),
        ("count(Y2@r1) != 1", Count(Visit("Y2", "r1"), "!=", 1)),
        ("count(Y1) > 1 & Y2", And((Count(Y1, ">", 1), Y2))),
        ("count(Y1) < 3 -> Y2@r0", Implies(Count(Y1, "<", 3), Visit("Y2", "r0"))),
        ("count(Y1) <= 007", Count(Y1, "<=", 7)),
        ("count(Y1) <= 1 <-> final(Y2)", Iff(Count(Y1, "<=", 1), Final("Y2"))),
        ("count(Y1) >= 1000000", Count(Y1, ">=", MAX_COUNT)),
        ("count(Y1) >= " + "0" * 5000 + "5", Count(Y1, ">=", 5)),
        ("count(Y1)>=2|!count(Y2)<1", Or((Count(Y1, ">=", 2), Not(Count(Y2, "<", 1))))),
        ("!(count(Y1) >= 2 & Y2)", Not(And((Count(Y1, ">=", 2), Y2)))),
    ],
)
def test_selectors_and_counts_parse(text, tree):
    assert p(text) == tree


def test_every_comparison_parses():
    for op in COMPARISONS:
        assert p(f"count(final(Y3)) {op} 4") == Count(Final("Y3"), op, 4)


ROUND_TRIPS = [
    "Y1@r1",
    "final(Y1@ground)",
    "!Y1@r1 & final(Y2@r0)",
    "count(Y1) >= 2",
    "!count(Y1) >= 2",
    "count(final(Y1@ground)) == 0 | Y2",
    "(count(Y1) < 3 | Y2) & count(Y3@drone) != 1",
    "count(Y1) > 0 -> count(final(Y2)) <= 1 -> Y3",
    "(count(Y1) > 0 -> Y1) <-> count(Y2@r2) >= 1000000",
    "!(count(Y1@r0) >= 1 <-> final(Y3@drone))",
    "Y1 & !final(Y2) | Y3",
    "true | count(Y1) == 3",
]


@pytest.mark.parametrize("text", ROUND_TRIPS)
def test_format_round_trip(text):
    f = p(text)
    assert p(format_formula(f)) == f
    assert p(str(f)) == f


def test_format_writes_the_input_syntax():
    assert format_formula(Visit("Y1", "r1")) == "Y1@r1"
    assert format_formula(Final("Y1", "ground")) == "final(Y1@ground)"
    assert format_formula(Not(Count(Final("Y1"), "<=", 2))) == "!count(final(Y1)) <= 2"
    assert format_formula(Count(Visit("Y1", "r1"), "!=", 0)) == "count(Y1@r1) != 0"
    assert format_formula(Not(And((Count(Y1, ">", 1), Y2)))) == "!(count(Y1) > 1 & Y2)"


def test_count_is_a_keyword():
    assert "count" in KEYWORDS
    with pytest.raises(SpecError, match="keyword"):
        parse("final(count)", ["count"])


ERRORS = [
    ("Y1@x", 4, "unknown robot or type 'x' (robots: r0, r1, r2; types: ground, drone)"),
    ("final(Y1@zz)", 10, "unknown robot or type 'zz'"),
    ("count(final(Y2@zz)) >= 1", 16, "unknown robot or type 'zz'"),
    ("Y1@final", 4, "keyword, not a robot or type name"),
    ("Y1@", 4, "a robot or type name after '@'"),
    ("Y1@(r1)", 4, "a robot or type name after '@'"),
    ("@r1", 1, "a selector '@NAME' follows a region name"),
    ("Y1 & Y2 @ r1 @ r2", 14, "a selector '@NAME' follows a region name"),
    ("final(Y1)@r1", 10, "a selector goes inside final(...)"),
    ("count(Y1)@r1 >= 1", 10, "a selector goes inside count(...)"),
    ("count(Y1)", 10, "expected a comparison (>= <= == != > <) after count(...)"),
    ("count(Y1) & Y2", 11, "expected a comparison"),
    ("count(Y1) >=", 13, "a non-negative integer after '>='"),
    ("count(Y1) >= Y2", 14, "a non-negative integer after '>='"),
    ("count(Y1) >= -1", 14, "a count compares with a non-negative integer"),
    ("count(Y1) > = 2", 13, "without spaces"),
    ("count(Y1) >= 1000001", 14, "too large (at most 1000000)"),
    ("Y2 | count(Y1) >= " + "9" * 5000, 19, "too large"),
    ("count(count(Y1) >= 1) >= 1", 7, "not another count"),
    ("count(Y1 & Y2) >= 1", 10, "exactly one region or final(...)"),
    ("count(Y1, Y2) >= 1", 9, "unexpected character ','"),
    ("count() >= 1", 7, "a region name or final(...) inside count(...)"),
    ("count Y1 >= 1", 7, "'(' after 'count'"),
    ("count(Z9) >= 1", 7, "unknown region 'Z9'"),
    ("count(final(Z9)) >= 1", 13, "unknown region 'Z9'"),
    ("Y1 >= 2", 4, "a comparison '>=' can only follow count(...)"),
    ("Y1 & >= 2", 6, "can only follow count(...)"),
    ("Y1 < Y2", 4, "did you mean '<->'?"),
    ("Y1 <=> Y2", 4, "did you mean '<->'?"),
    ("Y1 != Y2", 4, "can only follow count(...)"),
    ("count(Y1) >= 2 3", 16, "expected an operator"),
    ("2 & Y1", 1, "expected a region, 'final(...)', 'count(...)'"),
    ("count(Y1) >= 2.5", 15, "unexpected character '.'"),
]


@pytest.mark.parametrize("text, column, needle", ERRORS)
def test_errors_name_the_column(text, column, needle):
    with pytest.raises(SpecError) as info:
        p(text)
    err = info.value
    assert err.column == column, str(err)
    assert needle in str(err)
    assert f"(column {column})" in str(err)


def test_a_name_both_robot_and_type_is_ambiguous():
    with pytest.raises(SpecError) as info:
        parse("Y2 | final(Y1@scout)", REGIONS, robots=["r0", "scout"], types=["scout"])
    assert info.value.column == 15
    assert "'scout' names both a robot and a type" in str(info.value)
    # the same name is fine where it is not used
    assert parse("Y1@r0", REGIONS, robots=["r0", "scout"], types=["scout"]) == Visit("Y1", "r0")


def test_without_robots_or_types_every_selector_is_unknown():
    with pytest.raises(SpecError) as info:
        parse("Y1@r0", REGIONS)
    assert info.value.column == 4
    assert "(robots: none; types: none)" in str(info.value)
    # old missions still parse without them, counts without selectors too
    assert parse("count(Y1) >= 2 & !Y2", REGIONS) == And((Count(Y1, ">=", 2), Not(Y2)))


def test_source_and_field_reach_the_message():
    with pytest.raises(SpecError) as info:
        parse("Y1@x", REGIONS, robots=ROBOTS, source="mission.yaml", field="spec")
    assert info.value.source == "mission.yaml" and info.value.field == "spec"


def test_robots_given_as_one_string_are_refused():
    with pytest.raises(InputError, match="`robots`"):
        parse("Y1", REGIONS, robots="r0")


def test_depth_limits_hold_with_counts():
    f = p(" & ".join(["count(Y1@r0) >= 1"] * 10_000))
    assert isinstance(f, And) and len(f.args) == 10_000
    with pytest.raises(SpecError, match="nests more than"):
        p("!" * (MAX_DEPTH + 5) + "count(Y1) >= 2")
    with pytest.raises(SpecError, match="nests more than"):
        p("(" * (MAX_DEPTH + 5) + "count(Y1) >= 2" + ")" * (MAX_DEPTH + 5))
    deep = p("!" * (MAX_DEPTH - 1) + "count(final(Y1@ground)) >= 2")
    assert p(format_formula(deep)) == deep
    assert canonical_counts(deep) == deep


# --------------------------------------------------------------------------------------------
# inspecting and rewriting


def test_atoms_regions_and_selectors():
    f = p("Y1@r1 & !count(final(Y2@ground)) >= 2 | count(Y3) == 1 | final(Y1)")
    assert atoms(f) == {
        Visit("Y1", "r1"),
        Count(Final("Y2", "ground"), ">=", 2),
        Count(Visit("Y3"), "==", 1),
        Final("Y1"),
    }
    assert regions_used(f) == {"Y1", "Y2", "Y3"}
    assert selectors_used(f) == {"r1", "ground"}
    assert selectors_used(p("Y1 & count(Y2) >= 2")) == frozenset()


def test_rename_regions_keeps_selectors_and_counts():
    f = p("Y1@r1 & count(final(Y2@ground)) < 2 | Y3")
    g = rename_regions(f, {"Y1": "A", "Y2": "B"})
    assert g == Or(
        (
            And((Visit("A", "r1"), Count(Final("B", "ground"), "<", 2))),
            Visit("Y3"),
        )
    )


def test_evaluate_refuses_selectors_and_counts():
    for text in ["Y1@r1", "!final(Y1@ground)", "Y2 | count(Y1) >= 2"]:
        with pytest.raises(InputError, match="evaluate_team"):
            evaluate(p(text), {"Y1"}, {"Y1"})
    assert evaluate(p("Y1 & !final(Y2)"), {"Y1"}, set())


def test_evaluate_team_semantics():
    visits = {"r0": {"Y1", "Y2"}, "r1": {"Y1"}, "r2": {"Y3"}}
    finals = {"r0": {"Y2"}, "r1": {"Y1"}, "r2": {"Y3"}}

    def ev(text: str) -> bool:
        return evaluate_team(p(text), visits, finals, TEAM)

    assert ev("Y1@r1") and not ev("Y2@r1") and ev("Y1@drone") and not ev("Y3@drone")
    assert ev("final(Y2@ground)") and not ev("final(Y1@ground)") and ev("final(Y1@r1)")
    assert ev("count(Y1) == 2") and ev("count(Y1@ground) == 1") and ev("count(Y1@r2) == 0")
    assert ev("count(final(Y2)) < 2") and not ev("count(final(Y3@ground)) >= 2")
    assert ev("count(Y1) != 3") and ev("count(Y1) > 1") and ev("count(Y1) <= 2")
    # a robot missing from visits / finals did nothing; one missing from types has no type
    assert not evaluate_team(p("Y1"), {}, {}, TEAM)
    assert evaluate_team(p("count(Y1) >= 1 & !Y1@ground"), {"r9": {"Y1"}}, {}, TEAM)
    assert evaluate_team(p("Y1@r2"), {"r2": ["Y1"]}, {}, {})


@pytest.mark.parametrize("text", ["Y1 & !final(Y2)", "final(Y1) <-> Y3", "!(Y1 | Y2) -> Y3"])
def test_evaluate_team_agrees_with_evaluate_without_selectors(text):
    f = p(text)
    for visits, finals in observations(tuple(REGIONS)):
        union_v = set().union(*visits.values())
        union_f = set().union(*finals.values())
        assert evaluate_team(f, visits, finals, TEAM) == evaluate(f, union_v, union_f)


def only_at_least_counts(f: Formula) -> bool:
    return all(a.op == ">=" and a.n >= 2 for a in atoms(f) if isinstance(a, Count))


COUNTED = [Visit("Y1"), Final("Y1"), Visit("Y1", "ground"), Final("Y1", "r1")]


@pytest.mark.parametrize("op", COMPARISONS)
@pytest.mark.parametrize("counted", COUNTED, ids=format_formula)
def test_canonical_counts_truth_tables(op, counted):
    """For every bound up to beyond the team size and every observation of the team, the
    canonical count holds exactly when the count does, negated too."""
    obs = list(observations())
    for n in range(5):
        c = Count(counted, op, n)
        g = canonical_counts(c)
        assert only_at_least_counts(g), (c, g)
        assert canonical_counts(g) == g
        for visits, finals in obs:
            want = evaluate_team(c, visits, finals, TEAM)
            assert evaluate_team(g, visits, finals, TEAM) == want, (c, g, visits, finals)
            assert evaluate_team(canonical_counts(Not(c)), visits, finals, TEAM) != want


def test_canonical_counts_shapes():
    c = Visit("Y1", "ground")
    assert canonical_counts(Count(c, ">=", 0)) == Const(True)
    assert canonical_counts(Count(c, ">=", 1)) == c
    assert canonical_counts(Count(c, ">", 0)) == c
    assert canonical_counts(Count(c, ">", 1)) == Count(c, ">=", 2)
    assert canonical_counts(Count(c, "<", 0)) == Const(False)
    assert canonical_counts(Count(c, "<", 3)) == Not(Count(c, ">=", 3))
    assert canonical_counts(Count(c, "<=", 2)) == Not(Count(c, ">=", 3))
    assert canonical_counts(Count(c, "==", 0)) == Not(c)
    assert canonical_counts(Count(c, "==", 2)) == And((Count(c, ">=", 2), Not(Count(c, ">=", 3))))
    assert canonical_counts(Count(c, "!=", 0)) == c
    assert canonical_counts(Count(c, "!=", 2)) == Or((Not(Count(c, ">=", 2)), Count(c, ">=", 3)))
    assert canonical_counts(Count(c, ">", MAX_COUNT)) == Count(c, ">=", MAX_COUNT + 1)


OLD_FORMULAS = [
    "A & B",
    "A | !B",
    "!Y2 & Y1 & !final(Y1)",
    "!(A | final(B)) -> C",
    "(A <-> final(B)) | (C & !A)",
    "((A -> B) <-> (C -> final(D))) & (A | C)",
    "true",
    "false | A",
]


@pytest.mark.parametrize("text", OLD_FORMULAS)
def test_old_formulas_are_unchanged(text):
    f = parse(text)
    assert canonical_counts(f) == f
    assert rename_regions(f, {}) == f
    assert selectors_used(f) == frozenset()
    assert format_formula(f) == format_formula(parse(format_formula(f)))


# --------------------------------------------------------------------------------------------
# clause forms


def test_counts_are_literals():
    c = Count(Visit("Y1"), ">=", 2)
    assert is_literal(c) and is_literal(Not(c)) and is_literal(Visit("Y1", "r1"))
    assert simplify(c) == c and simplify(Not(Not(c))) == c
    assert to_nnf(Not(c)) == Not(c) and to_nnf(c, negate=True) == Not(c)
    assert to_nnf(And((c, Not(Or((Y1, c)))))) == And((c, Not(Y1), Not(c)))


def test_atom_order_is_region_selector_kind_bound():
    f = p(
        "count(final(Y1)) >= 2 & count(Y1) >= 3 & count(Y1) >= 2 & final(Y1@r1) & Y1@r1"
        " & final(Y1) & Y1 & Y2"
    )
    assert to_clauses(f).atoms == (
        Visit("Y1"),
        Final("Y1"),
        Count(Visit("Y1"), ">=", 2),
        Count(Visit("Y1"), ">=", 3),
        Count(Final("Y1"), ">=", 2),
        Visit("Y1", "r1"),
        Final("Y1", "r1"),
        Visit("Y2"),
    )
    # old formulas keep their order: by region, visits before finals
    assert to_clauses(parse("final(B) & final(A) & B & A")).atoms == (
        Visit("A"),
        Final("A"),
        Visit("B"),
        Final("B"),
    )
    assert atom_key(Visit("Y1")) < atom_key(Visit("Y1", "drone")) < atom_key(Visit("Y2"))


def test_clause_form_atoms_are_canonical_counts():
    cf = to_clauses(p("count(Y1) == 2 & count(final(Y2@ground)) > 0 & count(Y3) < 1"))
    assert set(cf.atoms) == {
        Count(Visit("Y1"), ">=", 2),
        Count(Visit("Y1"), ">=", 3),
        Final("Y2", "ground"),
        Visit("Y3"),
    }
    assert cf.is_cnf and len(cf.clauses) == 4
    assert to_clauses(p("count(Y1) >= 0")).clauses == ()
    assert to_clauses(p("count(Y1@r0) < 0")).trivially_false


def holds(f: Formula, value: dict[Formula, bool]) -> bool:
    """``f`` with each atom's truth taken from ``value`` (atoms as free variables)."""
    if isinstance(f, Const):
        return f.value
    if isinstance(f, Visit | Final | Count):
        return value[f]
    if isinstance(f, Not):
        return not holds(f.arg, value)
    if isinstance(f, And):
        return all(holds(a, value) for a in f.args)
    if isinstance(f, Or):
        return any(holds(a, value) for a in f.args)
    if isinstance(f, Implies):
        return not holds(f.left, value) or holds(f.right, value)
    assert isinstance(f, Iff)
    return holds(f.left, value) == holds(f.right, value)


def satisfiable(cf, base: dict[int, bool]) -> bool:
    return any(
        cf.satisfied_by({**base, **{len(cf.atoms) + 1 + j: b for j, b in enumerate(aux)}})
        for aux in itertools.product([False, True], repeat=cf.n_aux)
    )


COUNT_FORMULAS = [
    "count(Y1) >= 2",
    "count(Y1) == 2 | Y2@r1",
    "!(count(final(Y1@ground)) >= 2 & Y1@drone)",
    "count(Y1) != 1 <-> final(Y1@r0)",
    "(count(Y1) < 2 -> final(Y1)) & (count(final(Y1)) > 1 | !Y1@r2)",
    "(count(Y1@ground) <= 1 <-> count(Y1) >= 3) | (Y1@r0 & !final(Y1@r0))",
    "count(Y1) == 0 & count(final(Y1)) != 0",
    "count(Y1) > 5 | count(Y1@r1) == 1",
]


@pytest.mark.parametrize("text", COUNT_FORMULAS)
def test_clause_form_with_counts_per_assignment(text):
    """Atoms as free variables: the canonical formula holds iff the clauses are satisfiable."""
    f = p(text)
    g = canonical_counts(f)
    cf = to_clauses(f)
    assert set(cf.atoms) <= atoms(g) and only_at_least_counts(g)
    atom_list = sorted(atoms(g), key=atom_key)
    for bits in itertools.product([False, True], repeat=len(atom_list)):
        val: dict[Formula, bool] = dict(zip(atom_list, bits, strict=True))
        base = {i + 1: val[a] for i, a in enumerate(cf.atoms)}
        assert satisfiable(cf, base) == holds(g, val), (text, val)


@pytest.mark.parametrize("text", COUNT_FORMULAS)
def test_clause_form_with_counts_per_team_observation(text):
    """Atoms decided by what the team did: the clauses are satisfiable iff the formula holds,
    and every auxiliary set to its sub-formula's truth completes them."""
    f = p(text)
    cf = to_clauses(f)
    for visits, finals in observations():
        truth = evaluate_team(f, visits, finals, TEAM)
        base = {i + 1: evaluate_team(a, visits, finals, TEAM) for i, a in enumerate(cf.atoms)}
        assert satisfiable(cf, base) == truth, (text, visits, finals)
        if truth and cf.n_aux:
            aux = {
                len(cf.atoms) + 1 + j: evaluate_team(h, visits, finals, TEAM)
                for j, h in enumerate(cf.aux_formulas)
            }
            assert cf.satisfied_by({**base, **aux})
