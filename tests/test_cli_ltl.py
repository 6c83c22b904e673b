"""``petriplan plan --ltl/--regex/--buchi`` and ``petriplan verify`` of temporal plan files, end
to end through the command line (real Spot where installed, real HiGHS)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from petriplan.cli import main
from petriplan.io.plan_json import read_plan

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SEED = str(EXAMPLES / "seed.yaml")


def _plan(tmp_path, *args):
    out = tmp_path / "plan.json"
    code = main(["plan", SEED, *args, "--out", str(out), "-q"])
    return code, out


@pytest.mark.parametrize("planner", ["petri", "product"])
def test_ltl_plan_written_timed_and_verified_again(tmp_path, capsys, planner):
    pytest.importorskip("spot")
    code, out = _plan(tmp_path, "--ltl", "F (Y1 & F Y3) & G !Y2", "--planner", planner)
    assert code == 0
    raw = json.loads(out.read_text())
    assert raw["temporal"]["kind"] == "ltl" and raw["temporal"]["planner"] == planner
    assert raw["temporal"]["cosafe"] is False  # G !Y2 makes it an obligation
    word = raw["temporal"]["word"]
    i1 = next(i for i, x in enumerate(word) if "Y1" in x)
    assert any("Y3" in x for x in word[i1:])
    assert not any("Y2" in x for x in word)
    ends = set()
    for r in raw["robots"]:
        timed = np.asarray(r["timed"])
        assert timed.shape[1] == 3 and np.all(np.diff(timed[:, 0]) >= 0)
        assert np.allclose(timed[0, 1:], r["start"])
        assert np.allclose(timed[-1, 1:], r["path"][-1])
        ends.add(round(float(timed[-1, 0]), 9))
    assert len(ends) == 1  # one clock: every robot's last row is at the team's final time
    # a robot whose run never leaves its cell stays at its start (no detour to the centroid)
    still = [r for r in raw["robots"] if len(set(r["cells"])) == 1]
    for r in still:
        assert np.allclose(np.asarray(r["timed"])[:, 1:], r["start"])
    if planner == "petri":
        assert still  # one robot does the whole mission
    doc = read_plan(str(out))
    assert all(rob.timed is not None for rob in doc.robots)
    capsys.readouterr()
    assert main(["verify", SEED, str(out)]) == 0
    assert "meets the mission" in capsys.readouterr().out
    # a tampered file: robot 1 never reaches Y3 any more (its trajectory cut after its start)
    for r in raw["robots"]:
        r["timed"] = [r["timed"][0], [r["timed"][-1][0], *r["timed"][0][1:]]]
    out.write_text(json.dumps(raw))
    assert main(["verify", SEED, str(out), "-q"]) == 3


def test_planners_agree_on_the_command_line(tmp_path):
    """Exit codes 0/3 of both planners agree on satisfiable and unsatisfiable missions."""
    pytest.importorskip("spot")
    for formula, expected in [("F Y4 & G !Y1", 0), ("F Y2 & G !Y2", 3), ("G F Y3 & G F Y5", 0)]:
        for planner in ("petri", "product"):
            code, _ = _plan(tmp_path, "--ltl", formula, "--planner", planner)
            assert code == expected, (formula, planner)


def test_regex_and_buchi_need_no_spot(tmp_path, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "spot", None)
    code, out = _plan(tmp_path, "--regex", ".* ; Y1 ; [!Y2]* ; Y3")
    assert code == 0 and json.loads(out.read_text())["temporal"]["kind"] == "regex"
    assert main(["verify", SEED, str(out), "-q"]) == 0
    hoa = tmp_path / "reach.hoa"
    hoa.write_text(
        'HOA: v1\nStates: 2\nStart: 0\nAP: 1 "Y4"\nAcceptance: 1 Inf(0)\n--BODY--\n'
        "State: 0\n[!0] 0\n[0] 1\nState: 1 {0}\n[t] 1\n--END--\n"
    )
    code, out = _plan(tmp_path, "--buchi", str(hoa), "--collisions", "hard")
    assert code == 0
    raw = json.loads(out.read_text())
    assert any("Y4" in x for x in raw["temporal"]["word"])


def test_bad_temporal_command_lines_are_input_errors(tmp_path, capsys):
    cases = [
        (["--regex", "Y1 ; (", "--planner", "product"], "--regex"),
        (["--regex", ".* ; Nowhere"], "Nowhere"),
        (["--buchi", str(tmp_path / "missing.hoa")], "file not found"),
        (["--regex", ".* ; Y1", "--stages", "2"], "--stages"),
        (["--regex", ".* ; Y1", "--smooth", "l1"], "--smooth"),
        (["--regex", ".* ; Y1", "--planner", "product", "--k", "3"], "Petri-net planner"),
        (["--planner", "product"], "temporal missions"),
        (["--regex", ""], "empty"),
        (["--buchi", ""], "path of a HOA file"),
    ]
    for args, fragment in cases:
        code, out = _plan(tmp_path, *args)
        err = capsys.readouterr().err
        assert code == 2, args
        assert fragment in err and "Traceback" not in err, (args, err)
        assert not out.exists()
    # argparse: --spec and --regex exclude each other
    assert main(["plan", SEED, "--spec", "Y1", "--regex", "Y1"]) == 2
    assert "not allowed with argument --spec" in capsys.readouterr().err


def test_boolean_plans_carry_timed_trajectories(tmp_path):
    code, out = _plan(tmp_path, "--speed", "0.5")
    assert code == 0
    raw = json.loads(out.read_text())
    assert raw["timing"] == {"law": "synchronised", "speed": 0.5}
    finals = []
    for r in raw["robots"]:
        timed = np.asarray(r["timed"])
        path = np.asarray(r["path"])
        assert np.allclose(timed[0, 1:], path[0]) and np.allclose(timed[-1, 1:], path[-1])
        # each leg at most at the given speed, and the rows pass through every path point
        dt = np.diff(timed[:, 0])
        dx = np.linalg.norm(np.diff(timed[:, 1:], axis=0), axis=1)
        assert np.all(dx <= 0.5 * dt + 1e-9)
        for p in path:
            assert np.min(np.linalg.norm(timed[:, 1:] - p, axis=1)) < 1e-9
        finals.append(timed[-1, 0])
    assert np.ptp(finals) < 1e-9
    bad = json.loads(out.read_text())
    bad["robots"][0]["timed"][1][0] = -1.0
    out.write_text(json.dumps(bad))
    assert main(["verify", SEED, str(out), "-q"]) == 2
