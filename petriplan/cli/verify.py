"""``petriplan verify``: judge a plan file against a scenario on the geometry."""

from __future__ import annotations

import argparse


def add_parser(sub) -> None:
    p = sub.add_parser(
        "verify",
        help="check that a plan meets the mission",
        description="Judge a plan's continuous paths on the scenario's geometry: free space, "
        "visited and final regions, the mission.  A temporal plan (written for --ltl, --regex "
        "or --buchi) is judged on its timed trajectories: the team's word against its mission. "
        " Exit codes: 0 the plan meets the mission, 3 it does not, 2 invalid input.",
    )
    p.add_argument("scenario", help="scenario file")
    p.add_argument("plan", help="plan file (petriplan-plan/1 JSON)")
    p.add_argument("--spec", help="mission to check (default: the plan's, else the scenario's)")
    p.add_argument("--quiet", "-q", action="store_true")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_OK
    from petriplan.cli.common import Printer
    from petriplan.io.plan_json import read_plan
    from petriplan.scenario import load_scenario
    from petriplan.verify import verify_paths

    say = Printer(quiet=args.quiet)
    scenario = load_scenario(args.scenario)
    doc = read_plan(args.plan)
    if "temporal" in doc.raw:
        from petriplan.errors import InputError
        from petriplan.pipeline.temporal import verify_plan_document
        from petriplan.verify.temporal import format_letter

        if args.spec is not None:
            raise InputError("--spec does not apply to a temporal plan", field="--spec")
        tv = verify_plan_document(scenario, doc.raw)
        say("word: " + " ".join(format_letter(x) for x in tv.word))
        if tv.cycle:
            say("cycle: " + " ".join(format_letter(x) for x in tv.cycle))
        say(tv.summary())
        return EXIT_OK if tv.ok else EXIT_INFEASIBLE
    if args.spec is not None:
        spec = scenario.parse_spec(args.spec, source="--spec")
    elif doc.spec is not None:
        spec = scenario.parse_spec(doc.spec, source=f"{args.plan}: field 'spec'")
    else:
        spec = scenario.parse_spec()
    verdict = verify_paths(scenario, spec, [r.path for r in doc.robots])
    for rv in verdict.robots:
        say(
            f"robot {rv.index}: length {rv.length:.4g}, visits {', '.join(rv.visited) or '-'}; "
            f"ends in {', '.join(rv.final) or '-'}"
        )
    say(verdict.summary())
    return EXIT_OK if verdict.ok else EXIT_INFEASIBLE
