"""``petriplan route``: take one robot from a point to a point through the cells (Dijkstra)."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING, Any

from petriplan.cli.choices import OBJECTIVES, ROUTE_COSTS
from petriplan.cli.common import (
    Printer,
    add_decomposition_options,
    check_output_path,
    nonnegative_float,
    positive_float,
)
from petriplan.cli.flags import flag_document

if TYPE_CHECKING:
    import numpy as np

    from petriplan.paths.robots import Tracking
    from petriplan.paths.route import Route
    from petriplan.scenario import Scenario

PLOT_SUFFIXES = (".png", ".svg", ".pdf")

#: what each route cost minimises, as the route's message says it
COST_MEANING = {
    "hops": "number of cells",
    "centroid": "centroid-to-centroid length",
    "edge-midpoint": "length through the shared edges' midpoints",
    "portals": "length through points sampled on the shared edges",
}


def _point(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, found {text!r}") from None


def add_parser(sub) -> None:
    p = sub.add_parser(
        "route",
        help="route one robot from a point to a point",
        description="Single-robot navigation: decompose the free space, find the cheapest cell "
        "sequence from --from to --to (Dijkstra), optimise the crossings, check the path on the "
        "geometry and write it as a one-robot plan file.  Exit codes: 0 route found, 2 invalid "
        "input, 3 the goal cannot be reached, 1 internal error.",
    )
    p.add_argument("scenario", help="scenario file (.yaml, .yml or .json)")
    p.add_argument(
        "--from",
        dest="start",
        nargs=2,
        type=_point,
        metavar=("X", "Y"),
        help="start point (default: the scenario's first robot)",
    )
    p.add_argument(
        "--to",
        dest="goal",
        nargs=2,
        type=_point,
        metavar=("X", "Y"),
        required=True,
        help="goal point",
    )
    add_decomposition_options(p)
    p.add_argument(
        "--cost",
        choices=ROUTE_COSTS,
        default="portals",
        help="graph cost: hops, centroid distance, centroid -> edge midpoint -> centroid, or "
        "distances between points on the shared edges (default portals)",
    )
    p.add_argument(
        "--smooth",
        choices=OBJECTIVES,
        default="midpoint",
        help="waypoint optimisation (default midpoint: none)",
    )
    p.add_argument(
        "--radius",
        type=nonnegative_float,
        metavar="R",
        help="robot radius (default: the scenario's robot_radius, else 0)",
    )
    p.add_argument("--out", metavar="PLAN.json", help="write the route as a plan ('-': stdout)")
    p.add_argument("--plot", metavar="FILE", help="write a picture (.png, .svg or .pdf)")
    p.add_argument(
        "--robot",
        choices=("unicycle", "car"),
        help="also drive a robot model along the path with pure pursuit",
    )
    p.add_argument(
        "--robot-plot", metavar="FILE", help="picture of the robot model's motion against the path"
    )
    p.add_argument(
        "--speed",
        type=positive_float,
        default=1.0,
        metavar="V",
        help="robot model: top speed in m/s (default 1)",
    )
    p.add_argument("--quiet", "-q", action="store_true", help="no summary")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """``petriplan route``: route, verify, write the plan and pictures, print the summary."""
    import numpy as np

    from petriplan.cli import EXIT_INFEASIBLE, EXIT_OK
    from petriplan.errors import InputError
    from petriplan.io.plan_json import write_plan
    from petriplan.paths.route import route_scenario
    from petriplan.scenario import load_scenario

    check_output_path(args.out, "--out", (".json",))
    check_output_path(args.plot, "--plot", PLOT_SUFFIXES)
    check_output_path(args.robot_plot, "--robot-plot", PLOT_SUFFIXES)
    if args.robot_plot and not args.robot:
        raise InputError("--robot-plot needs --robot unicycle|car", field="--robot-plot")
    say = Printer(to_stderr=args.out == "-", quiet=args.quiet)
    scenario = load_scenario(args.scenario)
    if scenario.dim != 2:
        raise InputError("routes are planned in 2D scenarios", source=args.scenario)
    for w in scenario.warnings:
        say.warn(w)
    start = np.array(args.start if args.start is not None else scenario.robots[0], dtype=float)
    goal = np.array(args.goal, dtype=float)
    result = route_scenario(
        scenario,
        start,
        goal,
        decomposition=args.decomposition,
        cell_size=args.cell_size,
        max_cells=args.max_cells,
        cost=args.cost,
        smooth=args.smooth,
        radius=args.radius,
    )
    verified = _verify(scenario, result, start)
    message = _message(args, result, start, goal)
    if args.out:
        doc = _plan_document(args, scenario, result, start, message, verified)
        write_plan(args.out, flag_document(doc))
    tracking = _track(args, result)
    _pictures(args, scenario, result, message, tracking)
    _summary(say, args, scenario, result, message, verified, tracking)
    return EXIT_OK if result.found else EXIT_INFEASIBLE


def _verify(scenario: Scenario, result: Route, start: np.ndarray) -> bool:
    """Whether the route's path was verified (False: no path); a path that fails verification
    is an internal error."""
    import dataclasses

    from petriplan.errors import InternalError
    from petriplan.spec.boolean import Const
    from petriplan.verify import verify_paths

    if result.trajectory is None:
        return False
    # one robot of the default type (a route ignores the scenario's team and its types)
    one = dataclasses.replace(
        scenario, robots=start[None, :], robot_names=("r0",), robot_types=("robot",)
    )
    verdict = verify_paths(one, Const(True), [result.trajectory.points])
    if not verdict.ok:
        raise InternalError("the route fails verification: " + "; ".join(verdict.problems))
    return True


def _message(args: argparse.Namespace, result: Route, start: np.ndarray, goal: np.ndarray) -> str:
    return f"route from ({start[0]:g}, {start[1]:g}) to ({goal[0]:g}, {goal[1]:g}): " + (
        f"{len(result.cells)} cells, length {result.length:.4g} (the cheapest cell sequence "
        f"by {COST_MEANING[args.cost]}, smoothed by {args.smooth}; not proven the shortest path)"
        if result.found
        else "the goal lies in another connected part of the free space"
    )


def _plan_document(
    args: argparse.Namespace,
    scenario: Scenario,
    result: Route,
    start: np.ndarray,
    message: str,
    verified: bool,
) -> Any:
    """The route as a one-robot plan file (JSON-ready)."""
    from petriplan.io.plan_json import FORMAT, jsonable
    from petriplan.paths.timing import timed_waypoints

    d = result.decomposition
    traj = result.trajectory
    robots = []
    if traj is not None:
        robots.append(
            {
                "start": start,
                "cells": result.cells,
                "path": traj.points,
                "steps": traj.steps,
                "timed": timed_waypoints([traj], 1.0)[0],
            }
        )
    smoothing = result.smoothing
    doc: dict[str, Any] = {
        "format": FORMAT,
        "status": result.status.value,
        "spec": "true",
        "scenario": scenario.name,
        "decomposition": {"method": d.method, "cells": d.n_cells, **d.parameters},
        "robots": robots,
        "stats": {
            "route_cost": args.cost,
            "graph_cost": result.graph_cost if result.found else None,
            "smooth": args.smooth,
            "length": result.length if result.found else None,
            "smooth_seconds": smoothing.seconds if smoothing is not None else None,
        },
        "message": message,
    }
    if result.found:
        doc["timing"] = {"law": "synchronised", "speed": 1.0}
    if verified:
        doc["verified"] = True
    return jsonable(doc)


def _track(args: argparse.Namespace, result: Route) -> Tracking | None:
    """The robot model driven along the path (``--robot``), or None."""
    from petriplan.paths.robots import CarLike, Unicycle, track

    if result.trajectory is None or not args.robot:
        return None
    model = (
        Unicycle(max_speed_mps=args.speed)
        if args.robot == "unicycle"
        else CarLike(max_speed_mps=args.speed)
    )
    return track(result.trajectory.points, model)


def _pictures(
    args: argparse.Namespace,
    scenario: Scenario,
    result: Route,
    message: str,
    tracking: Tracking | None,
) -> None:
    d = result.decomposition
    if args.plot and result.trajectory is not None:
        from petriplan.viz.plot2d import plot_plan

        plot_plan(
            args.plot, scenario, d, [result.trajectory.points], title=f"{scenario.name}: {message}"
        )
    if args.robot_plot and tracking is not None:
        from petriplan.viz.robots import plot_tracking

        plot_tracking(
            args.robot_plot,
            scenario,
            [tracking],
            decomposition=d,
            title=f"{scenario.name}: {tracking.model.name} following the route",
        )


def _summary(
    say: Printer,
    args: argparse.Namespace,
    scenario: Scenario,
    result: Route,
    message: str,
    verified: bool,
    tracking: Tracking | None,
) -> None:
    d = result.decomposition
    say(
        f"scenario  {scenario.name}",
        f"cells     {d.n_cells} {d.method} cells; cost {args.cost}, smoothing {args.smooth}",
        f"status    {result.status.value}: {message}",
    )
    if verified:
        say("verified  the path stays in free space")
    if tracking is not None:
        say(
            f"robot     {tracking.model.name}: {tracking.status.value} in "
            f"{tracking.t_s[-1]:.2f} s, largest distance to the path "
            f"{tracking.max_deviation_m:.3g}, final error {tracking.final_error_m:.3g}"
        )
    for name, target in (
        ("--out", args.out),
        ("--plot", args.plot),
        ("--robot-plot", args.robot_plot),
    ):
        if target and target != "-" and (result.found or name == "--out"):
            say(f"wrote     {target}")
