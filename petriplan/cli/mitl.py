"""``petriplan plan --mitl`` and ``petriplan verify`` of a MITL plan file (docs/mitl.md)."""

from __future__ import annotations

import argparse
from typing import Any

from petriplan.cli.common import refuse


def _refuse_flags(args: argparse.Namespace) -> None:
    """Exit 2 for the flags that do nothing with ``--mitl``."""
    from petriplan.errors import InputError

    refuse(
        args,
        {
            "k": "--k",
            "k_max": "--k-max",
            "stages": "--stages",
            "formulation": "--formulation",
            "mu": "--mu",
        },
        "does not apply to --mitl (the MITL planner solves one MILP on the --dt grid; "
        "docs/mitl.md)",
    )
    if getattr(args, "planner", None) == "product":
        refuse(
            args,
            {
                "lam": "--lambda",
                "mip_gap": "--mip-gap",
                "threads": "--threads",
                "solver": "--solver",
                "max_variables": "--max-variables",
            },
            "applies to the MITL MILP (--planner product is an exhaustive search on the "
            "travelled distance)",
        )
    else:
        refuse(args, {"max_states": "--max-states"}, "applies to --planner product")
    if getattr(args, "task", None):
        raise InputError(
            "--task does not apply to --mitl: make the robot's task part of the formula (Y1@NAME)",
            field="--task",
        )
    if getattr(args, "smooth", None) not in (None, "midpoint"):
        raise InputError(
            "--smooth does not apply to --mitl (MITL plans follow the cells' centroids and the "
            "shared edges' midpoints on the time grid)",
            field="--smooth",
        )


def run_mitl(args: argparse.Namespace, scenario: Any, solver: Any, say: Any) -> int:
    """``petriplan plan --mitl FORMULA``: plan, verify, write the plan file and the picture,
    print the summary; the exit code of the plan's status."""
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_LIMIT, EXIT_OK
    from petriplan.cli.flags import flag_document
    from petriplan.io.plan_json import write_plan
    from petriplan.pipeline.mitl import mitl_plan_document, plan_mitl, summary_lines
    from petriplan.planners.result import PlanStatus

    _refuse_flags(args)
    result = plan_mitl(
        scenario,
        args.mitl,
        dt=args.dt,
        speed=args.speed,
        collisions=args.collisions,
        lam=args.lam,
        time_limit_s=args.time_limit,
        max_variables=args.max_variables,
        solver=solver,
        decomposition=args.decomposition,
        cell_size=args.cell_size,
        max_cells=getattr(args, "max_cells", None),
        radius=args.radius,
        planner=args.planner or "petri",
        max_states=args.max_states,
    )
    plan = result.plan
    if args.out:
        write_plan(args.out, flag_document(mitl_plan_document(result)))
    if args.plot:
        _plot(args.plot, result)
    d = result.decomposition
    say(
        f"scenario  {scenario.name} ({scenario.n_robots} robots, "
        f"{len(scenario.region_names)} regions)",
        f"cells     {d.n_cells} {d.method} cells, {d.n_edges} shared edges",
        *summary_lines(result),
    )
    if args.out and args.out != "-":
        say(f"wrote     {args.out}")
    if args.plot:
        say(f"wrote     {args.plot}")
    if plan.status.has_plan:
        return EXIT_OK
    return EXIT_INFEASIBLE if plan.status == PlanStatus.INFEASIBLE else EXIT_LIMIT


def _plot(target: str, result: Any) -> None:
    """The plan's paths (the starts only without a plan)."""
    scenario = result.scenario
    mission = result.formula.text
    if not result.plan.status.has_plan:
        mission = f"{mission} ({result.plan.status.value}: no plan, starts only)"
    title = f"{scenario.name}: {mission}"
    if scenario.dim == 3:
        from petriplan.viz.plot3d import plot_plan_3d

        plot_plan_3d(target, scenario, result.paths, title=title)
    else:
        from petriplan.viz.plot2d import plot_plan

        plot_plan(target, scenario, result.decomposition, result.paths, title=title)


def verify_mitl(args: argparse.Namespace, say: Any, scenario: Any, doc: Any) -> int:
    """``petriplan verify`` of a MITL plan file: its timed rows against its formula; exit 0
    when they meet it, 3 when not."""
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_OK
    from petriplan.errors import InputError
    from petriplan.pipeline.mitl import verify_plan_document

    if getattr(args, "spec", None) is not None:
        raise InputError("--spec does not apply to a MITL plan", field="--spec")
    verdict = verify_plan_document(scenario, doc.raw)
    say(f"mission: {verdict.text}", verdict.summary())
    return EXIT_OK if verdict.ok else EXIT_INFEASIBLE
