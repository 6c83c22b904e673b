"""Hostile input to the readers (issue 10): every row ends with exit 2 and a message that names
the file (and the line or column), never a hang, a traceback or a raw numpy warning."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
import warnings

import pytest

from petriplan.cli import main
from petriplan.errors import InputError, ScenarioError, SpecError
from petriplan.files.documents import (
    MAX_ALIAS_NODES,
    MAX_ALIASES,
    MAX_DEPTH,
    MAX_DOCUMENT_BYTES,
    load_document,
    read_document,
)
from tests.conftest import EXAMPLES, ROOT

SEED = str(EXAMPLES / "seed.yaml")

# 9 anchors, each a list of 9 aliases of the one before: 9**9 (387 million) strings once
# expanded, in about 400 bytes
ALIAS_BOMB = 'a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]\n' + "".join(
    f"{n}: &{n} [{', '.join([f'*{p}'] * 9)}]\n" for p, n in zip("abcdefgh", "bcdefghi", strict=True)
)

SMALL = """\
workspace: [0, 0, 10, 10]
robots:
  - [1, 1]
regions:
  A: [[2, 2], [4, 2], [4, 4], [2, 4]]
  B: [[6, 6], [8, 6], [8, 8], [6, 8]]
"""


def run(capsys, *argv) -> tuple[int, str]:
    """``main(argv)`` in-process: (exit code, stderr); no traceback and no raw numpy or shapely
    warning may reach the user."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    raw = [w for w in caught if issubclass(w.category, RuntimeWarning)]
    assert not raw, [str(w.message) for w in raw]
    return rc, err


def write(tmp_path, name: str, text: str):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


# --------------------------------------------------------------------------------------------
# YAML aliases


def test_alias_bomb_is_small_and_exits_2_quickly(tmp_path):
    assert len(ALIAS_BOMB) < 700
    p = write(tmp_path, "bomb.yaml", ALIAS_BOMB + "workspace: [0, 0, 1, 1]\nrobots: [[0.5, 0.5]]\n")
    # a subprocess with a timeout: the old reader hangs (625 MB after 20 s); a regression
    # fails here instead of hanging the test run
    proc = subprocess.run(
        [sys.executable, "-m", "petriplan", "plan", str(p), "--spec", "true"],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=ROOT,
    )
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    assert "bomb.yaml:" in proc.stderr and "aliases stand for more than" in proc.stderr


def test_alias_bomb_library_level():
    with pytest.raises(InputError, match="aliases stand for more than") as err:
        load_document(ALIAS_BOMB, "bomb.yaml", kind="yaml")
    assert err.value.source == "bomb.yaml" and err.value.line is not None


def test_alias_count_and_recursion_are_bounded():
    many = "p: &p 1\nq: [" + ", ".join(["*p"] * (MAX_ALIASES + 1)) + "]\n"
    with pytest.raises(InputError, match=f"more than {MAX_ALIASES} aliases"):
        load_document(many, "many.yaml", kind="yaml")
    with pytest.raises(InputError, match="inside its own anchor"):
        load_document("a: &a [1, *a]\n", "rec.yaml", kind="yaml")
    wide = "p: &p [" + ", ".join(["1"] * 1000) + "]\nq: [" + ", ".join(["*p"] * 101) + "]\n"
    assert MAX_ALIAS_NODES < 101 * 1001
    with pytest.raises(InputError, match="aliases stand for more than"):
        load_document(wide, "wide.yaml", kind="yaml")


def test_ordinary_anchors_still_work(tmp_path, capsys):
    text = textwrap.dedent(
        """\
        workspace: [0, 0, 10, 10]
        square: &sq [[2, 2], [4, 2], [4, 4], [2, 4]]
        regions:
          A: *sq
          B: [[6, 6], [8, 6], [8, 8], [6, 8]]
        start: &s [1, 1]
        robots: [*s, [9, 9]]
        """
    )
    data, lines = load_document(text, "anchors.yaml", kind="yaml")
    assert data["regions"]["A"] == [[2, 2], [4, 2], [4, 4], [2, 4]]
    assert data["robots"] == [[1, 1], [9, 9]]
    assert lines.get("regions.B") == 5
    merged, _ = load_document("b: &b {x: 1, y: 2}\nc: {<<: *b, x: 3}\n", "m.yaml", kind="yaml")
    assert merged["c"] == {"x": 3, "y": 2}  # a merge key is not a duplicate
    p = write(
        tmp_path,
        "ok.yaml",
        "workspace: [0, 0, 10, 10]\nregions:\n  A: &sq [[2, 2], [4, 2], [4, 4], [2, 4]]\n"
        "  B: [[6, 6], [8, 6], [8, 8], [6, 8]]\nrobots: [&s [1, 1], *s]\n",
    )
    rc, err = run(capsys, "plan", p, "--spec", "A & B", "-q")
    assert rc == 0, err


