"""One reader for every input file: each way a read can fail is one line, exit code 2."""

from __future__ import annotations

import pytest

from petriplan.cli import main
from petriplan.errors import PlanFileError, ScenarioError
from petriplan.files.text import read_text


def test_read_text_names_each_failure(tmp_path):
    good = tmp_path / "a.txt"
    good.write_text("hello\n", encoding="utf-8")
    assert read_text(good) == "hello\n"
    with pytest.raises(ScenarioError, match="file not found") as err:
        read_text(tmp_path / "missing.yaml", ScenarioError)
    assert err.value.source == str(tmp_path / "missing.yaml")
    with pytest.raises(PlanFileError, match="is a folder, not a file"):
        read_text(tmp_path, PlanFileError)
    bad = tmp_path / "bad.txt"
    bad.write_bytes(b"ok\xff")
    with pytest.raises(ScenarioError, match=r"not a text file in UTF-8 \(byte 2 is not UTF-8"):
        read_text(bad, ScenarioError)
    with pytest.raises(ScenarioError, match="byte 2 is not ASCII"):
        read_text(bad, ScenarioError, encoding="ascii")


@pytest.mark.parametrize("command", ["plan", "verify"])
def test_commands_refuse_unreadable_files_in_one_line(tmp_path, capsys, command):
    bad = tmp_path / "bad.yaml"
    bad.write_bytes(b"\xff\xfe")
    args = [str(bad)] if command == "plan" else [str(bad), str(tmp_path / "plan.json")]
    assert main([command, *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not a text file in UTF-8" in err[0] and "Traceback" not in err[0]
    assert main([command, str(tmp_path)] + args[1:]) == 2
    assert "is a folder, not a file" in capsys.readouterr().err
