"""``petriplan check``: model-check a CTL / CTL* formula on the team's transition system; and
the ``plan --ctl/--ctlstar`` and ``verify`` hooks for CTL plan files (docs/ctl.md)."""

from __future__ import annotations

import argparse
from typing import Any

from petriplan.cli.common import (
    Printer,
    add_decomposition_options,
    check_output_path,
    nonnegative_float,
    positive_float,
    positive_int,
    refuse,
)
from petriplan.cli.flags import flag_document

#: exit code of a formula that does not hold
EXIT_FAILS = 3


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "check",
        help="model-check a CTL / CTL* formula on the team's transition system",
        description="Answer a CTL (--ctl) or CTL* (--ctlstar) formula at the robots' starts on "
        "the team's transition system (the product baseline's, one robot's with --robot), "
        "with a witness run for existential formulas that hold and a counterexample for "
        "universal ones that fail (docs/ctl.md).  Exit codes: 0 holds, 3 does not hold, "
        "2 invalid input, 4 a cap was reached.",
    )
    p.add_argument("scenario", help="scenario file")
    which = p.add_mutually_exclusive_group(required=True)
    which.add_argument("--ctl", metavar="FORMULA", help="CTL formula, e.g. 'AG EF Y1'")
    which.add_argument("--ctlstar", metavar="FORMULA", help="CTL* formula, e.g. 'AG E (F G Y1)'")
    p.add_argument("--robot", metavar="NAME", help="check one robot's transition system")
    p.add_argument("--out", metavar="FILE.json", help="write the answer and its run as a plan file")
    p.add_argument(
        "--max-states",
        type=positive_int,
        metavar="N",
        help="stop at N team states (exit 4); default the product baseline's",
    )
    p.add_argument("--time-limit", type=positive_float, metavar="S", help="cap in seconds")
    p.add_argument(
        "--radius", type=nonnegative_float, metavar="R", help="robot radius (as for plan)"
    )
    p.add_argument(
        "--speed",
        type=positive_float,
        default=1.0,
        metavar="V",
        help="robot speed of the run's timed trajectories (default 1)",
    )
    add_decomposition_options(p)
    p.add_argument("--quiet", "-q", action="store_true")
    p.set_defaults(func=run)


def _lines(result: Any) -> list[str]:
    """The answer, the structure's size, the times and the run."""
    from petriplan.spec.ctl import format_ctl

    lines = [f"formula   {'CTL*' if result.star else 'CTL'}: {format_ctl(result.formula.tree)}"]
    if result.robot is not None:
        lines.append(f"robot     {result.robot} alone")
    team = result.team
    if team is not None:
        k = team.kripke
        lines.append(
            f"kripke    {k.n_states:,} states ({team.n_team:,} team states, "
            f"{k.n_states - team.n_team:,} crossing states), {k.n_edges:,} transitions"
        )
    secs = sum(v for n, v in result.timings.items() if n.endswith("_seconds"))
    lines.append(f"time      {secs:.3f} s")
    if result.holds is None:
        lines.append(f"status    limit: {result.plan.message}")
        return lines
    lines.append(f"answer    {'holds' if result.holds else 'does not hold'}: {result.plan.message}")
    ev = result.evidence
    if ev is not None:
        lasso = ev.lasso
        lines.append(
            f"{ev.kind:<9} a run of {len(lasso.prefix)} states then a cycle of "
            f"{len(lasso.cycle)} (K states {_short(lasso.states)}, back to position {lasso.loop})"
        )
    if result.verdict is not None:
        lines.append(f"checked   {result.verdict.summary()}")
    return lines


def _short(states: tuple[int, ...]) -> str:
    head = " ".join(str(s) for s in states[:12])
    return head + (" ..." if len(states) > 12 else "")


