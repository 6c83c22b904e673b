"""``petriplan animate``: a GIF of a plan's team moving along its paths, with a step counter."""

from __future__ import annotations

import argparse

from petriplan.cli.choices import TIME_LAWS
from petriplan.cli.common import Printer, check_output_path, positive_float, positive_int


def add_parser(sub) -> None:
    p = sub.add_parser(
        "animate",
        help="draw a plan's team moving (GIF or MP4)",
        description="Animate a plan file on its scenario: every robot at constant speed, the "
        "team synchronised at every marking of the plan (or unsynchronised where the plan "
        "proves it safe: no two robots share a cell), with a step counter.  A temporal "
        "plan with a suffix cycle (a lasso) plays its prefix, then its cycle --periods times "
        "(the cycle always under the synchronised law).  Exit codes: "
        "0 written, 2 invalid input, 1 internal error.",
    )
    p.add_argument("scenario", help="scenario file (2D)")
    p.add_argument("plan", help="plan file (petriplan-plan/1 JSON)")
    p.add_argument(
        "--out",
        metavar="FILE.gif",
        required=True,
        help="the animation to write: .gif, or .mp4 (H.264; needs petriplan[video])",
    )
    p.add_argument(
        "--speed",
        type=positive_float,
        metavar="V",
        help="robot speed, length units a second (default 1; a MITL plan keeps its own clock)",
    )
    p.add_argument(
        "--law",
        choices=TIME_LAWS,
        help="time law (default synchronised; auto: unsynchronised when safe; a MITL plan "
        "keeps its own clock)",
    )
    p.add_argument("--fps", type=positive_float, default=10.0, help="frames a second (10)")
    p.add_argument(
        "--frames",
        type=positive_int,
        default=150,
        help="at most this many frames (150); long plans play faster",
    )
    p.add_argument(
        "--periods",
        type=positive_int,
        default=2,
        metavar="N",
        help="a lasso plan: play its suffix cycle N times after the prefix (default 2)",
    )
    p.add_argument("--quiet", "-q", action="store_true")
    p.set_defaults(func=run)


def _steps(scenario, doc, robots, source):
    """Each robot's waypoint steps: from the plan file when it has them, else recovered from
    the robot's cells on the decomposition the plan names (rebuilt)."""
    import numpy as np

    from petriplan.errors import InputError

    out: list[np.ndarray | None] = [None] * len(robots)
    missing = []
    for i, r in enumerate(robots):
        if r.steps is not None:  # validated by read_plan
            out[i] = np.array(r.steps, dtype=np.int64)
        else:
            missing.append(i)
    if not missing:
        return out
    from petriplan.geometry import decompose
    from petriplan.paths.optimize import steps_from_run

    dec_raw = doc.raw.get("decomposition") or {}
    method = dec_raw.get("method")
    radius = dec_raw.get("robot_radius") or 0.0
    try:
        planning = scenario.for_planning(float(radius))
        d = decompose(planning, method, cell_size=dec_raw.get("cell_size"))
    except InputError as exc:
        raise InputError(
            f"cannot rebuild the plan's decomposition: {exc.message}",
            source=source,
            field="decomposition",
        ) from None
    if dec_raw.get("cells") not in (None, d.n_cells):
        raise InputError(
            f"the plan was made on {dec_raw.get('cells')} cells, the scenario gives {d.n_cells}: "
            "not this scenario's plan?",
            source=source,
            field="decomposition.cells",
        )
    for i in missing:
        cells = robots[i].cells
        steps = None
        if cells:
            steps = steps_from_run(d, cells, robots[i].path)
        if steps is None:
            raise InputError(
                "the path does not cross the edges of its cells in order (no steps to animate)",
                source=source,
                field=f"robots[{i}]",
            )
        out[i] = steps
    return out


def _cycle_steps(cells: list[int]) -> list[int]:
    """The plan steps of a cycle's waypoints as the temporal pipeline writes them
    (:func:`petriplan.pipeline.temporal.centroid_trajectories` from the centroids): the first
    centroid at step 0, then for every move the shared edge's midpoint and the next centroid,
    both at the step of the move."""
    steps = [0]
    for i in range(1, len(cells)):
        if cells[i] != cells[i - 1]:
            steps += [i, i]
    return steps


