"""``petriplan verify``: judge a plan file, or a flight file, against a scenario on the geometry."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from petriplan.cli.common import Printer
    from petriplan.io.flight_json import FlightDocument
    from petriplan.io.mission_json import CrtpMissionDocument
    from petriplan.io.plan_json import PlanDocument
    from petriplan.verify import Verdict


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "verify",
        help="check that a plan (or a flight) meets the mission",
        description="Judge a plan's continuous paths on the scenario's geometry: free space, "
        "visited and final regions, the mission.  A temporal plan (written for --ltl, --regex "
        "or --buchi) is judged on its timed trajectories: the team's word against its mission. "
        " A flight file (written by 'petriplan fly' or 'petriplan mission') is judged on the "
        "flown trajectories, as those commands judge them.  Exit codes: 0 the plan meets the "
        "mission, 3 it does not, 2 invalid input.",
    )
    p.add_argument("scenario", help="scenario file")
    p.add_argument(
        "plan",
        help="plan file (petriplan-plan/1 JSON) or flight file (petriplan-flight/1, "
        "petriplan-crtp-mission/1)",
    )
    p.add_argument("--spec", help="mission to check (default: the plan's, else the scenario's)")
    p.add_argument("--quiet", "-q", action="store_true")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_OK
    from petriplan.cli.common import Printer
    from petriplan.io.judged import read_judged
    from petriplan.io.plan_json import PlanDocument
    from petriplan.scenario import load_scenario

    say = Printer(quiet=args.quiet)
    scenario = load_scenario(args.scenario)
    doc = read_judged(args.plan)
    if isinstance(doc, PlanDocument) and "mitl" in doc.raw:
        from petriplan.cli.mitl import verify_mitl

        return verify_mitl(args, say, scenario, doc)
    if isinstance(doc, PlanDocument) and "ctl" in doc.raw:
        from petriplan.cli.check import verify_witness

        return verify_witness(args, say, scenario, doc)
    if isinstance(doc, PlanDocument) and "temporal" in doc.raw:
        return _verify_temporal(args, say, scenario, doc)
    if args.spec is not None:
        spec = scenario.parse_spec(args.spec, source="--spec")
    elif doc.spec is not None:
        spec = scenario.parse_spec(doc.spec, source=f"{args.plan}: field 'spec'")
    else:
        spec = scenario.parse_spec()
    verdict = _judge(scenario, spec, doc)
    for rv in verdict.robots:
        say(
            f"robot {rv.index}: length {rv.length:.4g}, visits {', '.join(rv.visited) or '-'}; "
            f"ends in {', '.join(rv.final) or '-'}"
        )
    say(verdict.summary())
    return EXIT_OK if verdict.ok else EXIT_INFEASIBLE


def _automata(scenario: Any, named: list[tuple[str | None, str | None]]) -> Any:
    """The automata of the tasks a document gives its robots (``None`` without any)."""
    tasks = {name: task for name, task in named if name is not None and task is not None}
    if not tasks:
        return None
    from petriplan.pipeline.boolean import task_automata

    return task_automata(scenario, tasks)


def _judge(
    scenario: Any, spec: Any, doc: PlanDocument | FlightDocument | CrtpMissionDocument
) -> Verdict:
    """The verifier's verdict on a document's paths: a plan's, a simulated flight's flown
    trajectories (as ``petriplan fly`` judges them), a CRTP mission's judged logs (as
    ``petriplan mission`` does)."""
    from petriplan.io.flight_json import FlightDocument
    from petriplan.io.plan_json import PlanDocument
    from petriplan.verify import verify_paths

    if isinstance(doc, PlanDocument):
        automata = _automata(scenario, [(r.name, r.task) for r in doc.robots])
        return verify_paths(scenario, spec, [r.path for r in doc.robots], tasks=automata)
    if isinstance(doc, FlightDocument):
        from petriplan.pipeline.flight import judge_flown

        automata = _automata(scenario, [(d.name, d.task) for d in doc.drones])
        return judge_flown(scenario, spec, [d.xyz for d in doc.drones], tasks=automata)
    from petriplan.pipeline.mission import judge_logged

    return judge_logged(
        scenario,
        spec,
        [d.judged_xyz for d in doc.drones],
        [d.start for d in doc.drones],
        doc.tolerance_m,
        _automata(scenario, [(d.name, d.task) for d in doc.drones]),
    )


def _verify_temporal(
    args: argparse.Namespace, say: Printer, scenario: Any, doc: PlanDocument
) -> int:
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_OK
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
