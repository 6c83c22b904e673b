"""The command line: end to end on the shipped examples, exit codes, error messages."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from petriplan.cli import main

ROOT = Path(__file__).resolve().parent.parent
SEED = str(ROOT / "examples" / "seed.yaml")
GRID = str(ROOT / "examples" / "rmtool_grid.yaml")

GOOD = """\
name: t
workspace: [0, 0, 10, 10]
obstacles:
  - [[4, 4], [6, 4], [6, 6], [4, 6]]
regions:
  Y1: [[1, 7], [3, 7], [3, 9], [1, 9]]
  Y2: [[7, 1], [9, 1], [9, 3], [7, 3]]
robots:
  - [0.5, 0.5]
spec: "Y1 & final(Y2)"
"""


def run_cli(args, capsys):
    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def test_plan_and_verify_seed_example(tmp_path, capsys):
    out_json, out_png = tmp_path / "plan.json", tmp_path / "plan.png"
    code, out, err = run_cli(["plan", SEED, "--out", out_json, "--plot", out_png], capsys)
    assert code == 0, err
    doc = json.loads(out_json.read_text())
    assert doc["format"] == "petriplan-plan/1" and doc["status"] == "optimal"
    assert doc["verified"] is True
    assert len(doc["robots"]) == 3
    for r in doc["robots"]:
        assert len(r["cells"]) == doc["stats"]["k"] + 1
        assert r["path"][0] == r["start"]
    for key in (
        "places",
        "transitions",
        "k",
        "variables",
        "integer_variables",
        "binary_variables",
        "equalities",
        "inequalities",
        "solve_seconds",
        "objective",
        "congestion",
    ):
        assert key in doc["stats"]
    assert out_png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "verified" in out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json", "plan.png"]  # no temp files
    code, out, err = run_cli(["verify", SEED, out_json], capsys)
    assert code == 0 and "meets the mission" in out


def test_plan_grid_example(tmp_path, capsys):
    out_json = tmp_path / "grid.json"
    code, out, err = run_cli(
        ["plan", GRID, "--out", out_json, "--plot", tmp_path / "g.svg"], capsys
    )
    assert code == 0, err
    doc = json.loads(out_json.read_text())
    assert doc["stats"]["places"] == 200 and doc["stats"]["transitions"] == 740
    assert run_cli(["verify", GRID, out_json], capsys)[0] == 0


def test_fixed_k_and_spec_override(tmp_path, capsys):
    out_json = tmp_path / "p.json"
    code, _, err = run_cli(
        ["plan", SEED, "--k", "10", "--spec", "final(Y5) & !Y2", "--out", out_json], capsys
    )
    assert code == 0, err
    doc = json.loads(out_json.read_text())
    assert doc["spec"] == "final(Y5) & !Y2" and doc["stats"]["k"] == 10
    assert run_cli(["verify", SEED, out_json], capsys)[0] == 0
    # the same plan judged against the scenario's own mission fails
    code, out, _ = run_cli(
        [
            "verify",
            SEED,
            out_json,
            "--spec",
            "!Y2 & Y1 & !final(Y1) & final(Y3) & final(Y4) & final(Y5)",
        ],
        capsys,
    )
    assert code == 3 and "does not meet" in out


def test_json_on_stdout_is_clean():
    """The plan JSON on stdout, the summary on stderr, and no solver banner (a real process)."""
    proc = subprocess.run(
        [sys.executable, "-m", "petriplan", "plan", SEED, "--out", "-"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(proc.stdout)
    assert doc["status"] == "optimal"
    assert "verified" in proc.stderr and "HiGHS" not in proc.stdout


@pytest.mark.parametrize(
    "spec",
    ["Y1 & !Y1", "final(Y1) & final(Y2) & final(Y3) & final(Y4)", "false", "final(Y2) & !Y2"],
)
def test_unsatisfiable_mission_exits_3(tmp_path, capsys, spec):
    out_json = tmp_path / "p.json"
    code, out, err = run_cli(["plan", SEED, "--spec", spec, "--out", out_json], capsys)
    assert code == 3
    assert "infeasible" in out
    doc = json.loads(out_json.read_text())
    assert doc["status"] == "infeasible" and doc["robots"] == []


def test_fixed_k_too_small_exits_3(capsys):
    code, out, _ = run_cli(["plan", SEED, "--k", "1"], capsys)
    assert code == 3 and "k = 1" in out


def write(tmp_path, text, name="s.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


BAD_SCENARIOS = [
    # (file text or None for a missing file, expected words in the message)
    (None, "file not found"),
    ("workspace: [0, 0, 10, 10\nrobots: []\n", "malformed YAML"),
    (GOOD + "speed: 3\n", "unknown key 'speed'"),
    (GOOD.replace("workspace: [0, 0, 10, 10]", "workspace: [0, 0, ten, 10]"), "expected a number"),
    (
        GOOD.replace("[[4, 4], [6, 4], [6, 6], [4, 6]]", "[[4, 4], [6, 6], [6, 4], [4, 6]]"),
        "not simple",
    ),
    (GOOD.replace("[[4, 4], [6, 4], [6, 6], [4, 6]]", "[[4, 4], [5, 5], [6, 6]]"), "degenerate"),
    (
        GOOD.replace(
            "Y1: [[1, 7], [3, 7], [3, 9], [1, 9]]", "Y1: [[1, 7], [13, 7], [13, 9], [1, 9]]"
        ),
        "region is not inside the workspace",
    ),
    (
        GOOD.replace("[[4, 4], [6, 4], [6, 6], [4, 6]]", "[[4, 4], [16, 4], [16, 6], [4, 6]]"),
        "obstacle is not inside the workspace",
    ),
    (GOOD.replace("- [0.5, 0.5]", "- [5, 5]"), "inside an obstacle"),
    (GOOD.replace("- [0.5, 0.5]", "- [11, 5]"), "outside the workspace"),
    (GOOD.replace("robots:\n  - [0.5, 0.5]", "robots: []"), "team is empty"),
    (GOOD.replace('spec: "Y1 & final(Y2)"', 'spec: "Y1 & final(Y9)"'), "unknown region 'Y9'"),
    (GOOD.replace('spec: "Y1 & final(Y2)"', 'spec: "Y1 & | Y2"'), "column 6"),
    (GOOD.replace("workspace: [0, 0, 10, 10]\n", ""), "missing required key 'workspace'"),
    (GOOD.replace("Y1: [[1, 7]", "1Y: [[1, 7]"), "invalid region name"),
    (GOOD.replace("- [0.5, 0.5]", "- [0.5, true]"), "expected a number, found a boolean"),
    (GOOD.replace("workspace: [0, 0, 10, 10]", "workspace: [10, 0, 0, 10]"), "empty box"),
    ("- just\n- a list\n", "top level must be a mapping"),
    ("", "empty"),
    (GOOD + "decomposition: {method: hexagonal}\n", "unknown method"),
]


@pytest.mark.parametrize("text, needle", BAD_SCENARIOS)
def test_bad_scenarios_exit_2_with_a_message(tmp_path, capsys, text, needle):
    path = tmp_path / "missing.yaml" if text is None else write(tmp_path, text)
    code, out, err = run_cli(["plan", path], capsys)
    assert code == 2
    assert needle in err
    assert str(path) in err  # the message names the file
    assert "Traceback" not in err + out


def test_bad_scenario_message_names_field_and_line(tmp_path, capsys):
    text = GOOD.replace("- [0.5, 0.5]", "- [0.5, 0.5]\n  - [5, 5]")
    path = write(tmp_path, text)
    code, _, err = run_cli(["plan", path], capsys)
    assert code == 2
    assert "field 'robots[1]'" in err and f"{path}:10" in err


def test_malformed_json_scenario(tmp_path, capsys):
    path = write(tmp_path, '{"workspace": [0, 0, 1, 1], "robots": [[0.5, 0.5]],}', "s.json")
    code, _, err = run_cli(["plan", path], capsys)
    assert code == 2 and "malformed JSON" in err


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--spec", "Y1 &"], "column 5"),
        (["--spec", "Q"], "unknown region 'Q'"),
        (["--plot", "plan.gif"], "unsupported file type"),
        (["--out", "/nonexistent/folder/p.json"], "does not exist"),
        (["--k", "0"], "whole number >= 1"),
        (["--time-limit", "-1"], "positive number"),
        (["--decomposition", "hexagonal"], "invalid choice"),
    ],
)
def test_bad_options_exit_2(capsys, args, needle):
    code, out, err = run_cli(["plan", SEED, *args], capsys)
    assert code == 2
    assert needle in err and "Traceback" not in err


@pytest.mark.parametrize(
    "plan_text, needle",
    [
        ("{not json", "malformed JSON"),
        ('{"format": "other/1", "status": "optimal", "robots": []}', "expected format"),
        (
            '{"format": "petriplan-plan/1", "status": "optimal", "robots": [{"path": [[0, "a"]]}]}',
            "robots[0].path[0][1]",
        ),
        ('{"format": "petriplan-plan/1", "status": "optimal", "robots": {}}', "list of robots"),
        (
            '{"format": "petriplan-plan/1", "status": "optimal", '
            '"robots": [{"path": [[1, 1], [2, 2]], "steps": [1, 0]}]}',
            "robots[0].steps",
        ),
    ],
)
def test_verify_rejects_bad_plan_files(tmp_path, capsys, plan_text, needle):
    plan = write(tmp_path, plan_text, "p.json")
    code, out, err = run_cli(["verify", SEED, plan], capsys)
    assert code == 2 and needle in err and "Traceback" not in err


def test_verify_tampered_plan_exits_3(tmp_path, capsys):
    out_json = tmp_path / "p.json"
    assert run_cli(["plan", SEED, "--out", out_json], capsys)[0] == 0
    doc = json.loads(out_json.read_text())
    doc["robots"][0]["path"].insert(1, [6.0, 5.0])  # through the obstacle
    doc["robots"][0]["steps"].insert(1, doc["robots"][0]["steps"][1])
    out_json.write_text(json.dumps(doc))
    code, out, _ = run_cli(["verify", SEED, out_json], capsys)
    assert code == 3 and "crosses an obstacle" in out


def test_console_script_exit_codes(tmp_path):
    """A real process: exit 2 and a one-line message for bad input, never a traceback."""
    bad = write(tmp_path, GOOD.replace("- [0.5, 0.5]", "- [5, 5]"))
    proc = subprocess.run(
        [sys.executable, "-m", "petriplan", "plan", str(bad)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and "inside an obstacle" in proc.stderr


@pytest.mark.parametrize("scenario", [SEED, GRID, str(ROOT / "examples" / "lab3d.yaml")])
def test_hard_collisions_from_the_command_line(tmp_path, capsys, scenario):
    """`plan --collisions hard`: a verified plan whose synchronised runs have no vertex or
    swap conflict (judged by the independent conflict checker)."""
    import numpy as np

    from petriplan.geometry import decompose
    from petriplan.petri import team_model
    from petriplan.petri.conflicts import check_runs
    from petriplan.scenario import load_scenario

    out = tmp_path / "hard.json"
    code, text, err = run_cli(["plan", scenario, "--collisions", "hard", "--out", out], capsys)
    assert code == 0, err
    doc = json.loads(out.read_text())
    assert doc["verified"] is True and doc["stats"]["collisions"] == "hard"
    s = load_scenario(scenario)
    m = team_model(decompose(s), s.robots)
    runs = np.array([r["cells"] for r in doc["robots"]])
    verdict = check_runs(runs, n_cells=m.n_places, src=m.src, dst=m.dst, starts=m.robot_places)
    assert verdict.ok, verdict.problems
    assert "synchronisations" in text
    assert run_cli(["verify", scenario, out], capsys)[0] == 0


def test_hard_collisions_need_distinct_start_cells(tmp_path, capsys):
    path = write(tmp_path, GOOD.replace("- [0.5, 0.5]", "- [0.5, 0.5]\n  - [0.6, 0.6]"))
    code, _, err = run_cli(["plan", path, "--collisions", "hard"], capsys)
    assert code == 2 and "start in the same cell" in err
    code, _, err = run_cli(["plan", SEED, "--stages", "3"], capsys)
    assert code == 2 and "--collisions hard" in err
