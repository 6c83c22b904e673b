"""Robots' own tasks in flights (issue 12): ``petriplan fly --task`` plans the task with the
mission, judges it on the flown trajectory, writes it in the flight file, and ``petriplan
verify`` checks it again from the file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from petriplan.cli import main

pytest.importorskip("spot")

SMALL = Path(__file__).resolve().parent.parent / "examples" / "small3d.yaml"


def fly(tmp_path, *extra):
    out = tmp_path / "flight.json"
    code = main(["fly", str(SMALL), "--spec", "final(A) & final(B)", "--out", str(out), *extra])
    return code, out


def test_a_task_is_flown_written_and_verified_again(tmp_path, capsys):
    code, out = fly(tmp_path, "--task", "r0:F C", "--quiet")
    assert code == 0, capsys.readouterr().err
    doc = json.loads(out.read_text())
    drones = doc["drones"]
    assert [d["name"] for d in drones] == ["r0", "r1", "r2"]
    assert drones[0]["task"] == "F C" and "task" not in drones[1]
    assert doc["verified"] is True
    capsys.readouterr()
    assert main(["verify", str(SMALL), str(out)]) == 0
    # the same flight judged against a task it did not do: the file's task is what counts
    drones[0]["task"] = "G !C"
    tampered = tmp_path / "tampered.json"
    tampered.write_text(json.dumps(doc))
    assert main(["verify", str(SMALL), str(tampered)]) == 3
    assert "r0" in capsys.readouterr().out


def test_a_task_no_drone_can_do_is_infeasible(tmp_path, capsys):
    # the mission needs all three drones at the end, one in each region; r0's task keeps it
    # out of all three
    spec = "final(A) & final(B) & final(C)"
    code, _ = fly(tmp_path, "--spec", spec, "--task", "r0:G !C & G !A & G !B", "--quiet")
    assert code == 3


def test_a_bad_task_flag_is_an_input_error(tmp_path, capsys):
    code, _ = fly(tmp_path, "--task", "no-colon-here")
    assert code == 2
    assert "--task" in capsys.readouterr().err
