"""``petriplan movingai``: plan a MovingAI benchmark (``.map`` + ``.scen``) for a large team."""

from __future__ import annotations

import argparse
import time
from typing import TYPE_CHECKING, Any, NamedTuple

from petriplan.cli.choices import COLLISIONS, GRID_METHODS, TAPF_SOLVERS
from petriplan.cli.common import Printer, check_output_path, positive_float, positive_int

if TYPE_CHECKING:  # the parser must not import numpy
    import numpy as np

    from petriplan.io.movingai import GridMap, MovingAIScenario
    from petriplan.petri.conflicts import ConflictVerdict
    from petriplan.petri.grid import Grid
    from petriplan.planners.result import Plan


def add_parser(sub) -> None:
    p = sub.add_parser(
        "movingai",
        help="plan a MovingAI grid benchmark for a large team (unit-capacity cells)",
        description="Plan N robots from the starts of a MovingAI .scen file to its goals "
        "(anonymous: any robot may take any goal) on the .map's 4-neighbour grid of unit cells, "
        "with hard collision avoidance by default (at most one robot a cell, no swaps), and "
        "check the plan.  The plan file has one point per synchronised step for every robot, "
        "at cell centres (column + 0.5, row + 0.5; rows counted from the map's first line).  "
        "Exit codes: 0 plan found and checked, 2 invalid input, 3 infeasible, 4 limit reached "
        "without a plan, 1 internal error.",
    )
    p.add_argument("map", help="MovingAI .map file")
    p.add_argument("scen", help="MovingAI .scen file")
    p.add_argument("--agents", type=positive_int, metavar="N", help="number of robots")
    pick = p.add_mutually_exclusive_group()
    pick.add_argument(
        "--first",
        type=positive_int,
        nargs="?",
        const=0,
        metavar="N",
        help="take the first N agents of the file (the default; N defaults to --agents)",
    )
    pick.add_argument(
        "--seed",
        type=int,
        metavar="S",
        help="draw N distinct starts and N distinct goals from the file's at random (seeded), "
        "continuing among the map's free cells when the file has fewer",
    )
    p.add_argument(
        "--clauses",
        metavar="FILE.json",
        help="Boolean goals instead of the file's: a JSON list of clauses, each a list of [x, y] "
        "cells, some robot ending in each clause (the scenario gives only the starts)",
    )
    p.add_argument("--out", metavar="PLAN.json", help="write the plan here ('-' for stdout)")
    p.add_argument(
        "--time-limit",
        type=positive_float,
        metavar="S",
        help="wall-clock limit of the planner in seconds",
    )
    p.add_argument(
        "--collisions",
        choices=COLLISIONS,
        default="hard",
        help="hard (default): one robot a cell, no swaps; soft: the seed's MILP, "
        "whose congestion term only discourages sharing cells",
    )
    p.add_argument(
        "--method",
        choices=GRID_METHODS,
        default="stages",
        help="hard mode: stage-expanded flow (default; fewest synchronisations), "
        "time-expanded flow (shortest makespan, larger) or tswap (target swapping: fastest, "
        "anonymous goals only; docs/scale.md)",
    )
    p.add_argument(
        "--solver",
        choices=TAPF_SOLVERS,
        default="network",
        help="stage flow solver: min-cost flow (default) or HiGHS on the Petri-net LP",
    )
    p.add_argument(
        "--no-retime",
        action="store_true",
        help="keep the stage-by-stage schedule (robots synchronise only between "
        "stages) instead of moving every step as early as possible",
    )
    p.add_argument("--quiet", "-q", action="store_true", help="no summary")
    p.set_defaults(func=run)


def _count(args: argparse.Namespace) -> int:
    from petriplan.errors import InputError

    n = args.agents
    if args.first:
        if n is not None and n != args.first:
            raise InputError(f"--first {args.first} and --agents {n} disagree", field="--first")
        n = args.first
    if n is None:
        raise InputError("give the number of robots with --agents N", field="--agents")
    return n


def _soft_plan(grid: Grid, starts: np.ndarray, goals: np.ndarray, time_limit: float | None) -> Plan:
    """The seed's soft MILP on the grid: one region a goal, the mission 'every goal holds a
    robot at the end'; runs may share cells."""
    from petriplan.planners.boolean import BooleanOptions, plan_boolean
    from petriplan.solve import SolveOptions
    from petriplan.spec.boolean import And, Final

    regions = {f"G{i}": [int(c)] for i, c in enumerate(goals)}
    model = grid.team_model(starts, regions)
    spec = And(tuple(Final(name) for name in regions)) if len(regions) > 1 else Final("G0")
    options = BooleanOptions(solver=SolveOptions(time_limit_s=time_limit))
    return plan_boolean(model, spec, options)