# --------------------------------------------------------------------------------------------
# duplicate keys


def test_duplicate_yaml_key_names_both_lines(tmp_path, capsys):
    text = SMALL.replace("  B: [[6, 6]", "  A: [[6, 6]")
    p = write(tmp_path, "dup.yaml", text)
    rc, err = run(capsys, "plan", p, "--spec", "A")
    assert rc == 2
    assert "dup.yaml:6" in err and "field 'regions.A'" in err
    assert "duplicate key 'A' (lines 5 and 6)" in err


def test_duplicate_top_level_key(tmp_path, capsys):
    p = write(tmp_path, "dup2.yaml", SMALL + "robots:\n  - [9, 9]\n")
    rc, err = run(capsys, "plan", p, "--spec", "A")
    assert rc == 2 and "duplicate key 'robots' (lines 2 and 7)" in err


def test_duplicate_json_key_names_both_lines(tmp_path, capsys):
    text = '{"workspace": [0, 0, 10, 10],\n "robots": [[1, 1]],\n "regions": {\n'
    text += '  "A": [[2, 2], [4, 2], [4, 4]],\n  "A": [[6, 6], [8, 6], [8, 8]]}}\n'
    p = write(tmp_path, "dup.json", text)
    rc, err = run(capsys, "plan", p, "--spec", "A")
    assert rc == 2
    assert "dup.json:5" in err and "duplicate key 'A' (lines 4 and 5)" in err
    assert "field 'regions.A'" in err


def test_duplicate_key_in_a_plan_file(tmp_path, capsys):
    p = write(tmp_path, "plan.json", '{"format": "x", "status": "optimal", "status": "limit"}')
    rc, err = run(capsys, "verify", SEED, p)
    assert rc == 2 and "plan.json:1" in err and "duplicate key 'status'" in err


def test_duplicate_key_in_movingai_clauses(tmp_path):
    from petriplan.io.movingai import read_clauses

    p = write(tmp_path, "c.json", '[[[1, 1]], {"a": 1, "a": 2}]')
    with pytest.raises(InputError, match="duplicate key 'a'"):
        read_clauses(str(p))


# --------------------------------------------------------------------------------------------
# depth, size, literals


@pytest.mark.parametrize("levels", [MAX_DEPTH + 1, 100_000])
@pytest.mark.parametrize("kind", ["yaml", "json"])
def test_nesting_depth_is_bounded(tmp_path, capsys, kind, levels):
    deep = "[" * levels + "]" * levels
    text = (
        f'{{"workspace": [0, 0, 1, 1], "robots": {deep}}}'
        if kind == "json"
        else f"workspace: [0, 0, 1, 1]\nrobots: {deep}\n"
    )
    p = write(tmp_path, f"deep.{kind}", text)
    rc, err = run(capsys, "plan", p, "--spec", "true")
    assert rc == 2
    assert f"deep.{kind}:" in err and f"deeper than {MAX_DEPTH} levels" in err


def test_depth_at_the_bound_is_read():
    ok = "[" * (MAX_DEPTH - 1) + "]" * (MAX_DEPTH - 1)
    assert load_document(f'{{"a": {ok}}}', "ok.json", kind="json")[0]["a"] is not None
    assert load_document(f"a: {ok}\n", "ok.yaml", kind="yaml")[0]["a"] is not None


def test_deep_alias_counts_its_depth():
    deep = "[" * 60 + "1" + "]" * 60
    with pytest.raises(InputError, match="deeper than"):
        load_document(f"a: &a {deep}\nb: {'[' * 50}*a{']' * 50}\n", "d.yaml", kind="yaml")


