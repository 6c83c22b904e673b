"""``petriplan plan``: plan a Boolean mission, write the plan and a picture."""

from __future__ import annotations

import argparse

from petriplan.cli.common import (
    Printer,
    check_output_path,
    nonnegative_float,
    positive_float,
    positive_int,
)
from petriplan.geometry import METHODS
from petriplan.paths.optimize import OBJECTIVES

PLOT_SUFFIXES = (".png", ".svg", ".pdf")


def add_parser(sub) -> None:
    p = sub.add_parser(
        "plan",
        help="plan a mission for a robot team",
        description="Plan a Boolean mission on the team's Petri net (MILP on HiGHS), verify the "
        "plan on the geometry, and write it.  Exit codes: 0 plan found, 2 invalid input, "
        "3 mission infeasible, 4 solver limit reached without a plan, 1 internal error.",
    )
    p.add_argument("scenario", help="scenario file (.yaml, .yml or .json)")
    p.add_argument("--spec", help="Boolean mission, overriding the scenario's 'spec'")
    p.add_argument("--out", metavar="PLAN.json", help="write the plan here ('-' for stdout)")
    p.add_argument("--plot", metavar="FILE", help="write a picture (.png, .svg or .pdf)")
    p.add_argument(
        "--decomposition",
        choices=METHODS,
        help="cell decomposition (default: the scenario's, else triangular)",
    )
    p.add_argument(
        "--cell-size",
        type=positive_float,
        metavar="L",
        help="rectangular: largest cell side; grid: the squares' side",
    )
    p.add_argument(
        "--smooth",
        choices=OBJECTIVES,
        default="midpoint",
        help="waypoint optimisation: slide each crossing along its shared edge to minimise "
        "the L1 (LP), squared L2 (QP), L-infinity (LP) or true Euclidean length "
        "(default midpoint: no optimisation)",
    )
    p.add_argument(
        "--radius",
        type=nonnegative_float,
        metavar="R",
        help="robot radius: obstacles grown and walls moved in by R for planning, crossings "
        "kept R from the edges' ends (default: the scenario's robot_radius, else 0)",
    )
    p.add_argument("--k", type=positive_int, help="fix the number of steps (default: automatic)")
    p.add_argument("--k-max", type=positive_int, help="cap for the automatic choice of k")
    p.add_argument(
        "--time-limit",
        type=positive_float,
        metavar="S",
        help="solver time limit in seconds, over the whole search",
    )
    p.add_argument("--mip-gap", type=nonnegative_float, metavar="G", help="relative MIP gap")
    p.add_argument("--threads", type=positive_int, help="solver threads")
    p.add_argument(
        "--lambda",
        dest="lam",
        type=nonnegative_float,
        default=1.0,
        help="weight of the travelled distance (default 1)",
    )
    p.add_argument(
        "--mu",
        type=nonnegative_float,
        default=1000.0,
        help="weight of the congestion b (default 1000)",
    )
    p.add_argument(
        "--formulation",
        choices=("crossings", "entries", "seed"),
        default="crossings",
        help="trajectory rows: 'crossings' (tightest, default), 'entries', or the seed's 'seed'",
    )
    p.add_argument(
        "--solver",
        choices=("highs", "scipy"),
        default="highs",
        help="MILP back-end (default highs)",
    )
    p.add_argument(
        "--collisions",
        choices=("soft", "hard"),
        default="soft",
        help="soft: the seed's congestion term (default); hard: at most one robot per cell at "
        "every step and no swaps (robots must start in different cells)",
    )
    p.add_argument("--stages", type=positive_int, help="hard collisions: fix the number of stages")
    p.add_argument("--quiet", "-q", action="store_true", help="no summary")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_LIMIT, EXIT_OK
    from petriplan.errors import InputError
    from petriplan.io.plan_json import plan_document, write_plan
    from petriplan.pipeline import plan_mission
    from petriplan.planners.boolean import BooleanOptions
    from petriplan.planners.plan import PlanStatus
    from petriplan.scenario import load_scenario
    from petriplan.solve.milp import SolveOptions

    check_output_path(args.out, "--out", (".json",))
    check_output_path(args.plot, "--plot", PLOT_SUFFIXES)
    say = Printer(to_stderr=args.out == "-", quiet=args.quiet)
    scenario = load_scenario(args.scenario)
    for w in scenario.warnings:
        say.warn(w)
    solver = SolveOptions(
        time_limit_s=args.time_limit,
        mip_rel_gap=args.mip_gap,
        threads=args.threads,
        backend=args.solver,
    )
    options = BooleanOptions(
        k=args.k,
        k_max=args.k_max,
        lam=args.lam,
        mu=args.mu,
        solver=solver,
        formulation=args.formulation,
    )
    hard = None
    if args.collisions == "hard":
        from petriplan.planners.hard import HardOptions

        hard = HardOptions(stages=args.stages, solver=solver)
    elif args.stages is not None:
        raise InputError("--stages applies to --collisions hard", field="--stages")
    result = plan_mission(
        scenario,
        args.spec,
        decomposition=args.decomposition,
        cell_size=args.cell_size,
        options=options,
        smooth=args.smooth,
        radius=args.radius,
        collisions=args.collisions,
        hard_options=hard,
    )
    plan = result.plan
    doc = plan_document(result)
    if args.out:
        write_plan(args.out, doc)
    if args.plot:
        title = f"{scenario.name}: {result.spec_text}"
        if scenario.dim == 3:
            from petriplan.viz.plot3d import plot_plan_3d

            plot_plan_3d(args.plot, scenario, result.paths, title=title)
        else:
            from petriplan.viz.plot2d import plot_plan

            plot_plan(args.plot, scenario, result.decomposition, result.paths, title=title)
    st = plan.stats
    d = result.decomposition
    say(
        f"scenario  {scenario.name} ({scenario.n_robots} robots, "
        f"{len(scenario.region_names)} regions)",
        f"cells     {d.n_cells} {d.method} cells, {result.model.n_transitions} transitions",
        f"mission   {result.spec_text}",
    )
    if "variables" in st:
        horizon = f"k = {st['k']}" if "k" in st else f"{st.get('stages', '?')} stage(s)"
        say(
            f"MILP      {horizon}: {st['variables']} variables ({st['integer_variables']} "
            f"integer, {st['binary_variables']} binary), {st['equalities']} equalities, "
            f"{st['inequalities']} inequalities"
        )
    if plan.status.has_plan:
        extra = []
        if "distance" in st:
            extra.append(f"distance {st['distance']:.4g}")
        if "congestion" in st:
            extra.append(f"congestion {st['congestion']}")
        if "synchronisations" in st:
            extra.append(f"{st['synchronisations']} synchronisations, makespan {st['makespan']}")
        say(
            f"solved    {st.get('solve_seconds', 0.0):.3f} s by "
            f"{st.get('solved_by', plan.method)}; objective "
            f"{st.get('objective', float('nan')):.4g} ({', '.join(extra)})",
            f"status    {plan.status.value}: {plan.message}",
            f"verified  {result.verdict.summary()}",
        )
        for rv in result.verdict.robots:
            say(
                f"  robot {rv.index}: length {rv.length:.3g}, visits "
                f"{', '.join(rv.visited) or '-'}; ends in {', '.join(rv.final) or '-'}"
            )
    else:
        say(f"status    {plan.status.value}: {plan.message}")
    if args.out and args.out != "-":
        say(f"wrote     {args.out}")
    if args.plot:
        say(f"wrote     {args.plot}")
    if plan.status.has_plan:
        return EXIT_OK
    return EXIT_INFEASIBLE if plan.status == PlanStatus.INFEASIBLE else EXIT_LIMIT
