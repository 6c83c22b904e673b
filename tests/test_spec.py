"""Boolean specification parser, printer, semantics and clause form."""

from __future__ import annotations

import itertools

import pytest

from petriplan.errors import SpecError
from petriplan.spec import (
    And,
    Const,
    Final,
    Iff,
    Implies,
    Not,
    Or,
    Visit,
    atoms,
    evaluate,
    format_formula,
    parse,
    to_clauses,
)

A, B, C, D = Visit("A"), Visit("B"), Visit("C"), Visit("D")


@pytest.mark.parametrize(
    "text, tree",
    [
        ("A", A),
        ("final(A)", Final("A")),
        ("!A & B", And((Not(A), B))),
        ("!(A & B)", Not(And((A, B)))),
        ("A | B & C", Or((A, And((B, C))))),
        ("A & B | C", Or((And((A, B)), C))),
        ("A | B -> C", Implies(Or((A, B)), C)),
        ("A -> B -> C", Implies(A, Implies(B, C))),  # right-associative
        ("A <-> B <-> C", Iff(Iff(A, B), C)),  # left-associative
        ("A -> B <-> C", Iff(Implies(A, B), C)),  # -> binds tighter than <->
        ("A <-> B -> C", Iff(A, Implies(B, C))),
        ("!!A", Not(Not(A))),
        ("(A)", A),
        ("true & !false", And((Const(True), Not(Const(False))))),
        ("  A&B  ", And((A, B))),
        ("final(A) | !final(B)", Or((Final("A"), Not(Final("B"))))),
    ],
)
def test_precedence_and_associativity(text, tree):
    assert parse(text) == tree


@pytest.mark.parametrize(
    "text",
    [
        "A & B | C",
        "A -> B -> C",
        "(A -> B) -> C",
        "A <-> (B <-> C)",
        "!(A | B) & final(C)",
        "!!A",
        "A | (B & C | D)",
        "(A <-> B) -> C",
        "A & (B -> C)",
        "true | false",
    ],
)
def test_format_round_trip(text):
    f = parse(text)
    assert parse(format_formula(f)) == f


@pytest.mark.parametrize(
    "text, column, needle",
    [
        ("", 1, "empty formula"),
        ("A &", 4, "operand is missing"),
        ("A & & B", 5, "expected a region"),
        ("(A | B", 7, "to close the '('"),
        ("A | B)", 6, "unbalanced ')'"),
        ("A ~ B", 3, "use '!'"),
        ("A B", 3, "expected an operator"),
        ("final A", 7, "'(' after 'final'"),
        ("final(A", 8, "exactly one region"),
        ("final(A & B)", 9, "exactly one region"),
        ("final()", 7, "region name"),
        ("A = B", 3, "'->' or '<->'"),
        ("A - B", 3, "did you mean '->'"),
        ("Z & A", 1, "unknown region 'Z'"),
        ("A & final(Q)", 11, "unknown region 'Q'"),
        ("true & final(true)", 14, "keyword"),
        ("A $", 3, "unexpected character"),
    ],
)
def test_syntax_errors_name_the_column(text, column, needle):
    with pytest.raises(SpecError) as info:
        parse(text, regions=["A", "B", "C"])
    err = info.value
    assert err.column == column
    assert needle in str(err)
    assert f"(column {column})" in str(err)


def test_non_string_spec_is_rejected():
    with pytest.raises(SpecError, match="must be a string"):
        parse(42)  # type: ignore[arg-type]


def test_evaluate_semantics():
    f = parse("!Y2 & Y1 & !final(Y1) & final(Y3)")
    assert evaluate(f, {"Y1", "Y3"}, {"Y3"})
    assert not evaluate(f, {"Y1", "Y2", "Y3"}, {"Y3"})  # visited a forbidden region
    assert not evaluate(f, {"Y1", "Y3"}, {"Y1", "Y3"})  # stopped in Y1
    assert not evaluate(f, {"Y3"}, {"Y3"})  # never visited Y1
    assert evaluate(parse("A -> B"), set(), set())
    assert not evaluate(parse("A -> B"), {"A"}, set())
    assert evaluate(parse("A <-> final(A)"), {"A"}, {"A"})
    assert not evaluate(parse("A <-> final(A)"), {"A"}, set())


def test_atoms():
    assert atoms(parse("A & !final(B) | (C <-> A)")) == {A, Final("B"), C}


FORMULAS = [
    "A & B",
    "A | !B",
    "!Y2 & Y1 & !final(Y1)",
    "(A & B) | (C & final(D))",
    "!(A | final(B)) -> C",
    "A <-> B",
    "(A <-> final(B)) | (C & !A)",
    "!(A <-> (B | C))",
    "((A -> B) <-> (C -> final(D))) & (A | C)",
    "(A | B) & (C | (D & !A))",
    "A & !A",
    "true",
    "false | A",
    "A <-> !A",
]


@pytest.mark.parametrize("text", FORMULAS)
def test_clause_form_is_equisatisfiable_per_assignment(text):
    """For every assignment of the atoms: the formula holds iff some assignment of the
    auxiliary variables satisfies every clause (the Tseitin property)."""
    f = parse(text)
    cf = to_clauses(f)
    atom_list = sorted(atoms(f), key=str)
    for bits in itertools.product([False, True], repeat=len(atom_list)):
        val = dict(zip(atom_list, bits, strict=True))
        visited = {a.region for a, v in val.items() if v and isinstance(a, Visit)}
        final = {a.region for a, v in val.items() if v and isinstance(a, Final)}
        truth = evaluate(f, visited, final)
        base = {i + 1: val[a] for i, a in enumerate(cf.atoms)}
        exists = any(
            cf.satisfied_by({**base, **{len(cf.atoms) + 1 + j: b for j, b in enumerate(aux)}})
            for aux in itertools.product([False, True], repeat=cf.n_aux)
        )
        assert exists == truth, (text, val)
        if truth and cf.n_aux:
            # the documented completion: every auxiliary = truth of its sub-formula
            aux = {
                len(cf.atoms) + 1 + j: evaluate(g, visited, final)
                for j, g in enumerate(cf.aux_formulas)
            }
            assert cf.satisfied_by({**base, **aux})


def test_cnf_needs_no_auxiliaries_and_gives_one_clause_each():
    cf = to_clauses(parse("!Y2 & Y1 & !final(Y1) & final(Y3) & (Y4 | !final(Y5))"))
    assert cf.is_cnf and cf.n_aux == 0
    assert len(cf.clauses) == 5


def test_non_cnf_grows_linearly():
    """A chain of equivalences would blow up as CNF; the encoding stays linear."""
    n = 12
    text = " <-> ".join(f"X{i}" for i in range(n))
    cf = to_clauses(parse(text))
    assert cf.n_aux <= n
    assert len(cf.clauses) <= 4 * n + 1


def test_contradiction_and_tautology():
    assert to_clauses(parse("A & false")).trivially_false
    assert to_clauses(parse("true | A")).clauses == ()