def test_document_size_is_checked_before_reading(tmp_path, capsys):
    p = tmp_path / "huge.yaml"
    with open(p, "wb") as fh:  # sparse: nothing is written but the last byte
        fh.seek(MAX_DOCUMENT_BYTES)
        fh.write(b"\n")
    rc, err = run(capsys, "plan", p)
    assert rc == 2 and "huge.yaml" in err and "at most 50 MiB" in err
    with pytest.raises(InputError, match="at most 50 MiB"):
        load_document(" " * (MAX_DOCUMENT_BYTES + 1), "<big>", kind="json")


@pytest.mark.parametrize("literal", ["NaN", "Infinity", "-Infinity"])
def test_json_nan_and_infinity_refused(tmp_path, capsys, literal):
    p = write(
        tmp_path, "nan.json", f'{{"workspace": [0, 0, 10, 10],\n "robots": [[1, {literal}]]}}'
    )
    rc, err = run(capsys, "plan", p, "--spec", "true")
    assert rc == 2 and f"nan.json:2: '{literal}' is not a JSON number" in err


def test_json_nan_in_a_plan_file(tmp_path, capsys):
    p = write(tmp_path, "plan.json", '{"format": "x", "robots": [{"path": [[NaN, 0]]}]}')
    rc, err = run(capsys, "verify", SEED, p)
    assert rc == 2 and "'NaN' is not a JSON number" in err


@pytest.mark.parametrize("kind", ["yaml", "json"])
def test_integers_beyond_python_limit_refused(tmp_path, capsys, kind):
    big = "1" * 5000
    text = (
        f'{{"workspace": [0, 0, {big}, 10], "robots": [[1, 1]]}}'
        if kind == "json"
        else f"workspace: [0, 0, {big}, 10]\nrobots: [[1, 1]]\n"
    )
    p = write(tmp_path, f"int.{kind}", text)
    rc, err = run(capsys, "plan", p, "--spec", "true")
    assert rc == 2 and "more than 4,300 digits" in err


# --------------------------------------------------------------------------------------------
# coordinates


@pytest.mark.parametrize(
    "name, text, field",
    [
        ("big.json", '{"workspace": [0, 0, 1e308, 1e308], "robots": [[1, 1]]}', "workspace[2]"),
        ("big.yaml", "workspace: [0, 0, 10, 10]\nrobots: [[1.0e+308, 1]]\n", "robots[0][0]"),
        ("neg.yaml", "workspace: [-1.0e+300, 0, 10, 10]\nrobots: [[1, 1]]\n", "workspace[0]"),
        (
            "int.json",
            '{"workspace": [0, 0, 10, 10], "robots": [[1, 1]], "robot_radius": 1' + "0" * 400 + "}",
            "robot_radius",
        ),
        (
            "box.yaml",
            "workspace: [0, 0, 10, 10]\nrobots: [[1, 1]]\nobstacles:\n"
            "  - {box: [2, 2, 3, 2.0e+300]}\n",
            "obstacles[0].box[3]",
        ),
        (
            "cell.yaml",
            "workspace: [0, 0, 10, 10]\nrobots: [[1, 1]]\n"
            "decomposition: {method: grid, cell_size: 1.0e+200}\n",
            "decomposition.cell_size",
        ),
        (
            "lab.yaml",
            "workspace: [0, 0, 0, 4, 2.5, 2.8]\nrobots: [[0.3, 2.2, 1.0e+300]]\n",
            "robots[0][2]",
        ),
    ],
)
def test_coordinates_beyond_the_bound_exit_2(tmp_path, capsys, name, text, field):
    p = write(tmp_path, name, text)
    rc, err = run(capsys, "plan", p, "--spec", "true")
    assert rc == 2
    assert f"field '{field}'" in err and "coordinate bound" in err and "1e9" in err


def test_coordinates_at_the_bound_are_accepted():
    from petriplan.scenario import MAX_COORDINATE, scenario_from_dict

    s = scenario_from_dict(
        {"workspace": [-MAX_COORDINATE, 0, MAX_COORDINATE, 10], "robots": [[1, 1]]}
    )
    assert s.workspace.bounds == (-MAX_COORDINATE, 0, MAX_COORDINATE, 10)
    with pytest.raises(ScenarioError, match="coordinate bound"):
        scenario_from_dict({"workspace": [0, 0, 2 * MAX_COORDINATE, 10], "robots": [[1, 1]]})


