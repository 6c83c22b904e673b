"""The command line under fuzzing (issue 10): random and mutated scenario documents, missions
and options through :func:`petriplan.cli.main` in-process.  Every case must end with exit 0, 2,
3 or 4, print no traceback and no "internal error", leave no temporary file and no JSON that
does not parse, and end within its time bound (a ``setitimer`` watchdog in the main thread; see
``tests/fuzz_strategies.py``).  The failures the fuzzer found are kept below as plain tests.
``bench/fuzz.py`` runs the same properties on thousands of cases."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, event, given, settings

from tests.fuzz_strategies import EXAMPLES, Case, cases, run_case

SMALL = """\
workspace: [0, 0, 10, 10]
regions:
  A: [[2, 2], [4, 2], [4, 4], [2, 4]]
robots:
  - [1, 1]
"""


#: the watchdog's bound for one case (a hang guard: cases take well under a few seconds)
BOUND_S = 30.0

FUZZ = settings(
    deadline=None,
    derandomize=True,  # the same cases on every run: CI is deterministic
    database=None,  # no .hypothesis folder in the repository
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)


def check(case: Case, folder: Path, bound_s: float = BOUND_S):
    outcome = run_case(case, folder, bound_s)
    assert outcome.ok, (outcome.problems, case.describe(), outcome.stderr[-2000:])
    return outcome


# --------------------------------------------------------------------------------------------
# the properties, on a few dozen deterministic cases (bench/fuzz.py runs thousands)


@settings(FUZZ, max_examples=70)
@given(case=cases(commands=("plan",)))
def test_fuzz_plan(case):
    with tempfile.TemporaryDirectory() as folder:
        event(f"exit {check(case, Path(folder)).code} ({case.kind.split('+')[0]})")


@settings(FUZZ, max_examples=30)
@given(case=cases(commands=("route",)))
def test_fuzz_route(case):
    with tempfile.TemporaryDirectory() as folder:
        event(f"exit {check(case, Path(folder)).code} ({case.kind.split('+')[0]})")


@settings(FUZZ, max_examples=30)
@given(case=cases(commands=("verify",)))
def test_fuzz_verify(case):
    with tempfile.TemporaryDirectory() as folder:
        event(f"exit {check(case, Path(folder)).code} ({case.kind.split('+')[0]})")


def test_the_watchdog_stops_a_long_case(tmp_path):
    # the time bound is a property too: a case that runs past it is reported, not waited for
    # (the MILP of 10 robots on a fine grid runs far longer than 1 s without --time-limit)
    doc = (EXAMPLES / "rmtool_grid.yaml").read_text(encoding="utf-8")
    case = Case("plan", "clean", "yaml", doc, ("--decomposition", "grid", "--cell-size", "0.25"))
    outcome = run_case(case, tmp_path, bound_s=1.0)
    assert outcome.problems and "over the time bound" in outcome.problems[0]
    assert outcome.seconds < 20


# --------------------------------------------------------------------------------------------
# regressions: each failed before its fix


def test_yaml_control_character_is_bad_input(tmp_path):
    # PyYAML's reader refuses control characters when the loader is built, before the parse:
    # a ReaderError escaped as "internal error (ReaderError)"
    case = Case("plan", "none/binary", "yaml", SMALL.replace("[1, 1]", "[1, 1]\x00"), ("-q",))
    out = check(case, tmp_path)
    assert out.code == 2
    assert "scenario.yaml:5" in out.stderr and "U+0000" in out.stderr


def test_next_reads_only_the_missions_regions(tmp_path):
    # the planners' word has the mission's regions only; the verifier read every region, so a
    # robot crossing Y2 on its way added a letter and 'X Y3' was "fails temporal verification"
    # (exit 1) although the plan meets it
    pytest.importorskip("spot")
    seed = (EXAMPLES / "seed.yaml").read_text(encoding="utf-8")
    for planner in ("petri", "product"):
        args = ("--ltl", "X Y3", "--planner", planner, "--out", "@OUT/plan.json", "-q")
        out = check(Case("plan", "clean", "yaml", seed, args), tmp_path / planner)
        assert out.code == 0
        plan = json.loads((tmp_path / planner / "out" / "plan.json").read_text())
        # the word shows Y2; the mission's word does not, and X Y3 holds on it
        assert ["Y2"] in plan["temporal"]["word"]
        again = check(
            Case("verify", "clean", "yaml", seed, (str(tmp_path / planner / "out" / "plan.json"),)),
            tmp_path / f"v{planner}",
        )
        assert again.code == 0


@pytest.mark.parametrize(
    ("robot", "decomposition"),
    [("[0, 2]", "triangular"), ("[0.5, 2]", "rectangular"), ("[0.5, 2]", "grid")],
)
def test_start_on_a_region_boundary_is_refused(tmp_path, robot, decomposition):
    # a start on B's boundary (on the wall, or B's inner edge) was put in a cell of B by the
    # planner and seen outside B by the verifier (interiors): exit 1 "fails verification" for
    # 'B', and a false "infeasible" (exit 3) for '!B & final(A)'
    doc = (
        "workspace: [0, 0, 4, 4]\n"
        "regions:\n  B: {box: [0, 0, 0.5, 4]}\n  A: {box: [3, 3, 4, 4]}\n"
        f"robots:\n  - {robot}\n"
    )
    for i, spec in enumerate(("B", "!B & final(A)")):
        args = ("--spec", spec, "--decomposition", decomposition, "-q")
        out = check(Case("plan", "clean", "yaml", doc, args), tmp_path / str(i))
        assert out.code == 2
        assert "robots[0]" in out.stderr and "boundary of region B" in out.stderr


def test_start_on_a_region_face_is_refused_in_3d(tmp_path):
    doc = (
        "workspace: [0, 0, 0, 2, 2, 2]\n"
        "regions:\n  B: {box: [0.2, 0.2, 0.2, 0.5, 1.8, 1.8]}\n"
        "robots:\n  - [0.5, 1, 1]\n  - [1.5, 1, 1]\n"
    )
    args = ("--spec", "B", "--decomposition", "rectangular", "-q")
    out = check(Case("plan", "clean", "yaml", doc, args), tmp_path)
    assert out.code == 2
    assert "robots[0]" in out.stderr and "boundary of region B" in out.stderr
    # just inside and just outside are fine
    for x in ("0.49", "0.51"):
        moved = doc.replace("[0.5, 1, 1]", f"[{x}, 1, 1]")
        ok = check(Case("plan", "clean", "yaml", moved, args), tmp_path / x)
        assert ok.code == 0


def test_pure_pursuit_at_the_end_of_the_path(tmp_path):
    # the tracker's progress reached the path's end (the closest-point search started at its
    # total length): the search indexed one segment past the last, IndexError (exit 1)
    doc = (EXAMPLES / "ltl_rmtool_exemplu2.yaml").read_text(encoding="utf-8")
    args = ("--from", "9.273", "8.280", "--to", "16.560", "9.505", "--decomposition", "grid")
    args += ("--cell-size", "0.5", "--robot", "unicycle", "--out", "-", "-q")
    out = check(Case("route", "clean", "yaml", doc, args), tmp_path)
    assert out.code == 0
    assert json.loads(out.stdout)["robots"]
