"""``petriplan import-rmtool``: RMTool's .env / .rmt MAT files become scenarios that plan.

The five RMTool files are the toolbox's own examples (tests/data/rmtool, copied from the shared
data); the hand-made examples/ltl_rmtool_*.yaml and examples/rmtool_grid.yaml were transcribed
from the same files, so the import must agree with them.  Malformed files are written here
with scipy's own MAT writer (or cut from the real ones)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.io as sio

from petriplan.cli import main
from petriplan.files import read_document
from petriplan.io.rmtool import (
    UntranslatableMission,
    read_rmtool,
    translate_boolean,
    translate_ltl,
)
from petriplan.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "rmtool"
EXAMPLES = ROOT / "examples"
FILES = [
    "env_test.env",
    "grid_20reg_10rob.env",
    "exemplu1_paper.rmt",
    "exemplu2.rmt",
    "exemplu5.rmt",
]
#: each RMTool file and its hand-made transcription
HANDMADE = {
    "env_test.env": "ltl_rmtool_env_test.yaml",
    "grid_20reg_10rob.env": "rmtool_grid.yaml",
    "exemplu1_paper.rmt": "ltl_rmtool_exemplu1.yaml",
    "exemplu2.rmt": "ltl_rmtool_exemplu2.yaml",
    "exemplu5.rmt": "ltl_rmtool_exemplu5.yaml",
}


def _import(tmp_path, name, *args, out="scenario.yaml"):
    target = tmp_path / out
    code = main(["import-rmtool", str(DATA / name), "--out", str(target), *args])
    return code, target


def _doc(path):
    data, _ = read_document(path)
    return data


def _ltl_line(path):
    """The ``--ltl`` formula of a scenario's header comment (ours: shell single quotes; the
    hand-made examples: double quotes)."""
    for line in Path(path).read_text().splitlines():
        m = re.match(r"#\s+petriplan plan \S+ --ltl (['\"])(.*)\1\s*$", line)
        if m:
            return m.group(2)
    return None


def _polygon(entry):
    if isinstance(entry, dict):
        x0, y0, x1, y1 = entry["box"]
        return {(x0, y0), (x1, y0), (x1, y1), (x0, y1)}
    return {tuple(p) for p in entry}


def _same_points(a, b, tol):
    """Every point of ``a`` has one of ``b`` within ``tol`` and the other way round."""
    a, b = np.array(sorted(a), dtype=float), np.array(sorted(b), dtype=float)
    if a.shape != b.shape:
        return False
    d = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    return bool(np.all(d.min(axis=1) <= tol) and np.all(d.min(axis=0) <= tol))


# --------------------------------------------------------------------------------------------
# the shipped RMTool files


@pytest.mark.parametrize("name", FILES)
def test_every_rmtool_file_imports_as_a_valid_scenario(tmp_path, capsys, name):
    code, out = _import(tmp_path, name)
    assert code == 0
    printed = capsys.readouterr().out
    assert "regions" in printed and "robots" in printed and "mission" in printed
    env = read_rmtool(DATA / name)
    scenario = load_scenario(out)
    assert scenario.name == Path(name).stem
    assert list(scenario.region_names) == [f"y{i + 1}" for i in range(len(env.regions))]
    assert len(scenario.robots) == len(env.robots)
    assert np.allclose(np.asarray(scenario.robots), np.asarray(env.robots), atol=1e-6)


@pytest.mark.parametrize("name", FILES)
def test_import_agrees_with_the_handmade_example(tmp_path, name):
    prefix = "Y" if name == "grid_20reg_10rob.env" else "y"  # rmtool_grid.yaml calls them Y
    code, out = _import(tmp_path, name, "--prefix", prefix, "-q")
    assert code == 0
    ours, theirs = _doc(out), _doc(EXAMPLES / HANDMADE[name])
    assert ours["workspace"] == theirs["workspace"]
    assert list(ours["regions"]) == list(theirs["regions"])
    for region, entry in theirs["regions"].items():
        assert _same_points(_polygon(ours["regions"][region]), _polygon(entry), 1e-3), region
    assert np.allclose(ours["robots"], theirs["robots"], atol=1e-3)
    assert "obstacles" not in ours and "obstacles" not in theirs
    default = {"method": "triangular"}
    assert ours.get("decomposition", default) == theirs.get("decomposition", default)
    if "spec" in theirs:  # the .env files: their Boolean formula
        assert " ".join(ours["spec"].split()) == " ".join(theirs["spec"].split())
    else:  # the figures had LTL selected: no Boolean spec
        assert "spec" not in ours


@pytest.mark.parametrize("name", [n for n in FILES if n != "grid_20reg_10rob.env"])
def test_ltl_mission_is_the_handmade_one(tmp_path, name):
    spot = pytest.importorskip("spot")
    code, out = _import(tmp_path, name, "-q")
    assert code == 0
    ours, theirs = _ltl_line(out), _ltl_line(EXAMPLES / HANDMADE[name])
    assert ours is not None and theirs is not None
    assert spot.formula(ours) == spot.formula(theirs)
    assert spot.are_equivalent(spot.formula(ours), spot.formula(theirs))


@pytest.mark.parametrize("name", ["env_test.env", "grid_20reg_10rob.env"])
def test_boolean_missions_plan(tmp_path, name):
    code, out = _import(tmp_path, name, "-q")
    assert code == 0 and "spec" in _doc(out)
    assert main(["plan", str(out), "--out", str(tmp_path / "plan.json"), "-q"]) == 0
    assert (tmp_path / "plan.json").is_file()


@pytest.mark.parametrize("name", [n for n in FILES if n != "grid_20reg_10rob.env"])
def test_ltl_missions_plan_as_the_handmade_examples_do(tmp_path, name):
    """exemplu2 and exemplu5 plan (exit 0); env_test's LTL mission is infeasible (the hand-made
    example says so) and so is exemplu1's under petriplan's semantics: the imported scenario
    must give the hand-made one's exit code, with the imported formula on both."""
    pytest.importorskip("spot")
    code, out = _import(tmp_path, name, "-q")
    assert code == 0
    ltl = _ltl_line(out)
    got = main(["plan", str(out), "--ltl", ltl, "--out", str(tmp_path / "a.json"), "-q"])
    handmade = str(EXAMPLES / HANDMADE[name])
    expected = main(["plan", handmade, "--ltl", ltl, "--out", str(tmp_path / "b.json"), "-q"])
    assert got == expected
    assert got == (3 if name in ("env_test.env", "exemplu1_paper.rmt") else 0)


