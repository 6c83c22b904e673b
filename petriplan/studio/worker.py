"""What a studio worker process runs: one job (a plan, a flight or an animation), then exit.

A worker is started ahead of time (:mod:`~petriplan.studio.jobs`) and imports the planners
while it waits, so a job starts warm.  It receives jobs on its pipe, one at a time, and sends
back messages ``(kind, value)``: ``("ready", None)`` once warm, ``("stage", name)`` as the run
enters a stage (:mod:`petriplan.pipeline.stages`), ``("solver", {...})`` for HiGHS's reports,
``("progress", {...})`` for a flight's simulated time, ``("result", payload)``,
``("file", (name, bytes))`` for each download, ``("error", info)`` and last ``("end", None)``;
then it waits for the next job (None: exit).

The job's options become ``petriplan plan`` / ``fly`` / ``animate`` flags and go through the
command line's own parser, option checks and refusals: the studio adds no rule of its own.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import logging
import tempfile
import threading
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from petriplan.errors import InputError, OptionalDependencyError
from petriplan.studio.documents import MISSION_KINDS, error_info

__all__ = ["FLY_FLAGS", "PLAN_FLAGS", "command_line", "main"]

#: the plan options the studio takes -> ``petriplan plan``'s flag
PLAN_FLAGS = {
    "decomposition": "--decomposition",
    "cell_size": "--cell-size",
    "max_cells": "--max-cells",
    "smooth": "--smooth",
    "collisions": "--collisions",
    "planner": "--planner",
    "k": "--k",
    "k_max": "--k-max",
    "time_limit": "--time-limit",
    "mip_gap": "--mip-gap",
    "radius": "--radius",
    "speed": "--speed",
    "lambda": "--lambda",
    "mu": "--mu",
    "stages": "--stages",
}
#: the flight options -> ``petriplan fly``'s flag
FLY_FLAGS = {
    "speed": "--speed",
    "settle": "--settle",
    "decomposition": "--decomposition",
    "k": "--k",
    "time_limit": "--time-limit",
}
#: HiGHS reports this often to the studio (the command line: every 2 s)
SOLVER_REPORT_S = 0.25


class _Reporter:
    """Sends messages to the studio, one at a time."""

    def __init__(self, conn: Any) -> None:
        self.conn = conn
        self.lock = threading.Lock()

    def __call__(self, kind: str, value: Any = None) -> None:
        with self.lock:
            self.conn.send((kind, value))


class _StageHandler(logging.Handler):
    def __init__(self, send: _Reporter) -> None:
        super().__init__(logging.INFO)
        self.send = send

    def emit(self, record: logging.LogRecord) -> None:
        name = getattr(record, "petriplan_stage", None)
        if name is not None:
            self.send("stage", name)


def _flag_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def command_line(
    command: str, name: str, mission: Mapping[str, Any], options: Mapping[str, Any]
) -> list[str]:
    """The ``petriplan`` arguments of a studio job (the scenario named ``name``)."""
    flags = PLAN_FLAGS if command == "plan" else FLY_FLAGS
    argv = [command, name]
    kind = mission.get("kind") or "boolean"
    text = mission.get("text") or ""
    if command == "fly" and kind != "boolean":
        raise InputError(
            f"a flight plans a Boolean mission (petriplan fly --spec), not a '{kind}' one",
            field="mission.kind",
        )
    if kind not in MISSION_KINDS:
        raise InputError(
            f"unknown mission kind '{kind}' (choose {', '.join(MISSION_KINDS)})",
            field="mission.kind",
        )
    if text.strip():
        argv += [MISSION_KINDS[kind], text]
    for key, value in options.items():
        if key not in flags:
            raise InputError(f"unknown option '{key}' (choose {', '.join(flags)})", field=key)
        if value is None or value == "":
            continue
        argv += [flags[key], _flag_value(value)]
    return argv


def _parse(parser: argparse.ArgumentParser, argv: list[str]) -> argparse.Namespace:
    """``argv`` parsed by the command line's parser; its error as an :class:`InputError`."""
    err = io.StringIO()
    try:
        with contextlib.redirect_stderr(err):
            args = parser.parse_args(argv)
    except SystemExit:
        lines = [ln for ln in err.getvalue().splitlines() if "error:" in ln]
        text = lines[-1].split("error:", 1)[1].strip() if lines else err.getvalue().strip()
        raise InputError(text or "invalid options") from None
    args.quiet = True
    return args


def _scenario(job: Mapping[str, Any]) -> Any:
    from petriplan.scenario import scenario_from_dict

    name = str(job.get("name") or "scenario.yaml")
    return scenario_from_dict(job.get("document"), source=name, default_name=Path(name).stem)


def _solver_report(send: _Reporter) -> Callable[[Any], None]:
    def report(p: Any) -> None:
        send(
            "solver",
            {
                "seconds": float(p.seconds),
                "incumbent": p.incumbent,
                "bound": p.bound,
                "gap": p.gap,
                "label": p.label,
            },
        )

    return report


