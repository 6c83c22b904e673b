"""``petriplan plan``: plan a Boolean or temporal mission, write the plan and a picture."""

from __future__ import annotations

import argparse
from typing import Any

from petriplan.cli.choices import (
    COLLISIONS,
    DEFAULT_LAMBDA,
    DEFAULT_MAX_STATES,
    DEFAULT_MAX_VARIABLES,
    DEFAULT_MU,
    DEFAULT_TEMPORAL_MAX_VARIABLES,
    FORMULATIONS,
    OBJECTIVES,
    PLANNERS,
    SOLVER_BACKENDS,
)
from petriplan.cli.common import (
    Printer,
    add_decomposition_options,
    add_task_option,
    check_output_path,
    nonnegative_float,
    positive_float,
    positive_int,
    refuse,
    robot_tasks,
)
from petriplan.cli.flags import flag_document

PLOT_SUFFIXES = (".png", ".svg", ".pdf")
#: the summary has one line per robot up to this team size, then a line for the whole team
ROBOT_LINES = 20


def add_parser(sub) -> None:
    p = sub.add_parser(
        "plan",
        help="plan a mission for a robot team",
        description="Plan a Boolean mission (--spec, or the scenario's) or a temporal one "
        "(--ltl, --regex, --omega-regex, --buchi; docs/ltl.md), a time-bounded one (--mitl; "
        "docs/mitl.md) or an existential CTL / CTL* one (--ctl, --ctlstar; docs/ctl.md) on the "
        "team's Petri net (MILP on HiGHS), "
        "verify the plan on the geometry, and write it.  Exit codes: 0 plan found, 2 invalid "
        "input, 3 mission infeasible, 4 solver limit reached without a plan, 1 internal error.",
    )
    _add_mission_arguments(p)
    _add_output_arguments(p)
    _add_horizon_arguments(p)
    _add_model_arguments(p)
    p.add_argument("--quiet", "-q", action="store_true", help="no summary")
    p.set_defaults(func=run)


def _add_mission_arguments(p: argparse.ArgumentParser) -> None:
    """The scenario, the mission (Boolean or temporal), the temporal planner and the speed."""
    p.add_argument("scenario", help="scenario file (.yaml, .yml or .json)")
    mission = p.add_mutually_exclusive_group()
    mission.add_argument("--spec", help="Boolean mission, overriding the scenario's 'spec'")
    mission.add_argument(
        "--ltl",
        metavar="FORMULA",
        help="LTL mission in Spot syntax, e.g. 'F (A & F B) & G !C' (needs petriplan[ltl])",
    )
    mission.add_argument(
        "--regex",
        metavar="EXPR",
        help="regular expression over regions, e.g. '.* ; A ; [!C]* ; B' (docs/ltl.md)",
    )
    mission.add_argument("--buchi", metavar="FILE.hoa", help="Büchi automaton in HOA format")
    mission.add_argument(
        "--omega-regex",
        metavar="EXPR",
        help="omega-regular expression over regions, e.g. '[!Y2]* ; Y1 ; ([Y3 | Y4] ; [!Y2]*)^w' "
        "(docs/ltl.md)",
    )
    mission.add_argument(
        "--mitl",
        metavar="FORMULA",
        help="time-bounded mission (MITL, seconds), e.g. 'F[0,60] Depot & G[0,300] !Y2' "
        "(docs/mitl.md)",
    )
    mission.add_argument(
        "--ctl",
        metavar="FORMULA",
        help="existential CTL mission, e.g. 'E[!Y2 U Y1]': plan a witness run (docs/ctl.md; "
        "petriplan check model-checks any CTL formula)",
    )
    mission.add_argument(
        "--ctlstar",
        metavar="FORMULA",
        help="existential CTL* mission, e.g. 'E (F G Y1)': plan a witness run (docs/ctl.md)",
    )
    add_task_option(p)
    p.add_argument(
        "--planner",
        choices=PLANNERS,
        help="temporal missions: the Petri-net planner (default) or the transition-system "
        "x Büchi product baseline",
    )
    p.add_argument(
        "--dt",
        type=positive_float,
        metavar="S",
        help="--mitl: the planner's time step in seconds (default: docs/mitl.md)",
    )
    p.add_argument(
        "--speed",
        type=positive_float,
        default=1.0,
        metavar="V",
        help="robot speed for the plan's 'timed' trajectories (units per second, default 1)",
    )


