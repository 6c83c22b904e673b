"""``petriplan fly``: plan a 3D mission and fly it on simulated Crazyflie 2.0 drones."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import Any

from petriplan.cli.common import (
    Printer,
    add_task_option,
    check_output_path,
    nonnegative_float,
    positive_float,
    positive_int,
    robot_tasks,
)


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "fly",
        help="plan a 3D mission and fly it in the drone simulator",
        description="Plan a Boolean mission on a 3D scenario, turn every drone's waypoints into "
        "a reference synchronised at every marking of the plan, fly all drones together with "
        "the firmware-like cascaded PID controller, and judge the flown trajectories with the "
        "verifier.  Exit codes: 0 flown and verified, 3 mission infeasible or the flight does "
        "not meet it, 2 invalid input, 4 solver limit.",
    )
    p.add_argument("scenario", help="3D scenario file")
    p.add_argument("--spec", help="Boolean mission, overriding the scenario's")
    add_task_option(p)
    p.add_argument(
        "--speed",
        type=positive_float,
        default=0.3,
        metavar="V",
        help="peak speed on every leg, m/s (default 0.3)",
    )
    p.add_argument("--out", metavar="FLIGHT.json", help="write the flight here ('-': stdout)")
    p.add_argument("--plot", metavar="FILE", help="write a 3D picture (.png, .svg, .pdf)")
    p.add_argument("--decomposition", choices=("triangular", "rectangular"))
    p.add_argument("--k", type=positive_int, help="fix the number of steps")
    p.add_argument("--time-limit", type=positive_float, metavar="S", help="planner time limit")
    p.add_argument(
        "--settle",
        type=nonnegative_float,
        default=3.0,
        metavar="S",
        help="hover at the end for this long, s (default 3)",
    )
    p.add_argument(
        "--max-duration",
        type=positive_float,
        default=3600.0,
        metavar="S",
        help="refuse flights longer than this in simulated time (reference + settle), s "
        "(default 3600)",
    )
    p.add_argument(
        "--delay",
        type=nonnegative_float,
        default=0.0,
        metavar="S",
        help="position feedback delay, s (default 0)",
    )
    p.add_argument(
        "--noise",
        type=nonnegative_float,
        default=0.0,
        metavar="M",
        help="position feedback noise (std), m (default 0)",
    )
    p.add_argument("--seed", type=int, default=0, help="noise seed")
    p.add_argument(
        "--no-lead", action="store_true", help="send the reference as it is (no v/Kp lead)"
    )
    p.add_argument("--quiet", "-q", action="store_true", help="no progress, no summary")
    p.set_defaults(func=run)


class _LazyProgress:
    """The flight's ``progress(simulated_s, total_s)``: its clock starts with the flight, not
    with the planning before it (so only flights longer than 2 s of wall clock report)."""

    def __init__(self, say: Printer) -> None:
        self.say = say
        self.report: Callable[[float, float], None] | None = None

    def __call__(self, done: float, total: float) -> None:
        if self.report is None:
            self.report = self.say.progress("simulated")
        self.report(done, total)


def _m(value: float | None) -> str:
    return "-" if value is None else f"{value:.3f} m"


def run(args: argparse.Namespace) -> int:
    from petriplan.cli import EXIT_INFEASIBLE, EXIT_LIMIT, EXIT_OK
    from petriplan.io.flight_json import flight_document, write_flight
    from petriplan.pipeline.flight import FlightResult
    from petriplan.planners.result import PlanStatus
    from petriplan.scenario import load_scenario

    check_flight_options(args)
    check_output_path(args.out, "--out", (".json",))
    check_output_path(args.plot, "--plot", (".png", ".svg", ".pdf"))
    say = Printer(to_stderr=args.out == "-", quiet=args.quiet)
    scenario = load_scenario(args.scenario)
    result = flight_result(args, scenario, _LazyProgress(say))
    if not isinstance(result, FlightResult):
        say(f"status    {result.plan.status.value}: {result.plan.message}")
        return EXIT_INFEASIBLE if result.plan.status == PlanStatus.INFEASIBLE else EXIT_LIMIT
    if args.out:
        write_flight(args.out, flight_document(result))
    if args.plot:
        from petriplan.viz.plot3d import plot_plan_3d

        plot_plan_3d(
            args.plot,
            scenario,
            result.mission.paths,
            title=f"{scenario.name}: {result.mission.spec_text} (flown)",
            flown=list(result.flown),
        )
    say(*flight_summary(args, result))
    if args.out and args.out != "-":
        say(f"wrote     {args.out}")
    if args.plot:
        say(f"wrote     {args.plot}")
    return EXIT_OK if result.verified else EXIT_INFEASIBLE


def check_flight_options(args: argparse.Namespace) -> None:
    """Refuse what no flight can do, before planning."""
    from petriplan.errors import InputError

    if args.settle > args.max_duration:  # refused before planning: no flight can fit
        raise InputError(
            f"{args.settle:g} s of hovering exceeds the {args.max_duration:g} s simulation bound "
            "(raise it with --max-duration)",
            field="--settle",
        )


def flight_result(args: argparse.Namespace, scenario: Any, progress: Any = None) -> Any:
    """``fly``'s flight of ``scenario`` with the flags' options, reporting ``progress(done_s,
    total_s)``: a ``FlightResult``, or the ``MissionResult`` of a mission with no plan."""
    from petriplan.pipeline.flight import FlightOptions, fly_mission
    from petriplan.planners.boolean import BooleanOptions
    from petriplan.solve import SolveOptions

    check_flight_options(args)
    options = FlightOptions(
        speed_mps=args.speed,
        settle_s=args.settle,
        feedback_delay_s=args.delay,
        position_noise_std_m=args.noise,
        seed=args.seed,
        lead=not args.no_lead,
        max_duration_s=args.max_duration,
        progress=progress,
    )
    plan_options = BooleanOptions(k=args.k, solver=SolveOptions(time_limit_s=args.time_limit))
    return fly_mission(
        scenario,
        args.spec,
        options=options,
        plan_options=plan_options,
        decomposition=args.decomposition,
        tasks=robot_tasks(args, scenario),
    )


def flight_summary(args: argparse.Namespace, result: Any) -> list[str]:
    """The lines ``fly`` prints for a flight (:func:`flight_result`'s), the files aside."""
    st = result.stats
    lines = [
        f"plan      {result.mission.plan.message}",
        f"flight    {st.duration:.1f} s at {args.speed:g} m/s peak; tracking error RMS "
        f"{100 * st.rms_error:.1f} cm, max {100 * st.max_error:.1f} cm",
        f"clearance min separation {_m(st.min_separation)}, "
        f"min distance to an obstacle {_m(st.min_obstacle_distance)}",
    ]
    for i, ds in enumerate(result.drone_stats):
        lines.append(
            f"  drone {i}: RMS {100 * ds.rms_error:.1f} cm, max {100 * ds.max_error:.1f} cm, "
            f"flight time {ds.flight_time:.1f} s"
        )
    return [*lines, f"verified  {result.verdict.summary()}"]