def _unit_step_timed(path: np.ndarray) -> list[list[float]]:
    """Rows ``[t, x, y]`` of a grid path with one point per unit step (one cell side a time
    unit): the rows where the robot starts, stops or sets off again, and the last one; the
    trajectory is piecewise linear between them and the robot waits where two rows share a
    point."""
    import numpy as np

    p = np.asarray(path, dtype=float)
    k = len(p) - 1
    moved = np.any(p[1:] != p[:-1], axis=1)  # step i -> i+1 moves
    keep = np.zeros(k + 1, dtype=bool)
    keep[0] = keep[k] = True
    keep[1:] |= moved  # arrivals
    keep[:-1] |= moved  # departures
    idx = np.flatnonzero(keep)
    return [[float(i), float(p[i, 0]), float(p[i, 1])] for i in idx]


class _Inputs(NamedTuple):
    """What the command plans: the map, its cells, the agents and the goals."""

    n: int
    gmap: GridMap
    grid: Grid
    scen: MovingAIScenario
    starts: np.ndarray  # (N,) start cells
    goals: np.ndarray  # (N,) goal cells (anonymous)
    clauses: list[np.ndarray] | None  # goal clauses (cell sets) instead of the goals


class _Checked(NamedTuple):
    """The plan's robots as the plan file lists them, and the conflict check of their paths."""

    robots: list[dict[str, Any]]
    verdict: ConflictVerdict | None


def _read_inputs(args: argparse.Namespace) -> _Inputs:
    import numpy as np

    from petriplan.errors import InputError
    from petriplan.io.movingai import read_clauses, read_map, read_scen, select_agents
    from petriplan.petri.grid import Grid

    n = _count(args)
    gmap = read_map(args.map)
    scen = read_scen(args.scen, gmap)
    starts, goals = select_agents(scen, gmap, n, seed=args.seed)
    grid = Grid(gmap.free)
    clauses = None
    if args.clauses is not None:
        clauses = [np.unique(grid.cells_at(xy)) for xy in read_clauses(args.clauses, gmap)]
        if args.collisions == "soft":
            raise InputError(
                "--clauses plans with hard collision avoidance only", field="--collisions"
            )
    return _Inputs(n, gmap, grid, scen, starts, goals, clauses)


def _plan(args: argparse.Namespace, inp: _Inputs) -> Plan:
    from petriplan.planners.boolean.hard import peak_memory_mb
    from petriplan.planners.teams.tapf import TapfOptions, plan_tapf

    t0 = time.perf_counter()
    if args.collisions == "soft":
        plan = _soft_plan(inp.grid, inp.starts, inp.goals, args.time_limit)
        return _with_totals(plan, time.perf_counter() - t0, peak_memory_mb())
    if args.method == "tswap":
        return _swap_plan(args, inp)
    options = TapfOptions(
        method=args.method,
        solver=args.solver,
        time_limit_s=args.time_limit,
        compress=not args.no_retime,
    )
    model = inp.grid.team_model(inp.starts)
    if inp.clauses is None:
        return plan_tapf(model, inp.goals, options=options)
    return plan_tapf(model, clauses=inp.clauses, options=options)


def _swap_plan(args: argparse.Namespace, inp: _Inputs) -> Plan:
    """``--method tswap``, after refusing the flags it has no use for."""
    from petriplan.errors import InputError
    from petriplan.planners.teams.swap import plan_swap

    unused = {
        "--clauses": args.clauses is not None,
        "--solver": args.solver != "network",
        "--no-retime": args.no_retime,
        "--time-limit": args.time_limit is not None,
    }
    for flag, given in unused.items():
        if given:
            raise InputError(
                f"{flag} does not apply to --method tswap (anonymous goals, no solver, no "
                "limit: it always finishes)",
                field=flag,
            )
    model = inp.grid.team_model(inp.starts)
    return plan_swap(model, inp.goals, coords=inp.grid.rows_cols)


def _with_totals(plan: Plan, seconds: float, peak_mb: float) -> Plan:
    """The soft plan with the makespan (its horizon), the command's time and the peak memory
    in its statistics, where the planner left them out."""
    from dataclasses import replace

    from petriplan.planners.result import PlanMetrics, PlanStats

    st: PlanStats = plan.stats
    metrics = st.metrics or PlanMetrics()
    if metrics.makespan is None:
        metrics = replace(metrics, makespan=plan.k)
    st = replace(
        st,
        metrics=metrics,
        seconds=seconds if st.seconds is None else st.seconds,
        peak_memory_mb=peak_mb if st.peak_memory_mb is None else st.peak_memory_mb,
    )
    return replace(plan, stats=st)