def test_huge_radius_and_route_points(capsys):
    rc, err = run(capsys, "plan", SEED, "--radius", "1e308", "-q")
    assert rc == 2 and "leaves no free space" in err
    rc, err = run(capsys, "route", SEED, "--from", "1e308", "1e308", "--to", "17", "8", "-q")
    assert rc == 2 and "--from" in err
    rc, err = run(capsys, "route", SEED, "--from", "1", "1", "--to", "1e300", "8", "-q")
    assert rc == 2 and "--to" in err


# --------------------------------------------------------------------------------------------
# formulas


@pytest.mark.timeout(120)
@pytest.mark.parametrize(
    "spec, column",
    [
        ("(" * 5000 + "Y1" + ")" * 5000, MAX_DEPTH + 1),
        ("!" * 5000 + "Y1", MAX_DEPTH),
        (" -> ".join(["Y1"] * 5000), None),
        (" <-> ".join(["Y1"] * 5000), None),
        ("(Y1 & (Y3 | " * 60 + "Y4" + "))" * 60, None),
    ],
)
def test_deep_boolean_spec_exits_2_with_a_column(capsys, spec, column):
    rc, err = run(capsys, "plan", SEED, "--spec", spec)
    assert rc == 2 and "nests more than 100 levels deep" in err and "--spec" in err
    if column is not None:
        assert f"(column {column})" in err
    with pytest.raises(SpecError) as exc:
        from petriplan.spec.boolean import parse

        parse(spec, ["Y1", "Y3", "Y4"])
    assert exc.value.column is not None


@pytest.mark.timeout(120)
def test_long_flat_boolean_spec_is_planned(capsys):
    rc, err = run(capsys, "plan", SEED, "--spec", " & ".join(["Y1"] * 100_000), "-q")
    assert rc == 0, err
    rc, err = run(capsys, "plan", SEED, "--spec", "!" * 99 + "Y2", "-q")  # odd: Y2 never visited
    assert rc == 0, err


def test_boolean_tree_at_the_bound_survives_every_pass():
    from petriplan.spec.boolean import evaluate, format_formula, parse

    f = parse("(Y1 & (Y3 | " * 33 + "Y4" + "))" * 33, ["Y1", "Y3", "Y4"])
    assert parse(format_formula(f), ["Y1", "Y3", "Y4"]) == f
    assert evaluate(f, ["Y1", "Y4"], []) and hash(f) == hash(f)


@pytest.mark.timeout(120)
@pytest.mark.parametrize(
    "regex, needle",
    [
        ("(" * 5000 + "Y1" + ")" * 5000, "brackets deep"),
        ("[" + "(" * 5000 + "Y1" + ")" * 5000 + "]", "brackets deep"),
        ("!" * 5000 + "Y1", "levels deep"),
        ("Y1" + "*" * 5000, "levels deep"),
        ("[" + " -> ".join(["Y1"] * 5000) + "]", "levels deep"),
        ("[" + " <-> ".join(["Y1", "Y3"] * 20) + "]", "parts once expanded"),
        (" ; ".join(["Y1"] * 100_000), "automaton states"),
    ],
)
def test_hostile_regex_exits_2(capsys, regex, needle):
    rc, err = run(capsys, "plan", SEED, "--regex", regex)
    assert rc == 2 and needle in err


def _hoa(label: str, aliases: str = "") -> str:
    return (
        'HOA: v1\nStates: 1\nStart: 0\nAP: 2 "Y1" "Y3"\n'
        + aliases
        + "acc-name: Buchi\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0 {0}\n"
        + f"[{label}] 0\n--END--\n"
    )


@pytest.mark.timeout(120)
@pytest.mark.parametrize(
    "hoa, needle",
    [
        (_hoa("(" * 5000 + "0" + ")" * 5000), "nests more than 100 levels deep"),
        (_hoa("!" * 5000 + "0"), "nests more than 100 levels deep"),
        (
            _hoa(
                "@a40",
                "Alias: @a0 0 | 1\n"
                + "".join(f"Alias: @a{i} @a{i - 1} & @a{i - 1}\n" for i in range(1, 41)),
            ),
            "parts once its aliases are expanded",
        ),
    ],
)
def test_hostile_hoa_labels_exit_2(tmp_path, capsys, hoa, needle):
    p = write(tmp_path, "m.hoa", hoa)
    rc, err = run(capsys, "plan", SEED, "--buchi", p)
    assert rc == 2 and "m.hoa:" in err and needle in err


