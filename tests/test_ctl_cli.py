"""``petriplan check`` and ``plan --ctl/--ctlstar`` end to end on examples/seed.yaml."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from petriplan.cli import main

SEED = str(Path(__file__).resolve().parent.parent / "examples" / "seed.yaml")


def test_check_holds_and_fails_and_verify(tmp_path, capsys):
    good, bad = str(tmp_path / "good.json"), str(tmp_path / "bad.json")
    assert main(["check", SEED, "--ctl", "AG EF Y1", "--out", good, "-q"]) == 0
    assert main(["check", SEED, "--ctl", "AG !Y2", "--out", bad, "-q"]) == 3
    doc = json.loads(Path(bad).read_text())
    assert doc["ctl"]["holds"] is False and doc["ctl"]["evidence"] == "counterexample"
    assert doc["ctl"]["shows"] == "EF Y2"
    assert all("timed" in r for r in doc["robots"])
    assert main(["verify", SEED, good, "-q"]) == 0
    assert main(["verify", SEED, bad, "-q"]) == 0
    # a tampered run is rejected: drop the states that reach Y2
    doc["ctl"]["run"] = {"states": [0], "loop": 0}
    Path(bad).write_text(json.dumps(doc))
    assert main(["verify", SEED, bad, "-q"]) == 3


def test_plan_ctl_equals_the_ltl_plan(tmp_path):
    a, b = str(tmp_path / "ctl.json"), str(tmp_path / "ltl.json")
    assert main(["plan", SEED, "--ctl", "E[!Y2 U Y1]", "--out", a, "-q"]) == 0
    assert main(["plan", SEED, "--ltl", "!Y2 U Y1", "--out", b, "-q"]) == 0
    da, db = json.loads(Path(a).read_text()), json.loads(Path(b).read_text())
    assert da["ctl"]["evidence"] == "witness"
    assert da["stats"]["objective"] == pytest.approx(db["stats"]["objective"])
    assert main(["verify", SEED, a, "-q"]) == 0


def test_plan_a_nested_ctlstar_witness(tmp_path):
    out = str(tmp_path / "w.json")
    assert main(["plan", SEED, "--ctlstar", "EF (Y1 & E (G !Y2))", "--out", out, "-q"]) == 0
    doc = json.loads(Path(out).read_text())
    assert doc["ctl"]["planner"] == "model-checker" and doc["ctl"]["holds"] is True
    assert main(["verify", SEED, out, "-q"]) == 0


def test_check_ctlstar_neither_ctl_nor_ltl(tmp_path):
    assert main(["check", SEED, "--ctlstar", "AG E (F G Y1)", "-q"]) == 0
    out = str(tmp_path / "w.json")
    assert main(["check", SEED, "--ctlstar", "E (G F Y1 & G !Y2)", "--out", out, "-q"]) == 0
    doc = json.loads(Path(out).read_text())
    assert doc["ctl"]["evidence"] == "witness"
    assert any("timed_cycle" in r for r in doc["robots"]) or doc["ctl"]["run"]
    assert main(["verify", SEED, out, "-q"]) == 0


def test_one_robot(tmp_path):
    assert main(["check", SEED, "--ctl", "EF Y3", "--robot", "r0", "-q"]) == 0
    assert main(["check", SEED, "--ctl", "EF Y3", "--robot", "nobody", "-q"]) == 2


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["check", SEED, "--ctl", "AG EF Y9"], "column 7"),
        (["check", SEED, "--ctl", "AG (EF Y1 & E (F G Y3))"], "column 13"),
        (["check", SEED, "--ctl", "AG EF"], "column 6"),
        (["check", SEED, "--ctlstar", "F Y1"], "column 1"),
        (["plan", SEED, "--ctl", "AG EF Y1"], "a universal formula is a property"),
    ],
)
def test_bad_input_exit_2(argv, needle, capsys):
    assert main(argv) == 2
    assert needle in capsys.readouterr().err


def test_a_cap_exits_4():
    assert main(["check", SEED, "--ctl", "AG EF Y1", "--max-states", "10", "-q"]) == 4