def _check(inp: _Inputs, plan: Plan) -> _Checked:
    """The plan's paths at the cell centres, checked on the grid."""
    import numpy as np

    from petriplan.petri.conflicts import check_grid_paths

    if not plan.has_plan or plan.runs is None:
        return _Checked([], None)
    centres = inp.grid.centres
    paths = centres[plan.runs]  # (N, k+1, 2)
    rc = inp.grid.rows_cols

    def xy(cells: np.ndarray) -> np.ndarray:
        return np.stack([rc[cells, 1], rc[cells, 0]], axis=1)

    verdict = check_grid_paths(
        inp.grid.free,
        paths,
        starts_xy=xy(inp.starts),
        goals_xy=None if inp.clauses is not None else xy(inp.goals),
        goal_clauses_xy=None if inp.clauses is None else [xy(c) for c in inp.clauses],
    )
    robots = [
        {
            "start": centres[inp.starts[r]].tolist(),
            "goal": centres[plan.runs[r, -1]].tolist(),
            "cells": plan.runs[r].tolist(),
            "path": paths[r].tolist(),
            "timed": _unit_step_timed(paths[r]),
        }
        for r in range(inp.n)
    ]
    return _Checked(robots, verdict)


def _document(
    args: argparse.Namespace, inp: _Inputs, plan: Plan, checked: _Checked
) -> dict[str, Any]:
    from petriplan.io.plan_json import FORMAT, stats_document

    verdict = checked.verdict
    stats = stats_document(plan.stats)
    if verdict is not None:
        stats["conflict_check"] = {
            "ok": verdict.ok,
            "counts": verdict.counts,
            "summary": verdict.summary(),
        }
    doc: dict[str, Any] = {
        "format": FORMAT,
        "status": plan.status.value,
        "spec": None,
        "goals": "anonymous" if inp.clauses is None else "clauses",
        "scenario": inp.scen.source,
        "method": plan.method,
        "collisions": args.collisions,
        "decomposition": {
            "method": "movingai-grid",
            "map": inp.gmap.name,
            "cells": inp.grid.n_cells,
            "width": inp.grid.width,
            "height": inp.grid.height,
            "neighbourhood": 4,
        },
        "agents": {
            "count": inp.n,
            "selection": _selection(args),
            "seed": args.seed,
        },
        "robots": checked.robots,
        "stats": stats,
        "message": plan.message,
    }
    if plan.has_plan:
        doc["timing"] = {"law": "unit steps", "speed": 1.0}
    if verdict is not None:
        doc["verified"] = bool(verdict.ok)
    return doc


def _selection(args: argparse.Namespace) -> str:
    return "first" if args.seed is None else "seeded draw"


def _summary(
    say: Printer, args: argparse.Namespace, inp: _Inputs, plan: Plan, checked: _Checked
) -> None:
    g = inp.grid
    say(
        f"map       {inp.gmap.name}: {g.width} x {g.height}, {g.n_cells} free cells",
        f"agents    {inp.n} ({_selection(args)}) from {inp.scen.source}",
        f"status    {plan.status.value} ({plan.method}): {plan.message}",
    )
    if checked.verdict is not None:
        from petriplan.planners.teams.stats import TapfStats

        st = plan.stats
        if isinstance(st, TapfStats) and st.stages is not None:
            syncs = st.stages if st.synchronisations is None else st.synchronisations
            say(f"stages    {st.stages} ({syncs} synchronisations when executed stage by stage)")
        say(_plan_line(plan), f"check     {checked.verdict.summary()}")
    if args.out and args.out != "-":
        say(f"wrote     {args.out}")


def _plan_line(plan: Plan) -> str:
    """The summary's line of the plan's makespan, moves, time and peak memory."""
    from petriplan.planners.result import PlanMetrics, PlanStats

    st: PlanStats = plan.stats
    m = st.metrics or PlanMetrics()
    steps = m.makespan if m.makespan is not None else plan.k or 0
    return (
        f"plan      {int(steps)} steps, {int(m.moves or 0)} moves; {st.seconds or 0.0:.2f} s, "
        f"peak memory {st.peak_memory_mb or 0.0:.0f} MiB"
    )


def _exit_code(say: Printer, args: argparse.Namespace, plan: Plan, checked: _Checked) -> int:
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_INTERNAL, EXIT_LIMIT, EXIT_OK
    from petriplan.planners.result import PlanStatus

    verdict = checked.verdict
    if plan.status == PlanStatus.INFEASIBLE:
        return EXIT_INFEASIBLE
    if verdict is None:
        return EXIT_LIMIT
    if not verdict.ok:
        if args.collisions == "soft":
            say.warn(
                "soft collisions: the seed's congestion term does not forbid shared "
                f"cells or swaps ({verdict.summary(3)})"
            )
            return EXIT_OK
        return EXIT_INTERNAL
    return EXIT_OK


def run(args: argparse.Namespace) -> int:
    from petriplan.cli.flags import flag_document
    from petriplan.io.plan_json import jsonable, write_plan

    check_output_path(args.out, "--out", (".json",))
    say = Printer(to_stderr=args.out == "-", quiet=args.quiet)
    inp = _read_inputs(args)
    plan = _plan(args, inp)
    checked = _check(inp, plan)
    if args.out:
        write_plan(args.out, flag_document(jsonable(_document(args, inp, plan, checked))))
    _summary(say, args, inp, plan, checked)
    return _exit_code(say, args, plan, checked)
