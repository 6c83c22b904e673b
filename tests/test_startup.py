"""The command line starts without its heavy dependencies.

Building the parser (every sub-command's), ``petriplan --version`` and each sub-command's
``--help`` must not import numpy, scipy, shapely, matplotlib, numba, cflib or highspy: those come
in inside the handlers, only when a command runs.  Each check runs in a fresh interpreter, since
this test process has imported everything already.  The option choices the parser offers are
literals (``petriplan.cli.choices`` and a few inline tuples), so they are checked here against
the library's own.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys

import pytest

HEAVY = ("numpy", "scipy", "shapely", "matplotlib", "numba", "cflib", "highspy")

_PROBE = """
import contextlib, io, json, sys
argv = json.loads(sys.argv[1])
if argv is None:
    import petriplan.cli as c
    c.build_parser()
    code = None
else:
    from petriplan.cli import main
    with contextlib.redirect_stdout(io.StringIO()):
        code = main(argv)
heavy = sorted({m.split(".")[0] for m in sys.modules} & set(json.loads(sys.argv[2])))
print(json.dumps({"code": code, "heavy": heavy}))
"""


def _probe(argv: list[str] | None) -> dict:
    proc = subprocess.run(
        [sys.executable, "-c", _PROBE, json.dumps(argv), json.dumps(HEAVY)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _parser() -> argparse.ArgumentParser:
    from petriplan.cli import build_parser

    return build_parser()


def _subparsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    (action,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(action.choices)


def _choices(command: str, option: str) -> tuple:
    sub = _subparsers(_parser())[command]
    (action,) = [a for a in sub._actions if option in a.option_strings]
    return tuple(action.choices)


def test_build_parser_imports_no_heavy_package():
    result = _probe(None)
    assert result["heavy"] == [], f"building the parser imported {result['heavy']}"


def test_version_imports_no_heavy_package():
    result = _probe(["--version"])
    assert result["code"] == 0
    assert result["heavy"] == [], f"petriplan --version imported {result['heavy']}"


def test_version_says_what_the_parser_says(capsys):
    from petriplan.cli import build_parser, main

    assert main(["--version"]) == 0  # the short way, without the sub-commands' parsers
    short = capsys.readouterr().out
    with pytest.raises(SystemExit):
        build_parser().parse_args(["--version"])
    assert short == capsys.readouterr().out and short.startswith("petriplan ")


@pytest.mark.parametrize("command", sorted(_subparsers(_parser())))
def test_help_of_every_command_imports_no_heavy_package(command):
    result = _probe([command, "--help"])
    assert result["code"] == 0
    assert result["heavy"] == [], f"petriplan {command} --help imported {result['heavy']}"


def test_every_command_module_registers_a_command():
    import argparse
    import importlib

    from petriplan.cli import COMMAND_MODULES

    total = 0
    for name in COMMAND_MODULES:
        sub = argparse.ArgumentParser().add_subparsers()
        importlib.import_module(name).add_parser(sub)
        assert sub.choices, f"{name} registers no command"
        total += len(sub.choices)
    assert len(_subparsers(_parser())) == total


def test_cli_choices_equal_the_library_constants():
    from petriplan.cli import choices
    from petriplan.geometry import DEFAULT_MAX_CELLS, METHODS
    from petriplan.paths.optimize import OBJECTIVES
    from petriplan.paths.robots import TIME_LAWS
    from petriplan.paths.route import ROUTE_COSTS

    assert choices.OBJECTIVES == OBJECTIVES
    assert choices.ROUTE_COSTS == ROUTE_COSTS
    assert choices.TIME_LAWS == TIME_LAWS
    assert choices.DECOMPOSITION_METHODS == METHODS
    assert choices.DEFAULT_MAX_CELLS == DEFAULT_MAX_CELLS


def test_cli_plan_choices_and_defaults_equal_the_library_ones():
    from petriplan.cli import choices
    from petriplan.pipeline.boolean import COLLISIONS as BOOLEAN_COLLISIONS
    from petriplan.pipeline.temporal import PLANNERS
    from petriplan.planners.boolean.options import FORMULATIONS, BooleanOptions
    from petriplan.planners.temporal.options import COLLISIONS, LtlPetriOptions
    from petriplan.planners.temporal.product import ProductOptions
    from petriplan.solve import BACKENDS

    assert choices.FORMULATIONS == FORMULATIONS
    assert choices.SOLVER_BACKENDS == BACKENDS
    assert choices.COLLISIONS == COLLISIONS == BOOLEAN_COLLISIONS
    assert choices.PLANNERS == PLANNERS
    boolean, temporal = BooleanOptions(), LtlPetriOptions()
    assert choices.DEFAULT_LAMBDA == boolean.lam == temporal.lam
    assert choices.DEFAULT_MU == boolean.mu == temporal.mu
    assert boolean.max_variables == choices.DEFAULT_MAX_VARIABLES
    assert temporal.max_variables == choices.DEFAULT_TEMPORAL_MAX_VARIABLES
    assert ProductOptions().max_states == choices.DEFAULT_MAX_STATES


@pytest.mark.parametrize(
    ("command", "option", "library"),
    [
        ("plan", "--smooth", "petriplan.paths.optimize:OBJECTIVES"),
        ("plan", "--decomposition", "petriplan.geometry:METHODS"),
        ("plan", "--formulation", "petriplan.planners.boolean.options:FORMULATIONS"),
        ("plan", "--solver", "petriplan.solve:BACKENDS"),
        ("plan", "--collisions", "petriplan.planners.result:COLLISIONS"),
        ("plan", "--planner", "petriplan.pipeline.temporal:PLANNERS"),
        ("route", "--smooth", "petriplan.paths.optimize:OBJECTIVES"),
        ("route", "--cost", "petriplan.paths.route:ROUTE_COSTS"),
        ("route", "--decomposition", "petriplan.geometry:METHODS"),
        ("animate", "--law", "petriplan.paths.robots:TIME_LAWS"),
        ("movingai", "--method", "petriplan.planners.teams.swap:GRID_METHODS"),
        ("movingai", "--solver", "petriplan.planners.teams.tapf:SOLVERS"),
        ("movingai", "--collisions", "petriplan.planners.result:COLLISIONS"),
        ("fly", "--decomposition", "petriplan.geometry:METHODS_3D"),
    ],
)
def test_parser_choices_equal_the_library_constants(command, option, library):
    import importlib

    module, name = library.split(":")
    assert _choices(command, option) == tuple(getattr(importlib.import_module(module), name))


def test_max_cells_help_names_the_library_default():
    from petriplan.geometry import DEFAULT_MAX_CELLS

    sub = _subparsers(_parser())["plan"]
    (action,) = [a for a in sub._actions if "--max-cells" in a.option_strings]
    assert f"{DEFAULT_MAX_CELLS:,}" in action.help