def _cycles(doc, robots, source):
    """A lasso plan's cycle: per robot a Trajectory of one period and the cycle's runs, or
    None when the plan has no cycle."""
    import math

    import numpy as np

    from petriplan.errors import InputError
    from petriplan.paths.trajectories import Trajectory

    raw = doc.raw.get("robots") or []
    has = [isinstance(r, dict) and "cycle_path" in r for r in raw]
    if not any(has):
        return None
    out, runs = [], []
    for i, r in enumerate(raw):
        fld = f"robots[{i}]"
        cells, path = r.get("cycle_cells"), r.get("cycle_path")
        if (
            not isinstance(cells, list)
            or not cells
            or not all(isinstance(c, int) and not isinstance(c, bool) and c >= 0 for c in cells)
        ):
            raise InputError(
                "a lasso plan needs every robot's cycle_cells (a list of cell numbers)",
                source=source,
                field=f"{fld}.cycle_cells",
            )
        if (
            not isinstance(path, list)
            or not path
            or not all(
                isinstance(p, list)
                and len(p) == 2
                and all(
                    isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
                    for v in p
                )
                for p in path
            )
        ):
            raise InputError(
                "expected a non-empty list of points [x, y]",
                source=source,
                field=f"{fld}.cycle_path",
            )
        steps = _cycle_steps(cells)
        if len(steps) != len(path):
            raise InputError(
                f"{len(path)} cycle points for the {len(steps)} the cycle's cells need",
                source=source,
                field=f"{fld}.cycle_path",
            )
        pts = np.asarray(path, dtype=float)
        end = robots[i].path[-1]
        if np.linalg.norm(pts[0] - end) > 1e-6 * max(1.0, float(np.abs(end).max())):
            raise InputError(
                "the cycle does not start where the robot's path ends",
                source=source,
                field=f"{fld}.cycle_path",
            )
        out.append(Trajectory(pts, np.array(steps, dtype=np.int64)))
        runs.append(cells)
    if len({len(c) for c in runs}) != 1:
        raise InputError("the robots' cycle_cells differ in length", source=source, field="robots")
    return out, np.array(runs)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from petriplan.cli import EXIT_OK
    from petriplan.errors import InputError
    from petriplan.io.plan_json import read_plan
    from petriplan.paths.robots import time_law
    from petriplan.paths.trajectories import Trajectory
    from petriplan.scenario import load_scenario
    from petriplan.viz.animate import animate_plan

    check_output_path(args.out, "--out", (".gif", ".mp4"))
    say = Printer(quiet=args.quiet)
    scenario = load_scenario(args.scenario)
    if scenario.dim != 2:
        raise InputError("animations are drawn for 2D scenarios", source=args.scenario)
    doc = read_plan(args.plan)
    robots = doc.robots
    if not robots:
        raise InputError(
            f"the plan has no paths (status {doc.status})", source=args.plan, field="robots"
        )
    for i, r in enumerate(robots):
        if r.path.shape[1] != 2:
            raise InputError(
                "expected 2D points [x, y]", source=args.plan, field=f"robots[{i}].path"
            )
    if len(robots) != scenario.n_robots or any(
        np.linalg.norm(r.path[0] - scenario.robots[i]) > 1e-6 * scenario.scale
        for i, r in enumerate(robots)
    ):
        raise InputError(
            "not this scenario's plan: its robots do not start at the scenario's starts",
            source=args.plan,
            field="robots",
        )
    steps = _steps(scenario, doc, robots, args.plan)
    trajectories = [Trajectory(r.path, s) for r, s in zip(robots, steps, strict=True)]
    runs = None
    all_cells = [r.cells for r in robots if r.cells]
    if len(all_cells) == len(robots) and len({len(c) for c in all_cells}) == 1:
        runs = np.array(all_cells)
    first_cells = robots[0].cells
    k = len(first_cells) - 1 if first_cells else None
    speed = 1.0 if args.speed is None else args.speed
    if "mitl" in doc.raw:  # its deadlines and windows live on its own clock: play its rows
        from petriplan.cli.common import refuse
        from petriplan.paths.robots import recorded_law

        refuse(args, {"speed": "--speed", "law": "--law"}, "does not apply to a MITL plan")
        timed = [np.asarray(r.get("timed"), dtype=float) for r in doc.raw["robots"]]
        law = recorded_law(timed, steps, float(doc.raw["mitl"]["dt"]))
    else:
        law = time_law(trajectories, speed, args.law or "synchronised", runs=runs)
    cycle = _cycles(doc, robots, args.plan)
    cycle_law = cycle_k = None
    if cycle is not None:
        cycle_law = time_law(cycle[0], speed, "synchronised")
        cycle_k = cycle[1].shape[1] - 1
    radius = float((doc.raw.get("decomposition") or {}).get("robot_radius") or 0.0)
    frames = animate_plan(
        args.out,
        scenario,
        law,
        k=k,
        radius=radius,
        fps=args.fps,
        max_frames=args.frames,
        title=f"{scenario.name}: {doc.spec or ''}",
        cycle=cycle_law,
        cycle_k=cycle_k,
        periods=args.periods,
    )
    motion = f"{law.duration:.2f} s of motion"
    if cycle_law is not None:
        motion = (
            f"{law.duration:.2f} s of prefix and {args.periods} x {cycle_law.duration:.2f} s "
            "of cycle"
        )
    pace = "on the plan's own clock" if law.law == "recorded" else f"at speed {speed:g}"
    say(
        f"animated  {len(robots)} robot(s), {law.law} time law, {motion} {pace} in {frames} frames",
        f"wrote     {args.out}",
    )
    return EXIT_OK
