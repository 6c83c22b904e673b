"""The command line under fuzzing (issue 10): random and mutated scenario documents, missions
and options through :func:`petriplan.cli.main` in-process.  Every case must end with exit 0, 2,
3 or 4, print no traceback and no "internal error", leave no temporary file and no JSON that
does not parse, and end within its time bound (a ``setitimer`` watchdog in the main thread; see
``tests/fuzz_strategies.py``).  The failures the fuzzer found are kept below as plain tests.
``bench/fuzz.py`` runs the same properties on thousands of cases."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.fuzz_strategies import EXAMPLES, Case, run_case

SMALL = """\
workspace: [0, 0, 10, 10]
regions:
  A: [[2, 2], [4, 2], [4, 4], [2, 4]]
robots:
  - [1, 1]
"""


def check(case: Case, folder: Path, bound_s: float = 60.0):
    outcome = run_case(case, folder, bound_s)
    assert outcome.ok, (outcome.problems, outcome.stderr[-2000:])
    return outcome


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