@pytest.mark.timeout(120)
@pytest.mark.parametrize(
    "ltl, needle, column",
    [
        ("(" * 5000 + "Y1" + ")" * 5000, "brackets deep", MAX_DEPTH + 1),
        ("X " * 5000 + "Y1", "levels deep", 2 * MAX_DEPTH + 1),
        ("Y1 U (Y3 U " * 60 + "Y4" + ")" * 60, "levels deep", None),
        ("(Y1 & X(Y3 | X " * 40 + "Y4" + "))" * 40, "levels deep", None),
    ],
)
def test_deep_ltl_exits_2_with_a_column(capsys, ltl, needle, column):
    pytest.importorskip("spot")
    rc, err = run(capsys, "plan", SEED, "--ltl", ltl)
    assert rc == 2 and needle in err and "(column " in err
    if column is not None:
        assert f"(column {column})" in err


@pytest.mark.timeout(120)
def test_long_flat_ltl_is_read():
    pytest.importorskip("spot")
    from petriplan.spec.ltl import parse_ltl

    f = parse_ltl(" & ".join(["F Y1", "F Y3"] * 5000), ["Y1", "Y3"])
    assert f.propositions == ("Y1", "Y3") and f.cosafe
    assert parse_ltl("X " * (MAX_DEPTH - 1) + "Y1", ["Y1"]).propositions == ("Y1",)


# --------------------------------------------------------------------------------------------
# region names that are LTL operators

OPS = """\
workspace: [0, 0, 10, 10]
robots:
  - [1, 1]
regions:
  G: [[2, 2], [4, 2], [4, 4], [2, 4]]
  Goal: [[6, 6], [8, 6], [8, 8], [6, 8]]
  A: [[6, 1], [8, 1], [8, 3], [6, 3]]
"""


def test_operator_region_names_syntax_error_says_quote(tmp_path, capsys):
    pytest.importorskip("spot")
    p = write(tmp_path, "ops.yaml", OPS)
    rc, err = run(capsys, "plan", p, "--ltl", "F G & F A")
    assert rc == 2 and "LTL syntax error" in err
    assert 'Spot reads the region name G as LTL operators: write it in double quotes, "G"' in err


def test_operator_region_names_unknown_region_says_quote(tmp_path, capsys):
    pytest.importorskip("spot")
    p = write(tmp_path, "ops.yaml", OPS)
    rc, err = run(capsys, "plan", p, "--ltl", "F Goal")
    assert rc == 2 and "unknown region 'oal'" in err
    assert 'write it in double quotes, "Goal"' in err


def test_quoted_operator_region_names_are_planned(tmp_path, capsys):
    pytest.importorskip("spot")
    from petriplan.spec.ltl import format_ltl, parse_ltl

    f = parse_ltl('F "G" & F "Goal" & G !A', ["G", "Goal", "A"])
    assert set(f.propositions) == {"G", "Goal", "A"}
    assert set(parse_ltl(format_ltl(f.tree), ["G", "Goal", "A"]).propositions) == {
        "G",
        "Goal",
        "A",
    }
    p = write(tmp_path, "ops.yaml", OPS)
    rc, err = run(capsys, "plan", p, "--ltl", 'F "G" & F "Goal"', "-q")
    assert rc == 0, err


def test_needs_quotes_agrees_with_spot():
    spot = pytest.importorskip("spot")
    import itertools
    import string

    from petriplan.spec.ltl import needs_quotes

    def spot_reads_as_region(name: str) -> bool:
        parsed = spot.parse_infix_psl(name)
        if parsed.format_errors(spot.ostringstream()):
            return False
        return parsed.f.kind() == spot.op_ap and parsed.f.ap_name() == name

    letters = string.ascii_letters + "_"
    names = ["".join(t) for n in (1, 2) for t in itertools.product(letters, repeat=n)]
    names += ["Goal", "Field", "Xray", "G1", "X_1", "F9x", "TRUE", "FALSE", "True", "xor", "Y1"]
    wrong = [n for n in names if needs_quotes(n) == spot_reads_as_region(n)]
    assert wrong == []


def test_document_errors_use_the_callers_class(tmp_path):
    p = write(tmp_path, "d.json", '{"a": 1, "a": 2}')
    with pytest.raises(ScenarioError):
        read_document(p, error=ScenarioError)
    data, lines = read_document(write(tmp_path, "ok.json", json.dumps({"a": [1, 2]})))
    assert data == {"a": [1, 2]} and lines.lines == {}