def test_written_ltl_command_line_is_a_shell_command(tmp_path):
    """The header's plan line runs as written (shell quoting) in a real process."""
    pytest.importorskip("spot")
    code, out = _import(tmp_path, "exemplu2.rmt", "-q")
    assert code == 0
    line = next(x for x in out.read_text().splitlines() if "petriplan plan" in x)
    command = line.lstrip("# ").replace("petriplan plan", f"{sys.executable} -m petriplan plan")
    proc = subprocess.run(f"{command} -q", shell=True, capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr


# --------------------------------------------------------------------------------------------
# options


def test_options_name_mission_prefix_and_obstacles(tmp_path, capsys):
    code, out = _import(tmp_path, "env_test.env", "--name", "lab", "--mission", "ltl", "-q")
    assert code == 0
    doc = _doc(out)
    assert doc["name"] == "lab" and "spec" not in doc and _ltl_line(out) is not None
    code, out = _import(tmp_path, "env_test.env", "--mission", "none", "-q", out="n.yaml")
    assert code == 0 and "spec" not in _doc(out) and _ltl_line(out) is None
    code, out = _import(tmp_path, "exemplu1_paper.rmt", "--mission", "boolean", "-q", out="b.yaml")
    assert code == 0 and _doc(out)["spec"] == "!y1 & final(y2)" and _ltl_line(out) is None
    # obstacles: removed from the regions, false in the formulas
    code, out = _import(
        tmp_path, "env_test.env", "--obstacle", "y1", "--obstacle", "y5", "-q", out="o.yaml"
    )
    assert code == 0
    doc = _doc(out)
    assert doc["obstacles"] == [{"box": [5, 0, 10, 5]}, {"box": [30, 0, 35, 5]}]
    assert list(doc["regions"]) == ["y2", "y3", "y4", "y6"]
    assert doc["spec"] == "final(y2)"  # !Y1 holds: y1 is never occupied
    assert _ltl_line(out) == "F y3 & F y4 & G !(y2 | y6)"
    assert main(["plan", str(out), "-q"]) == 0
    capsys.readouterr()
    assert _import(tmp_path, "env_test.env", "--obstacle", "Y1", out="x.yaml")[0] == 2
    assert "'Y1' is not a region" in capsys.readouterr().err
    assert _import(tmp_path, "env_test.env", "--prefix", "1y", out="x.yaml")[0] == 2
    assert not (tmp_path / "x.yaml").exists()


def _write_env(path, **fields):
    data = {
        "frame_limits": np.array([0, 10, 0, 10]),
        "obstacles": np.array([[1, 2, 2, 1], [1, 1, 2, 2]]),
        "initial": np.array([5.0, 5.0]),
    }
    data.update(fields)
    sio.savemat(path, {"data": {k: v for k, v in data.items() if v is not None}})
    return str(path)


def test_one_robot_one_region_and_untranslatable_formulas(tmp_path, capsys):
    """MATLAB's squeezed one-element cells; a formula that cannot be translated is left out
    with the reason on stderr, and the scenario is still written."""
    src = _write_env(tmp_path / "one.env", formula="F y7 & G y1", Bool_formula="(Y1 & y1) | Y1")
    out = tmp_path / "one.yaml"
    assert main(["import-rmtool", src, "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "LTL formula 'F y7 & G y1' is not imported: 'y7' at column 3 names no region" in err
    assert "Boolean formula '(Y1 & y1) | Y1' is not imported" in err
    assert "conjunctive normal form" in err
    doc = _doc(out)
    assert doc["regions"] == {"y1": {"box": [1, 1, 2, 2]}} and doc["robots"] == [[5, 5]]
    assert "spec" not in doc and _ltl_line(out) is None
    assert main(["plan", str(out), "--spec", "final(y1)", "-q"]) == 0


def test_figure_with_reachability_selected_has_no_mission(tmp_path, capsys):
    data = {
        "frame_limits": np.array([0, 10, 0, 10]),
        "obstacles": np.array([[1, 2, 2, 1], [1, 1, 2, 2]]),
        "initial": np.array([5.0, 5.0]),
        "formula": "F y1",
        "Bool_formula": "y1",
    }
    children = np.empty(2, dtype=object)
    children[0] = {"properties": {"Tag": "reach", "Value": 1}}
    children[1] = {"properties": {"Tag": "trapez", "Value": 1}}
    sio.savemat(
        tmp_path / "r.rmt", {"hgS_070000": {"properties": {"UserData": data}, "children": children}}
    )
    out = tmp_path / "r.yaml"
    assert main(["import-rmtool", str(tmp_path / "r.rmt"), "--out", str(out)]) == 0
    assert "reachability" in capsys.readouterr().err
    doc = _doc(out)
    assert "spec" not in doc and _ltl_line(out) is None
    assert doc["decomposition"] == {"method": "trapezoidal"}


# --------------------------------------------------------------------------------------------
# formulas


def test_ltl_reads_as_ltl2ba_does():
    names = ["a1", "b2", "c3"]
    # &, |, -> share one precedence, left to right; U binds tighter; unary on the next operand
    assert translate_ltl("y1 | y2 & y3", names) == "(a1 | b2) & c3"
    assert translate_ltl("y1 -> y2 -> y3", names) == "(a1 -> b2) -> c3"
    assert translate_ltl("y1 U y2 U y3", names) == "(a1 U b2) U c3"
    assert translate_ltl("!y1 U y2 & F y3", names) == "(!a1 U b2) & F c3"
    assert translate_ltl("[] (y1 -> <> y2) & y1 R y3 & y2 V y3", names) == (
        "G (a1 -> F b2) & (a1 R c3) & (b2 R c3)"
    )
    assert translate_ltl("X true & (y1 | false)", names) == "a1"  # constants folded
    assert translate_ltl("y1 U false", names) == "a1 U false"
    assert translate_ltl("F y1 & G !y2", names, false_names=["b2"]) == "F a1"
    assert translate_ltl("y1 | y2", ["Fox", "G"]) == '"Fox" | "G"'


@pytest.mark.parametrize(
    "text, message",
    [
        ("F Y1", "RMTool's LTL propositions are y1"),
        ("F y4", "names no region"),
        ("F (y1 & y2", "ends too early"),
        ("F y1 )", "unexpected ')'"),
        ("F y1 W y2", "unexpected 'W'"),
        ("   ", "empty"),
    ],
)
def test_ltl_that_cannot_be_translated(text, message):
    with pytest.raises(UntranslatableMission, match=re.escape(message)):
        translate_ltl(text, ["y1", "y2", "y3"])


def test_boolean_reads_rmtool_cnf():
    names = ["y1", "y2", "y3"]
    assert (
        translate_boolean("Y1 & (y2 | !Y3) & !y1", names) == "y1 & (final(y2) | !y3) & !final(y1)"
    )
    assert translate_boolean("'(Y1|(y2))'", names) == "(y1 | final(y2))"
    assert translate_boolean("!Y1 & y2", names, false_names=["y1"]) == "final(y2)"
    assert translate_boolean("(Y1 | Y2) & y3", names, false_names=["y1"]) == "y2 & final(y3)"
    assert translate_boolean("!Y1", names, false_names=["y1"]) == "true"
    for text, message in [
        ("!(Y1 | Y2)", "not a clause"),
        ("(Y1 & Y2) | Y3", "not a clause"),
        ("Y1 & Z2", "unexpected 'Z'"),
        ("Y1 && Y2", "is not a literal"),
        ("y4", "names no region"),
    ]:
        with pytest.raises(UntranslatableMission, match=re.escape(message)):
            translate_boolean(text, names)
    with pytest.raises(UntranslatableMission, match="only names obstacles"):
        translate_boolean("Y1 & y2", names, false_names=["y1"])


# --------------------------------------------------------------------------------------------
# malformed files: exit 2, a clear message, nothing written, never a traceback


def _v73(path):
    header = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, HDF5 schema 1.00 .".ljust(116) + bytes(8)
    path.write_bytes(header + b"\x00\x02IM" + bytes(512))


def _figure_without_data(path):
    sio.savemat(path, {"hgS_070000": {"type": "figure"}})


MALFORMED = {
    "truncated": (
        lambda p: p.write_bytes((DATA / "grid_20reg_10rob.env").read_bytes()[:60000]),
        "truncated or corrupt",
    ),
    "header only": (
        lambda p: p.write_bytes((DATA / "env_test.env").read_bytes()[:128]),
        "holds no variables",
    ),
    "random bytes": (
        lambda p: p.write_bytes(np.random.default_rng(1).bytes(4096)),
        "not a MATLAB MAT file",
    ),
    "empty": (lambda p: p.write_bytes(b""), "not a MATLAB MAT file"),
    "no data": (lambda p: sio.savemat(p, {"foo": 1.0}), "unsupported RMTool file version: neither"),
    "data not a struct": (
        lambda p: sio.savemat(p, {"data": 5.0}),
        "expected RMTool's environment struct",
    ),
    "missing fields": (
        lambda p: sio.savemat(p, {"data": {"obstacles": np.zeros((2, 3))}}),
        "unsupported RMTool file version: its environment has no field 'frame_limits', 'initial'",
    ),
    "workspace as text": (lambda p: _write_env(p, frame_limits="abc"), "field 'data.frame_limits'"),
    "workspace empty": (
        lambda p: _write_env(p, frame_limits=np.array([5, 1, 0, 10])),
        "xmin < xmax",
    ),
    "region as text": (lambda p: _write_env(p, obstacles="hello"), "field 'data.obstacles{1}'"),
    "region of 2 points": (lambda p: _write_env(p, obstacles=np.zeros((2, 2))), "k >= 3"),
    "robot of 3 numbers": (lambda p: _write_env(p, initial=np.ones(3)), "field 'data.initial{1}'"),
    "no robots": (lambda p: _write_env(p, initial=np.zeros(0)), "no robots"),
    "formula a number": (lambda p: _write_env(p, formula=3.0), "field 'data.formula'"),
    "robot outside": (
        lambda p: _write_env(p, initial=np.array([50.0, 5.0])),
        "imported scenario is not valid",
    ),
    "v7.3": (_v73, "unsupported RMTool file version: a MATLAB v7.3 (HDF5) MAT file"),
    "v4": (lambda p: sio.savemat(p, {"data": np.ones(3)}, format="4"), "a MATLAB v4 MAT file"),
    "figure without data": (_figure_without_data, "unsupported RMTool file version: a figure"),
}


@pytest.mark.parametrize("case", list(MALFORMED))
def test_malformed_file_exits_2_with_a_message(tmp_path, capsys, case):
    make, message = MALFORMED[case]
    src = tmp_path / "bad.env"
    make(src)
    out = tmp_path / "out.yaml"
    assert main(["import-rmtool", str(src), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert err.startswith("petriplan: error: ") and str(src) in err
    assert not out.exists() and os.listdir(tmp_path) == ["bad.env"]


def test_truncated_file_in_a_real_process(tmp_path):
    src = tmp_path / "cut.rmt"
    src.write_bytes((DATA / "exemplu2.rmt").read_bytes()[:100000])
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "petriplan",
            "import-rmtool",
            str(src),
            "--out",
            str(tmp_path / "s.yaml"),
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2
    assert "truncated or corrupt" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "s.yaml").exists()


def test_output_path_is_checked_before_reading(tmp_path, capsys):
    code = main(["import-rmtool", str(DATA / "env_test.env"), "--out", str(tmp_path / "s.json")])
    assert code == 2 and "unsupported file type" in capsys.readouterr().err


def test_cli_mission_choices_are_the_library_ones():
    from petriplan.cli.rmtool import MISSIONS
    from petriplan.io.rmtool import MISSION_CHOICES

    assert MISSIONS == MISSION_CHOICES


def test_no_regions_and_odd_radio_values(tmp_path, capsys):
    """An empty cell of regions imports (a formula naming a region is left out); a radio button
    whose Value is not a number is not taken as selected."""
    src = _write_env(tmp_path / "e.env", obstacles=np.zeros(0), formula="F y1")
    out = tmp_path / "e.yaml"
    assert main(["import-rmtool", src, "--out", str(out), "-q"]) == 0
    assert "names no region (the file has no regions)" in capsys.readouterr().err
    assert _doc(out)["regions"] == {}
    data = {
        "frame_limits": np.array([0, 10, 0, 10]),
        "obstacles": np.array([[1, 2, 2, 1], [1, 1, 2, 2]]),
        "initial": np.array([5.0, 5.0]),
        "formula": "F y1",
        "Bool_formula": "y1",
    }
    children = np.empty(1, dtype=object)
    children[0] = {"properties": {"Tag": "ltl", "Value": np.array([1, 1])}}
    fig = {"properties": {"UserData": data}, "children": children}
    sio.savemat(tmp_path / "f.rmt", {"hgS_070000": fig})
    env = read_rmtool(tmp_path / "f.rmt")
    assert env.kind == "rmt" and env.mission_type is None
    assert main(["import-rmtool", str(tmp_path / "f.rmt"), "--out", str(out), "-q"]) == 0
    assert _doc(out)["spec"] == "final(y1)" and _ltl_line(out) == "F y1"
