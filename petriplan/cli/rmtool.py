"""``petriplan import-rmtool``: turn an RMTool environment (``.env`` / ``.rmt``) into a scenario."""

from __future__ import annotations

import argparse

from petriplan.cli.common import check_output_path


def add_parser(sub) -> None:
    p = sub.add_parser(
        "import-rmtool",
        help="import an RMTool environment (.env or .rmt MAT file) as a scenario YAML",
        description="Read an environment saved by the MATLAB toolbox RMTool (a .env MAT file, "
        "or a .rmt saved figure) and write a petriplan scenario: workspace, regions, robot "
        "starts and the mission when the file has one (LTL in Spot syntax, or Boolean).  "
        "Exit codes: 0 written, 2 invalid or unsupported input, 1 internal error.",
    )
    p.add_argument("file", metavar="FILE", help="RMTool .env or .rmt file")
    p.add_argument("--out", required=True, metavar="SCENARIO.yaml", help="write the scenario here")
    p.add_argument("--name", metavar="NAME", help="the scenario's name (default: the file's stem)")
    p.add_argument("--quiet", "-q", action="store_true", help="no summary")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Import ``args.file`` and write ``args.out``; return the exit code."""
    from petriplan.errors import InputError

    check_output_path(args.out, "--out", (".yaml", ".yml"))
    raise InputError("import-rmtool: not implemented yet", field="file")