def _add_output_arguments(p: argparse.ArgumentParser) -> None:
    """The files written, the cells, and the waypoints."""
    p.add_argument("--out", metavar="PLAN.json", help="write the plan here ('-' for stdout)")
    p.add_argument("--plot", metavar="FILE", help="write a picture (.png, .svg or .pdf)")
    add_decomposition_options(p)
    p.add_argument(
        "--smooth",
        choices=OBJECTIVES,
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


def _add_horizon_arguments(p: argparse.ArgumentParser) -> None:
    """The horizon and the solver's limits."""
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


def _add_model_arguments(p: argparse.ArgumentParser) -> None:
    """The objective, the formulation, the back-end, collisions and the size caps.  None of
    them has a default here (the library's options hold them), so that a flag given where it
    does nothing (--collisions hard, --planner product) is refused instead of ignored."""
    p.add_argument(
        "--lambda",
        dest="lam",
        type=nonnegative_float,
        help=f"weight of the travelled distance (default {DEFAULT_LAMBDA:g})",
    )
    p.add_argument(
        "--mu",
        type=nonnegative_float,
        help=f"weight of the congestion b (default {DEFAULT_MU:g})",
    )
    p.add_argument(
        "--formulation",
        choices=FORMULATIONS,
        help="trajectory rows: 'crossings' (tightest, default), 'entries', or the seed's 'seed'",
    )
    p.add_argument(
        "--solver",
        choices=SOLVER_BACKENDS,
        help="MILP back-end (default highs)",
    )
    p.add_argument(
        "--collisions",
        choices=COLLISIONS,
        help="soft: the seed's congestion term (default); hard: at most one robot per cell at "
        "every step and no swaps (robots must start in different cells)",
    )
    p.add_argument("--stages", type=positive_int, help="hard collisions: fix the number of stages")
    p.add_argument(
        "--max-variables",
        type=positive_int,
        metavar="N",
        help=f"never build a MILP of more than N variables (default {DEFAULT_MAX_VARIABLES:,}; "
        f"temporal missions {DEFAULT_TEMPORAL_MAX_VARIABLES:,}): a larger horizon is a limit "
        "(exit 4), not an out-of-memory",
    )
    p.add_argument(
        "--max-states",
        type=positive_int,
        metavar="N",
        help=f"--planner product: stop at N product states (default {DEFAULT_MAX_STATES:,})",
    )


def run(args: argparse.Namespace) -> int:
    """``petriplan plan``: check the outputs, load the scenario, plan the mission."""
    from petriplan.errors import InputError
    from petriplan.scenario import load_scenario

    check_output_path(args.out, "--out", (".json",))
    if args.plot == "-":
        raise InputError(
            f"--plot writes a file, not stdout: give a path ending in {', '.join(PLOT_SUFFIXES)}",
            field="--plot",
        )
    check_output_path(args.plot, "--plot", PLOT_SUFFIXES)
    say = Printer(to_stderr=args.out == "-", quiet=args.quiet)
    scenario = load_scenario(args.scenario)
    for w in scenario.warnings:
        say.warn(w)
    if args.solver == "scipy":
        refuse(args, {"threads": "--threads"}, "applies to --solver highs (scipy's milp is serial)")
    solver = solver_options(args, None if args.quiet else _progress_printer())
    if args.mitl is not None:
        from petriplan.cli.mitl import run_mitl

        return run_mitl(args, scenario, solver, say)
    if args.ctl is not None or args.ctlstar is not None:
        refuse(args, {"dt": "--dt"}, "applies to --mitl")
        from petriplan.cli.check import run_plan

        return run_plan(args, scenario, solver, say)
    return _run_planned(args, scenario, solver, say)


def solver_options(args: argparse.Namespace, progress: Any = None, **extra: Any) -> Any:
    """The :class:`~petriplan.solve.SolveOptions` of ``plan``'s flags (``--time-limit``,
    ``--mip-gap``, ``--threads``, ``--solver``), reporting to ``progress``; ``extra`` are more
    fields (the studio's ``progress_interval_s``)."""
    from petriplan.solve import SolveOptions

    return SolveOptions(
        time_limit_s=args.time_limit,
        mip_rel_gap=args.mip_gap,
        threads=args.threads,
        progress=progress,
        **_given(backend=args.solver),
        **extra,
    )


def plan_result(args: argparse.Namespace, scenario: Any, solver: Any) -> Any:
    """The verified result of ``plan``'s Boolean or temporal mission (``--spec``, ``--ltl``,
    ``--regex``, ``--omega-regex``, ``--buchi``) with the flags' options and refusals: a
    ``MissionResult`` or an ``LtlMissionResult``, written and printed by nobody (the studio
    calls this; the command line's own run does the same, then writes and prints)."""
    refuse(args, {"dt": "--dt"}, "applies to --mitl")
    temporal = (args.ltl, args.regex, args.buchi, args.omega_regex)
    if any(x is not None for x in temporal):
        return _temporal_result(args, scenario, solver)
    return _boolean_result(args, scenario, solver)


def plan_file_document(args: argparse.Namespace, result: Any) -> dict:
    """The plan file ``--out`` writes for ``result`` (:func:`plan_result`'s)."""
    from petriplan.pipeline.boolean import MissionResult

    if isinstance(result, MissionResult):
        from petriplan.io.plan_json import plan_document

        return flag_document(plan_document(result, speed=args.speed))
    from petriplan.pipeline.temporal import ltl_plan_document

    return flag_document(ltl_plan_document(result))


def summary_of(scenario: Any, result: Any) -> list[str]:
    """The lines ``plan`` prints for ``result`` (:func:`plan_result`'s), the files aside."""
    from petriplan.pipeline.boolean import MissionResult

    if isinstance(result, MissionResult):
        return [
            *_model_lines(scenario, result),
            f"mission   {result.spec_text}",
            *_boolean_lines(result),
        ]
    from petriplan.pipeline.temporal import summary_lines

    return [*_model_lines(scenario, result), *summary_lines(result)]


def _given(**options: Any) -> dict[str, Any]:
    """The options given on the command line (the others keep the library's defaults)."""
    return {name: v for name, v in options.items() if v is not None}


def _boolean_options(args: argparse.Namespace, solver: Any) -> tuple[Any, Any]:
    """The Boolean planners' options (soft, and hard when ``--collisions hard``), after
    refusing the flags that do nothing for them."""
    from petriplan.errors import InputError
    from petriplan.planners.boolean import BooleanOptions

    if args.planner not in (None, "petri"):
        raise InputError(
            "--planner applies to temporal missions (--ltl, --regex, --buchi)", field="--planner"
        )
    refuse(args, {"max_states": "--max-states"}, "applies to --planner product")
    hard = None
    if args.collisions == "hard":
        from petriplan.planners.boolean.hard import HardOptions

        refuse(
            args,
            {"k": "--k", "k_max": "--k-max", "lam": "--lambda", "mu": "--mu"},
            "applies to --collisions soft: hard-collision plans are made of stages (--stages) "
            "and minimise the travelled distance alone",
        )
        refuse(args, {"formulation": "--formulation"}, "applies to --collisions soft")
        hard = HardOptions(stages=args.stages, solver=solver, **_size_cap(args))
    else:
        refuse(args, {"stages": "--stages"}, "applies to --collisions hard")
    options = BooleanOptions(
        k=args.k,
        k_max=args.k_max,
        solver=solver,
        **_given(lam=args.lam, mu=args.mu, formulation=args.formulation),
        **_size_cap(args),
    )
    return options, hard


def _run_planned(args: argparse.Namespace, scenario, solver, say) -> int:
    """A Boolean or temporal mission (:func:`plan_result`): plan, verify, write, summarise."""
    from petriplan.io.plan_json import write_plan

    result = plan_result(args, scenario, solver)
    if args.out:
        write_plan(args.out, plan_file_document(args, result))
    if args.plot:
        plot_result(args.plot, scenario, result)
    say(*summary_of(scenario, result))
    return _finish(args, result.plan, say)


def _boolean_result(args: argparse.Namespace, scenario, solver):
    """A Boolean mission planned and verified with the flags' options."""
    from petriplan.pipeline import plan_mission

    options, hard = _boolean_options(args, solver)
    return plan_mission(
        scenario,
        args.spec,
        tasks=robot_tasks(args, scenario),
        decomposition=args.decomposition,
        cell_size=args.cell_size,
        max_cells=args.max_cells,
        options=options,
        radius=args.radius,
        hard_options=hard,
        **_given(smooth=args.smooth, collisions=args.collisions),
    )


def _boolean_lines(result) -> list[str]:
    """The summary of a Boolean plan: the MILP's size, how it was solved, the verdict."""
    from petriplan.planners.boolean.stats import HardStats
    from petriplan.planners.result import PlanMetrics

    plan = result.plan
    st = plan.stats
    hard = st if isinstance(st, HardStats) else None
    lines = []
    if st.milp is not None:
        stages = "?" if hard is None or hard.stages is None else hard.stages
        horizon = f"k = {st.k}" if st.k is not None else f"{stages} stage(s)"
        size = st.milp
        lines.append(
            f"MILP      {horizon}: {size.variables} variables ({size.integer_variables} "
            f"integer, {size.binary_variables} binary), {size.equalities} equalities, "
            f"{size.inequalities} inequalities"
        )
    if not plan.status.has_plan:
        return [*lines, f"status    {plan.status.value}: {plan.message}"]
    verdict = result.verdict
    if verdict is None:
        from petriplan.errors import InternalError

        raise InternalError("a plan without its verdict")
    metrics = st.metrics or PlanMetrics()
    extra = []
    if metrics.distance is not None:
        extra.append(f"distance {metrics.distance:.4g}")
    if metrics.congestion is not None:
        extra.append(f"congestion {metrics.congestion}")
    if hard is not None and hard.synchronisations is not None:
        extra.append(f"{hard.synchronisations} synchronisations, makespan {metrics.makespan}")
    objective = float("nan") if metrics.objective is None else metrics.objective
    lines += [
        f"solved    {st.solve_seconds or 0.0:.3f} s by "
        f"{st.solved_by or plan.method}; objective {objective:.4g} ({', '.join(extra)})",
        f"status    {plan.status.value}: {plan.message}",
        f"verified  {verdict.summary()}",
    ]
    if result.path_stats is not None:
        lines.append(_paths_line(result.path_stats))
    return [*lines, *_robot_lines(verdict.robots, result.scenario)]


def _size_cap(args: argparse.Namespace) -> dict:
    """``max_variables`` for the planner's options when ``--max-variables`` was given."""
    return {} if args.max_variables is None else {"max_variables": args.max_variables}


def _progress_printer():
    """A :class:`~petriplan.solve.SolveOptions` progress callback: one line on stderr for
    each report of a long solve (HiGHS reports every 2 s, so short solves print nothing)."""
    import sys

    def show(p) -> None:
        parts = [f"{p.seconds:.0f} s"]
        if p.incumbent is not None:
            parts.append(f"best {p.incumbent:.6g}")
        if p.bound is not None:
            parts.append(f"bound {p.bound:.6g}")
        if p.gap is not None and p.incumbent is not None:
            parts.append(f"gap {100 * p.gap:.2f}%")
        what = f" {p.label}" if p.label else ""
        print(f"solving  {what}: {', '.join(parts)}", file=sys.stderr, flush=True)

    return show


def _paths_line(ps: dict) -> str:
    """The paths' length against the plan's distance, and who stays put."""
    return (
        f"paths     total length {ps['path_length']:.4g}; the plan's distance "
        f"{ps['plan_distance']:.4g} runs centroid -> edge midpoint -> centroid, the paths "
        f"start -> crossings -> end ({ps['start_end_offset']:.3g} between starts/ends and "
        f"centroids); {ps['moving_robots']} robot(s) move, {ps['idle_robots']} stay put"
    )


def _robot_lines(robots, scenario=None) -> list[str]:
    """One line per robot for small teams; counts by final region for large ones.  A team with
    names or types of its own (``scenario``'s) names every robot: ``robot g1 (ground)``."""
    team = _team(scenario, len(robots))
    if len(robots) <= ROBOT_LINES:
        return [
            f"  robot {_robot_name(rv.index, team)}: length {rv.length:.3g}, visits "
            f"{', '.join(rv.visited) or '-'}; ends in {', '.join(rv.final) or '-'}"
            for rv in robots
        ]
    from collections import Counter

    ends = Counter(", ".join(rv.final) or "no region" for rv in robots)
    lengths = [rv.length for rv in robots]
    where = "; ".join(f"{n} in {name}" for name, n in sorted(ends.items()))
    kinds = "" if team is None else f" ({_type_counts(team[1])})"
    return [
        f"  {len(robots)} robots{kinds}: length {min(lengths):.3g} to {max(lengths):.3g} "
        f"(total {sum(lengths):.4g}); they end {where} (the plan file has every robot)"
    ]


def _team(scenario, n: int) -> tuple[tuple[str, ...], tuple[str, ...]] | None:
    """The names and types of ``scenario``'s ``n`` robots, None for a team of the defaults
    (``r0, r1, ...`` of type ``robot``) or when the scenario does not say."""
    from petriplan.scenario import DEFAULT_TYPE

    names = tuple(getattr(scenario, "robot_names", ()))
    types = tuple(getattr(scenario, "robot_types", ()))
    if len(names) != n or len(types) != n:
        return None
    default = all(nm == f"r{i}" for i, nm in enumerate(names)) and set(types) <= {DEFAULT_TYPE}
    return None if default else (names, types)


def _robot_name(index: int, team: tuple[tuple[str, ...], tuple[str, ...]] | None) -> str:
    """``0`` for a team of the defaults, else ``g1 (ground)``."""
    if team is None:
        return str(index)
    return f"{team[0][index]} ({team[1][index]})"


def _type_counts(types: tuple[str, ...]) -> str:
    """``3 ground, 1 drone``: the robots of every type, in the team's order."""
    from collections import Counter

    return ", ".join(f"{n} {t}" for t, n in Counter(types).items())


def _plot_title(result, plan) -> str:
    """The picture's title: the mission, and the status when there is no plan."""
    if plan.status.has_plan:
        return result.spec_text
    return f"{result.spec_text} ({plan.status.value}: no plan, starts only)"


def _model_lines(scenario, result) -> tuple[str, str]:
    """The summary's first lines: the scenario (a named team: its types) and its cells (a
    coloured net: its token classes, places and transitions)."""
    d = result.decomposition
    model = result.model
    team = _team(scenario, scenario.n_robots)
    kinds = "" if team is None else f": {_type_counts(team[1])};"
    cells = f"cells     {d.n_cells} {d.method} cells, {model.n_transitions} transitions"
    if getattr(model, "coloured", False):
        classes = model.class_names
        cells = (
            f"cells     {d.n_cells} {d.method} cells; coloured net of {len(classes)} token "
            f"class{'es' if len(classes) != 1 else ''} ({', '.join(classes)}): "
            f"{model.n_places} places, {model.n_transitions} transitions"
        )
    return (
        f"scenario  {scenario.name} ({scenario.n_robots} robots{kinds or ','} "
        f"{len(scenario.region_names)} regions)",
        cells,
    )


def _finish(args: argparse.Namespace, plan, say) -> int:
    """Name the files written; the exit code of the plan's status."""
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_LIMIT, EXIT_OK
    from petriplan.planners.result import PlanStatus

    if args.out and args.out != "-":
        say(f"wrote     {args.out}")
    if args.plot:
        say(f"wrote     {args.plot}")
    if plan.status.has_plan:
        return EXIT_OK
    return EXIT_INFEASIBLE if plan.status == PlanStatus.INFEASIBLE else EXIT_LIMIT


def plot_result(target: Any, scenario: Any, result: Any) -> None:
    """Write ``--plot``'s picture of ``result`` (:func:`plan_result`'s) to ``target``."""
    _plot(
        target,
        scenario,
        result.decomposition,
        result.paths,
        _plot_title(result, result.plan),
        cycles=getattr(result, "cycle_paths", None),
    )


def _plot(target, scenario, decomposition, paths, mission: str, cycles=None) -> None:
    """Draw the plan (``paths`` ``None``: the starts only; ``cycles``: a lasso's suffix)."""
    title = f"{scenario.name}: {mission}"
    if scenario.dim == 3:
        from petriplan.viz.plot3d import plot_plan_3d

        plot_plan_3d(target, scenario, paths, title=title, cycles=cycles)
    else:
        from petriplan.viz.plot2d import plot_plan

        plot_plan(target, scenario, decomposition, paths, title=title, cycles=cycles)


def _temporal_result(args: argparse.Namespace, scenario, solver):
    """A temporal mission planned and verified with the flags' options and refusals."""
    from petriplan.errors import InputError
    from petriplan.pipeline.temporal import plan_temporal

    refuse(
        args,
        {"stages": "--stages", "formulation": "--formulation"},
        "applies to Boolean missions",
    )
    if args.planner == "product":
        refuse(args, {"max_variables": "--max-variables"}, "applies to the Petri-net planner")
    else:
        refuse(args, {"max_states": "--max-states"}, "applies to --planner product")
    if args.smooth not in (None, "midpoint"):
        raise InputError(
            "--smooth applies to Boolean missions (temporal plans follow the cells' centroids "
            "and the shared edges' midpoints)",
            field="--smooth",
        )
    if args.planner == "product":
        refuse(
            args,
            {"lam": "--lambda", "mu": "--mu", "mip_gap": "--mip-gap", "threads": "--threads"},
            "applies to the Petri-net planner (the product planner is a shortest-path search "
            "on the travelled distance, with no MILP)",
        )
        if args.solver not in (None, "highs"):
            raise InputError("--solver applies to the Petri-net planner", field="--solver")
    return plan_temporal(
        scenario,
        ltl=args.ltl,
        regex=args.regex,
        buchi=args.buchi,
        **_given(omega_regex=args.omega_regex),
        collisions=args.collisions,
        k=args.k,
        k_max=args.k_max,
        time_limit_s=args.time_limit,
        lam=args.lam,
        mu=args.mu,
        solver=solver,
        decomposition=args.decomposition,
        cell_size=args.cell_size,
        max_cells=args.max_cells,
        max_variables=args.max_variables,
        max_states=args.max_states,
        radius=args.radius,
        speed=args.speed,
        tasks=robot_tasks(args, scenario),
        **_given(planner=args.planner),
    )