def _plan(job: Mapping[str, Any], send: _Reporter, tmp: Path, parser: Any) -> None:
    from petriplan.cli import plan as plan_cli
    from petriplan.io.plan_json import write_plan
    from petriplan.studio.payload import plan_payload

    argv = command_line("plan", str(job.get("name")), job.get("mission") or {}, job["options"])
    args = _parse(parser, argv)
    scenario = _scenario(job)
    solver = plan_cli.solver_options(
        args, _solver_report(send), progress_interval_s=SOLVER_REPORT_S
    )
    result = plan_cli.plan_result(args, scenario, solver)
    document = plan_cli.plan_file_document(args, result)
    warnings = [f"warning   {w}" for w in scenario.warnings]
    summary = [*warnings, *plan_cli.summary_of(scenario, result)]
    collisions = args.collisions or "soft"
    send("result", plan_payload(result, document, summary, collisions))
    write_plan(str(tmp / "plan.json"), document)
    send("file", ("plan.json", (tmp / "plan.json").read_bytes()))
    for suffix in ("png", "svg"):
        target = tmp / f"figure.{suffix}"
        plan_cli.plot_result(target, scenario, result)
        send("file", (target.name, target.read_bytes()))


def _fly(job: Mapping[str, Any], send: _Reporter, tmp: Path, parser: Any) -> None:
    from petriplan.cli import fly as fly_cli
    from petriplan.io.flight_json import flight_document, write_flight
    from petriplan.pipeline.flight import FlightResult
    from petriplan.studio.payload import flight_payload

    argv = command_line("fly", str(job.get("name")), job.get("mission") or {}, job["options"])
    args = _parse(parser, argv)
    scenario = _scenario(job)

    def progress(done: float, total: float) -> None:
        send("progress", {"simulated": float(done), "total": float(total)})

    result = fly_cli.flight_result(args, scenario, progress)
    if not isinstance(result, FlightResult):
        plan = result.plan
        send(
            "result",
            {
                "status": plan.status.value,
                "has_plan": False,
                "message": plan.message,
                "summary": [f"status    {plan.status.value}: {plan.message}"],
                "verdict": None,
                "dim": 3,
                "drones": [],
            },
        )
        return
    document = flight_document(result)
    send("result", flight_payload(result, document, fly_cli.flight_summary(args, result)))
    write_flight(str(tmp / "flight.json"), document)
    send("file", ("flight.json", (tmp / "flight.json").read_bytes()))


def _render(job: Mapping[str, Any], send: _Reporter, tmp: Path, parser: Any) -> None:
    from petriplan.cli import animate as animate_cli

    fmt = job.get("format")
    if fmt not in ("gif", "mp4"):
        raise InputError(f"unknown animation format '{fmt}' (choose gif or mp4)", field="format")
    send("stage", "render")
    name = Path(str(job.get("name") or "scenario.yaml")).stem
    scenario_path = tmp / f"{name}.json"
    scenario_path.write_text(json.dumps(job.get("document")), encoding="utf-8")
    plan_path = tmp / "plan.json"
    plan_path.write_text(json.dumps(job.get("plan")), encoding="utf-8")
    out = tmp / f"animation.{fmt}"
    args = _parse(parser, ["animate", str(scenario_path), str(plan_path), "--out", str(out)])
    animate_cli.run(args)
    send("result", {"file": out.name, "bytes": out.stat().st_size})
    send("file", (out.name, out.read_bytes()))


_RUNNERS = {"plan": _plan, "fly": _fly, "render": _render}


def _warm() -> Any:
    """Import what a job needs (the parser's modules, the planners, matplotlib) and return
    the command line's parser."""
    import matplotlib

    matplotlib.use("Agg")
    import petriplan.cli.plan  # noqa: F401
    import petriplan.pipeline.boolean  # noqa: F401
    import petriplan.pipeline.temporal  # noqa: F401
    import petriplan.solve.highs  # noqa: F401
    import petriplan.viz.plot2d  # noqa: F401
    from petriplan.cli import build_parser

    return build_parser()


def main(conn: Any) -> None:
    """The worker process: warm up, say ready, then run the jobs it is given, one at a time,
    each ended by ``("end", None)``, until it is given None."""
    send = _Reporter(conn)
    parser = _warm()
    logger = logging.getLogger("petriplan.stage")
    logger.setLevel(logging.INFO)
    logger.propagate = False
    logger.addHandler(_StageHandler(send))
    send("ready")
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            return
        if job is None:
            return
        _run(job, send, parser)
        try:
            send("end")
        except (OSError, ValueError):
            return


def _run(job: Mapping[str, Any], send: _Reporter, parser: Any) -> None:
    try:
        with tempfile.TemporaryDirectory(prefix="petriplan-studio-") as tmp:
            _RUNNERS[job["kind"]](job, send, Path(tmp), parser)
    except (InputError, OptionalDependencyError) as exc:
        send("error", error_info(exc))
    except Exception as exc:  # a bug: say so, without a traceback
        send(
            "error",
            {
                "error": f"internal error ({type(exc).__name__}): {exc}. This is a bug in "
                "petriplan; run the same mission with the command line and "
                "PETRIPLAN_DEBUG=1 to see the traceback.",
                "field": None,
                "line": None,
                "column": None,
            },
        )
