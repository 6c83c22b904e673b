"""``petriplan mission``: plan a 3D mission and fly it through CRTP with the real cflib."""

from __future__ import annotations

import argparse
from typing import Any

from petriplan.cli.common import (
    Printer,
    add_task_option,
    check_output_path,
    positive_float,
    positive_int,
    robot_tasks,
)


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "mission",
        help="plan a 3D mission and fly it over CRTP with cflib (planner -> PC -> CRTP -> drones)",
        description="Plan a Boolean mission on a 3D scenario, serve one simulated Crazyflie per "
        "drone on 127.0.0.1 (or use drones already served, --uri), connect to all of them with "
        "Bitcraze's cflib, fly every drone through its waypoints with the high-level commander, "
        "log the positions over CRTP and judge the logged trajectories with the verifier.  "
        "Exit codes: 0 flown and verified, 3 infeasible or not met, 2 invalid input, 4 limit, "
        "5 a link failed (a drone nobody serves, a port in use), 130/143 interrupted "
        "(Ctrl-C/SIGTERM: servers closed at once; drones given with --uri are landed first).",
    )
    p.add_argument("scenario", help="3D scenario file")
    p.add_argument("--spec", help="Boolean mission, overriding the scenario's")
    add_task_option(p)
    p.add_argument(
        "--speed",
        type=positive_float,
        default=0.4,
        metavar="V",
        help="go-to speed, m/s (default 0.4)",
    )
    p.add_argument(
        "--uri",
        action="append",
        default=None,
        metavar="URI",
        help="fly an already served drone (repeat once per drone, in robot order), "
        "e.g. udp://127.0.0.1:19850; default: serve them here",
    )
    p.add_argument(
        "--port",
        type=int,
        default=0,
        help="first UDP port when serving here (default 0: free ports)",
    )
    p.add_argument(
        "--trajectories",
        action="store_true",
        help="upload each drone's timed path as a trajectory through cflib's memory API "
        "(poly4d, or the firmware's compressed format past 31 pieces) and start them all at "
        "once (instead of synchronised go-tos): drones served here with one broadcast "
        "start_trajectory (every drone in the same control step); --uri drones with one "
        "broadcast to --broadcast-uri, or without it one packet per link in a tight loop",
    )
    p.add_argument(
        "--broadcast-uri",
        default=None,
        metavar="URI",
        help="with --uri and --trajectories: the broadcast port of the drones' server "
        "(udp://HOST:PORT; petriplan crazyflie serve listens on its first port - 1, 19849)",
    )
    p.add_argument("--k", type=positive_int, help="fix the number of plan steps")
    p.add_argument(
        "--log-period",
        type=positive_int,
        default=20,
        metavar="MS",
        help="position log period, ms (multiple of 10, default 20)",
    )
    p.add_argument("--out", metavar="FILE.json", help="write the logged flight ('-': stdout)")
    p.add_argument("--plot", metavar="FILE", help="write a 3D picture (.png, .svg, .pdf)")
    p.add_argument("--quiet", "-q", action="store_true")
    p.set_defaults(func=run)


def _run_quietly(**kwargs: Any) -> Any:
    """``run_mission`` with cflib's own log output and thread tracebacks kept off stderr (the
    failure reaches the user as one error line; ``PETRIPLAN_DEBUG=1`` shows what cflib said)."""
    import os
    import sys

    from petriplan.crtp.client import cflib_output_captured
    from petriplan.pipeline.mission import run_mission

    with cflib_output_captured() as said:
        try:
            return run_mission(**kwargs)
        finally:
            if said and os.environ.get("PETRIPLAN_DEBUG"):
                print("\n".join(f"cflib: {line}" for line in said), file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_LIMIT, EXIT_OK
    from petriplan.errors import InputError
    from petriplan.io.mission_json import mission_document, write_mission
    from petriplan.pipeline.mission import CrtpMission
    from petriplan.planners.boolean import BooleanOptions
    from petriplan.planners.result import PlanStatus
    from petriplan.scenario import load_scenario

    check_output_path(args.out, "--out", (".json",))
    check_output_path(args.plot, "--plot", (".png", ".svg", ".pdf"))
    if not 0 <= args.port <= 65535:
        raise InputError(f"not a UDP port: {args.port}", field="--port")
    say = Printer(to_stderr=args.out == "-", quiet=args.quiet)
    scenario = load_scenario(args.scenario)
    result = _run_quietly(
        scenario=scenario,
        spec=args.spec,
        speed_mps=args.speed,
        uris=args.uri,
        base_port=args.port,
        plan_options=BooleanOptions(k=args.k),
        log_period_ms=args.log_period,
        tasks=robot_tasks(args, scenario),
        trajectories=args.trajectories,
        broadcast_uri=args.broadcast_uri,
    )
    if not isinstance(result, CrtpMission):
        say(f"status    {result.plan.status.value}: {result.plan.message}")
        return EXIT_INFEASIBLE if result.plan.status == PlanStatus.INFEASIBLE else EXIT_LIMIT
    if args.out:
        write_mission(args.out, mission_document(result))
    if args.plot:
        from petriplan.viz.plot3d import plot_plan_3d

        plot_plan_3d(
            args.plot,
            scenario,
            result.mission.paths,
            title=f"{scenario.name}: {result.mission.spec_text} (flown over CRTP)",
            flown=[lg[:, 1:] for lg in result.logged],
        )
    st = result.stats
    started = "one broadcast" if st.started_by_broadcast else "one packet per link"
    packed = f", {st.compressed_trajectories} compressed" if st.compressed_trajectories else ""
    flown = (
        f"{len(result.uris)} uploaded trajectories (started by {started}{packed})"
        if args.trajectories
        else f"{st.segments} synchronised go-tos"
    )
    say(
        f"plan      {result.mission.plan.message}",
        f"drones    {', '.join(result.uris)}",
        f"flight    {flown}, {st.flight_seconds:.1f} s; "
        f"min separation {st.min_separation_m:.3f} m; final errors "
        + ", ".join(f"{100 * e:.1f} cm" for e in st.final_error_m),
        f"verified  {result.verdict.summary()}",
    )
    if args.out and args.out != "-":
        say(f"wrote     {args.out}")
    if args.plot:
        say(f"wrote     {args.plot}")
    return EXIT_OK if result.verified else EXIT_INFEASIBLE