def run(args: argparse.Namespace) -> int:
    """``petriplan check``."""
    from petriplan.cli import EXIT_LIMIT, EXIT_OK
    from petriplan.io.plan_json import write_plan
    from petriplan.pipeline.branching import check_ctl, ctl_document
    from petriplan.scenario import load_scenario

    check_output_path(args.out, "--out", (".json",))
    say = Printer(to_stderr=args.out == "-", quiet=args.quiet)
    scenario = load_scenario(args.scenario)
    for w in scenario.warnings:
        say.warn(w)
    star = args.ctlstar is not None
    result = check_ctl(
        scenario,
        args.ctlstar if star else args.ctl,
        star=star,
        robot=args.robot,
        max_states=args.max_states,
        time_limit_s=args.time_limit,
        decomposition=args.decomposition,
        cell_size=args.cell_size,
        max_cells=args.max_cells,
        radius=args.radius,
        speed=args.speed,
    )
    if args.out:
        write_plan(args.out, flag_document(ctl_document(result)))
    say(*_lines(result))
    if args.out and args.out != "-":
        say(f"wrote     {args.out}")
    if result.holds is None:
        return EXIT_LIMIT
    return EXIT_OK if result.holds else EXIT_FAILS


def run_plan(args: argparse.Namespace, scenario: Any, solver: Any, say: Printer) -> int:
    """``petriplan plan --ctl/--ctlstar``: plan an existential formula's witness."""
    from petriplan.io.plan_json import write_plan
    from petriplan.pipeline.branching import ctl_document, plan_ctl

    refuse(
        args,
        {
            "spec": "--spec",
            "ltl": "--ltl",
            "regex": "--regex",
            "buchi": "--buchi",
            "omega_regex": "--omega-regex",
            "stages": "--stages",
            "formulation": "--formulation",
            "plot": "--plot",
            "task": "--task",
        },
        "does not apply to --ctl / --ctlstar",
    )
    if args.ctl is not None and args.ctlstar is not None:
        from petriplan.errors import InputError

        raise InputError("give one of --ctl and --ctlstar", field="--ctl")
    if args.smooth not in (None, "midpoint"):
        from petriplan.errors import InputError

        raise InputError("--smooth applies to Boolean missions", field="--smooth")
    star = args.ctlstar is not None
    ltl_options = _ltl_options(args, solver)
    result = plan_ctl(
        scenario,
        args.ctlstar if star else args.ctl,
        star=star,
        robot=getattr(args, "robot", None),
        max_states=args.max_states,
        decomposition=args.decomposition,
        cell_size=args.cell_size,
        max_cells=args.max_cells,
        radius=args.radius,
        speed=args.speed,
        **ltl_options,
    )
    if args.out:
        write_plan(args.out, flag_document(ctl_document(result)))
    say(*_lines(result) if result.ltl is None else _ltl_lines(result))
    if args.out and args.out != "-":
        say(f"wrote     {args.out}")
    return _exit(result.plan)


def _ltl_options(args: argparse.Namespace, solver: Any) -> dict[str, Any]:
    """The LTL planner's options given on the command line."""
    given = {
        "collisions": args.collisions,
        "k": args.k,
        "k_max": args.k_max,
        "time_limit_s": args.time_limit,
        "lam": args.lam,
        "mu": args.mu,
        "max_variables": args.max_variables,
        "planner": args.planner,
    }
    out = {n: v for n, v in given.items() if v is not None}
    if any(getattr(args, a, None) is not None for a in ("mip_gap", "threads", "solver")):
        out["solver"] = solver
    return out


def _ltl_lines(result: Any) -> list[str]:
    from petriplan.pipeline.temporal import summary_lines

    return [
        f"formula   {result.formula.text}: planned as the LTL mission",
        *summary_lines(result.ltl),
    ]


def _exit(plan: Any) -> int:
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_LIMIT, EXIT_OK
    from petriplan.planners.result import PlanStatus

    if plan.status.has_plan:
        return EXIT_OK
    return EXIT_INFEASIBLE if plan.status == PlanStatus.INFEASIBLE else EXIT_LIMIT


def verify_witness(args: argparse.Namespace, say: Printer, scenario: Any, doc: Any) -> int:
    """``petriplan verify`` of a CTL plan file: exit 0 when its answer and run check out."""
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_OK
    from petriplan.errors import InputError
    from petriplan.pipeline.branching import verify_witness_document

    if getattr(args, "spec", None) is not None:
        raise InputError("--spec does not apply to a CTL plan", field="--spec")
    verdict = verify_witness_document(scenario, doc.raw)
    for c in verdict.checks:
        say(f"checked   {c}")
    say(verdict.summary())
    return EXIT_OK if verdict.ok else EXIT_INFEASIBLE
