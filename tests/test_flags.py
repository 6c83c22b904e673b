"""The library names options, the command line names flags (cli/flags.py)."""

from __future__ import annotations

from petriplan.cli.flags import FLAGS, error_text, flag_document, flag_wording
from petriplan.errors import InputError, ScenarioError


def test_backquoted_options_become_flags():
    assert flag_wording("raise `time_limit` or fix `k`") == "raise --time-limit or fix --k"
    assert flag_wording("`k_max` and `lam`") == "--k-max and --lambda"
    # a backquoted name that is not an option loses its backquotes only
    assert flag_wording("the field `regions.Y1`") == "the field regions.Y1"
    assert flag_wording("no options here: k = 3") == "no options here: k = 3"


def test_an_option_field_is_shown_as_its_flag():
    assert error_text(InputError("unknown mode 'x'", field="collisions")) == (
        "field '--collisions': unknown mode 'x'"
    )
    # a formula's source that is an option is shown as the flag (the column is kept)
    from petriplan.errors import SpecError

    err = SpecError("unknown region 'Q'", text="Q", column=1, source="spec")
    assert error_text(err).startswith("--spec") and "column 1" in error_text(err)
    # any other source is a file, whatever its name
    assert error_text(InputError("empty", source="seed")) == "seed: empty"
    # a field inside a file stays the file's field
    err = ScenarioError("not a number", source="s.yaml", field="spec", line=3)
    assert error_text(err) == "s.yaml:3: field 'spec': not a number"
    # ... but the file an option names keeps that option as its field, shown as the flag
    err = InputError("file not found", source="m.hoa", field="buchi")
    assert error_text(err) == "m.hoa: field '--buchi': file not found"


def test_a_missing_hoa_file_names_the_flag(tmp_path, capsys):
    from pathlib import Path

    from petriplan.cli import main

    seed = Path(__file__).resolve().parent.parent / "examples" / "seed.yaml"
    missing = tmp_path / "missing.hoa"
    assert main(["plan", str(seed), "--buchi", str(missing)]) == 2
    err = capsys.readouterr().err
    assert f"{missing}: field '--buchi': file not found" in err, err


def test_flags_are_flags_of_the_parser():
    from petriplan.cli import build_parser

    parser = build_parser()
    known = set()
    for action in parser._subparsers._group_actions:  # the subcommands
        for sub in action.choices.values():
            for a in sub._actions:
                known.update(a.option_strings)
    missing = sorted(f for f in FLAGS.values() if f not in known)
    assert not missing, missing


def test_plan_files_written_by_the_command_line_name_flags(tmp_path, capsys):
    import json
    from pathlib import Path

    from petriplan.cli import main

    seed = Path(__file__).resolve().parent.parent / "examples" / "seed.yaml"
    out = tmp_path / "k1.json"
    assert main(["plan", str(seed), "--k", "1", "--out", str(out), "-q"]) == 3
    message = json.loads(out.read_text())["message"]
    # the library says "`k`"; the file the user asked the command line for says the flag
    assert "within k = 1 steps" in message and "--k" in message and "`" not in message
    assert flag_document({"message": "raise `time_limit`", "k": 1}) == {
        "message": "raise --time-limit",
        "k": 1,
    }
