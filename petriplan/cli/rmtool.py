"""``petriplan import-rmtool``: turn an RMTool environment (``.env`` / ``.rmt``) into a scenario."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from petriplan.cli.common import Printer, check_output_path

if TYPE_CHECKING:  # the parser must not import numpy
    from petriplan.io.rmtool import ImportedScenario, RMToolEnvironment

MISSIONS = ("auto", "boolean", "ltl", "none")  # petriplan.io.rmtool.MISSION_CHOICES


def add_parser(sub) -> None:
    p = sub.add_parser(
        "import-rmtool",
        help="import an RMTool environment (.env or .rmt MAT file) as a scenario YAML",
        description="Read an environment saved by the MATLAB toolbox RMTool (a .env MAT file, "
        "or a .rmt saved figure) and write a petriplan scenario: workspace, regions y1 .. yn "
        "(RMTool's 'obstacles'), robot starts, RMTool's decomposition when it is a grid, and "
        "the mission: the Boolean formula as the scenario's spec (RMTool's Yi: region i on the "
        "trajectory, yi: in the final state), the LTL formula in Spot's syntax in the file's "
        "header, to plan with --ltl.  A formula that cannot be translated is left out with a "
        "warning saying why.  Exit codes: 0 written, 2 invalid or unsupported input, "
        "1 internal error.",
    )
    p.add_argument("file", metavar="FILE", help="RMTool .env or .rmt file")
    p.add_argument("--out", required=True, metavar="SCENARIO.yaml", help="write the scenario here")
    p.add_argument("--name", metavar="NAME", help="the scenario's name (default: the file's stem)")
    p.add_argument(
        "--mission",
        choices=MISSIONS,
        default="auto",
        help="which formula to import: auto (default: the one the .rmt figure had selected; "
        "both for a .env file), boolean, ltl or none",
    )
    p.add_argument(
        "--prefix",
        default="y",
        metavar="P",
        help="call region i P<i> (default y, RMTool's y1 .. yn; Y gives Y1 .. Yn)",
    )
    p.add_argument(
        "--obstacle",
        action="append",
        default=[],
        metavar="REGION",
        help="make this region a real obstacle (repeatable; RMTool marks none: its missions "
        "avoid regions with !Yi or G !yi); the formulas read it as never occupied",
    )
    p.add_argument("--quiet", "-q", action="store_true", help="no summary")
    p.set_defaults(func=run)


def _kind(env: RMToolEnvironment) -> str:
    return "RMTool figure (.rmt)" if env.kind == "rmt" else "RMTool environment (.env)"


def _summary(
    say: Printer, args: argparse.Namespace, env: RMToolEnvironment, imp: ImportedScenario
) -> None:
    doc = imp.document
    names = list(doc["regions"])
    listed = (
        f" ({names[0]} .. {names[-1]})" if len(names) > 1 else f" ({names[0]})" if names else ""
    )
    dec = doc.get("decomposition")
    dec_text = (
        "default"
        if dec is None
        else dec["method"] + (f", cell size {dec['cell_size']}" if "cell_size" in dec else "")
    )
    say(
        f"read      {args.file}: {_kind(env)}, {env.version}",
        f"workspace {doc['workspace']}; decomposition {dec_text}",
        f"regions   {len(names)}{listed}"
        + (f"; obstacles {', '.join(args.obstacle)}" if args.obstacle else ""),
        f"robots    {len(doc['robots'])}",
    )
    if imp.boolean is not None:
        say(f"mission   Boolean (spec): {imp.boolean}")
    if imp.ltl is not None:
        say(f"mission   LTL (plan it with --ltl): {imp.ltl}")
    if imp.boolean is None and imp.ltl is None:
        say("mission   none")
    say(f"wrote     {args.out}")


def run(args: argparse.Namespace) -> int:
    """Import ``args.file``, check the scenario, write ``args.out``; return the exit code."""
    from petriplan.cli import EXIT_OK
    from petriplan.errors import InputError, ScenarioError
    from petriplan.files import load_document, write_text
    from petriplan.io.rmtool import read_rmtool, scenario_document, scenario_yaml
    from petriplan.scenario import scenario_from_dict

    check_output_path(args.out, "--out", (".yaml", ".yml"))
    say = Printer(quiet=args.quiet)
    env = read_rmtool(args.file)
    name = args.name if args.name is not None else Path(args.file).stem
    imp = scenario_document(
        env, name=name, mission=args.mission, prefix=args.prefix, obstacles=args.obstacle
    )
    text = scenario_yaml(imp, args.out)
    data, _ = load_document(text, args.out, kind="yaml", error=ScenarioError)
    try:
        scenario = scenario_from_dict(data, source=args.file, default_name=name)
    except ScenarioError as exc:
        raise InputError(
            f"the imported scenario is not valid: {exc.message}",
            source=args.file,
            field=exc.field,
        ) from None
    for note in imp.notes:
        say.warn(note)
    for w in scenario.warnings:
        say.warn(w)
    write_text(args.out, text)
    _summary(say, args, env, imp)
    return EXIT_OK
