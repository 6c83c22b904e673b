"""Plan files (``petriplan-plan/1``): writing them atomically and reading them back, validated.

::

    {"format": "petriplan-plan/1", "status": "optimal", "spec": "...", "scenario": "seed",
     "decomposition": {"method": "triangular", "cells": 48},
     "robots": [{"start": [0.5, 0.5], "cells": [3, 7, 7], "path": [[0.5, 0.5], [1.2, 0.9]]}],
     "stats": {"places": 48, "transitions": 140, "k": 10, "variables": 1891, ...},
     "message": "..."}

``cells`` is the robot's synchronised run (k+1 cell numbers, one per marking of the plan),
``path`` its continuous trajectory and ``steps`` the plan step of every path point (0 for the
start, i for the points reached while step i fires, k + 1 for the final centroid).  A plan
without a solution (infeasible, solver limit) keeps
the same format with an empty ``robots`` list, so scripts can read its status and statistics.
"""

from __future__ import annotations

import enum
import json
import math
import os
import sys
from collections.abc import Mapping
from dataclasses import dataclass, fields, is_dataclass
from typing import Any

import numpy as np

from petriplan.errors import InternalError, PlanFileError
from petriplan.files.atomic import write_text
from petriplan.files.documents import read_document
from petriplan.planners.result import FLATTEN, KEY, Attempt

__all__ = [
    "read_robot_fields",
    "read_timed_rows",
    "FORMAT",
    "PlanDocument",
    "RobotEntry",
    "check_format",
    "jsonable",
    "parse_plan",
    "plan_document",
    "read_json_document",
    "read_plan",
    "read_points",
    "stats_document",
    "to_json",
    "write_plan",
]

FORMAT = "petriplan-plan/1"


def jsonable(value: Any) -> Any:
    """Plain JSON types from numpy scalars/arrays, tuples and enums."""
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, np.bool_ | bool):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating | float):
        v = float(value)
        return v if math.isfinite(v) else None
    if hasattr(value, "value") and hasattr(value, "name"):  # enum
        return value.value
    return value


def stats_document(stats: Any) -> dict[str, Any]:
    """The ``stats`` object of a plan file from a planner's typed statistics.

    Every field of the dataclass ``stats`` is written under its name (or its ``KEY``
    metadata), except that a None value is left out and a block marked ``FLATTEN`` has its
    fields written in its parent's place (see :mod:`petriplan.planners.result`).  Nested
    dataclasses become objects, attempts ``{"k", "status", "seconds", "objective"}``.

    Raises
    ------
    InternalError
        When two fields would write the same key.
    """
    out: dict[str, Any] = {}
    for f in fields(stats):
        value = getattr(stats, f.name)
        if value is None:
            continue
        items: list[tuple[str, Any]]
        if f.metadata.get(FLATTEN):
            items = list(stats_document(value).items())
        else:
            items = [(f.metadata.get(KEY, f.name), _stat_value(value))]
        for key, v in items:
            if key in out:
                raise InternalError(f"two statistics write the key {key!r}")
            out[key] = v
    return out


def _stat_value(value: Any) -> Any:
    if isinstance(value, Attempt):
        return {
            "k": value.k,
            "status": value.label,
            "seconds": value.seconds,
            "objective": value.objective,
        }
    if is_dataclass(value) and not isinstance(value, type):
        return stats_document(value)
    if isinstance(value, list | tuple):
        return [_stat_value(v) for v in value]
    if isinstance(value, enum.Enum):
        return value.value
    return value


def plan_document(result: Any, *, speed: float = 1.0) -> dict[str, Any]:
    """The plan file content for a mission's result.

    Parameters
    ----------
    result
        A :class:`~petriplan.pipeline.MissionResult` (or a temporal mission's result).
    speed
        The speed of the synchronised time law of the ``timed`` rows.

    Returns
    -------
    dict
        The ``petriplan-plan/1`` document, plain JSON types.  With the paths' plan steps known,
        every robot also gets ``timed``: rows ``[t, x, y(, z)]`` on one clock shared by the team
        (:func:`petriplan.paths.timing.timed_waypoints` at ``speed``), and the document a
        ``timing`` entry naming the law and the speed.
    """
    plan = result.plan
    scenario = result.scenario
    robots = []
    timing = None
    paths = result.paths
    if plan.has_plan and paths is not None:
        trajs = getattr(result, "trajectories", None)
        timed = getattr(result, "timed", None)  # a temporal mission's, already computed
        if trajs is not None:
            if timed is None:
                from petriplan.paths.timing import timed_waypoints

                timed = timed_waypoints(trajs, scenario.robot_speeds(speed))
            timed_rows: Any = timed
            timing = {"law": "synchronised", "speed": float(speed)}
            speeds = scenario.robot_speeds(speed)
            if any(v != float(speed) for v in speeds):  # a type that moves at its own speed
                timing["speeds"] = list(speeds)
        model = getattr(result, "model", None)
        tasks = dict(getattr(result, "tasks", {}) or {})
        cells = plan.runs if model is None else model.cell_of(plan.runs)
        for r in range(scenario.n_robots):
            entry = {
                "name": scenario.robot_names[r],
                "type": scenario.robot_types[r],
                **(
                    {"task": tasks[scenario.robot_names[r]]}
                    if scenario.robot_names[r] in tasks
                    else {}
                ),
                "start": [float(v) for v in scenario.robots[r]],
                "cells": [int(c) for c in cells[r]],
                "path": [[float(v) for v in p] for p in paths[r]],
            }
            if trajs is not None:
                entry["steps"] = [int(v) for v in trajs[r].steps]
                entry["timed"] = [[float(v) for v in row] for row in timed_rows[r]]
            robots.append(entry)
    stats = stats_document(plan.stats)
    stats.update(result.timings)
    if getattr(result, "path_stats", None) is not None:
        stats["paths"] = dict(result.path_stats)
    doc = {
        "format": FORMAT,
        "status": plan.status.value,
        "spec": result.spec_text,
        "scenario": scenario.name,
        "decomposition": {
            "method": result.decomposition.method,
            "cells": result.decomposition.n_cells,
            **result.decomposition.parameters,
        },
        "robots": robots,
        "stats": stats,
        "message": plan.message,
    }
    if timing is not None:
        doc["timing"] = timing
    if result.verdict is not None:
        doc["verified"] = bool(result.verdict.ok)
    return jsonable(doc)


def to_json(doc: Mapping[str, Any]) -> str:
    return json.dumps(doc, indent=1, allow_nan=False) + "\n"


def write_plan(target: str, doc: Mapping[str, Any]) -> None:
    """Write ``doc`` as JSON to ``target`` atomically.

    Parameters
    ----------
    target
        A file name, or ``-`` for standard output.
    doc
        Plain JSON types (see :func:`jsonable`).
    """
    text = to_json(doc)
    if target == "-":
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        write_text(target, text)


@dataclass(frozen=True)
class RobotEntry:
    start: tuple[float, ...] | None
    cells: tuple[int, ...] | None
    path: np.ndarray
    steps: tuple[int, ...] | None = None
    #: rows [t, x, y(, z)] on the team's clock, times non-decreasing
    timed: np.ndarray | None = None
    #: the robot's name and its own task (LTL), when the file gives them
    name: str | None = None
    task: str | None = None


@dataclass(frozen=True)
class PlanDocument:
    status: str
    spec: str | None
    robots: tuple[RobotEntry, ...]
    stats: dict[str, Any]
    raw: dict[str, Any]


def read_points(value: Any, source: str, field: str, dims: tuple[int, ...] = (2, 3)) -> np.ndarray:
    """``value`` as an (n, d) array of finite numbers, ``d`` one of ``dims``; otherwise
    :class:`PlanFileError` naming ``source`` and ``field``."""
    what = {(2, 3): "[x, y]", (3,): "[x, y, z]"}.get(dims, "[t, x, y]")
    if not isinstance(value, list) or not value:
        raise PlanFileError(
            f"expected a non-empty list of points {what}", source=source, field=field
        )
    dim = None
    for i, p in enumerate(value):
        if not isinstance(p, list) or len(p) not in dims:
            raise PlanFileError(f"expected a point {what}", source=source, field=f"{field}[{i}]")
        for j, v in enumerate(p):
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise PlanFileError(
                    f"expected a finite number, found {v!r}",
                    source=source,
                    field=f"{field}[{i}][{j}]",
                )
        if dim is None:
            dim = len(p)
        elif len(p) != dim:
            raise PlanFileError(
                "points of different dimensions", source=source, field=f"{field}[{i}]"
            )
    return np.asarray(value, dtype=float)


def _robot_entry(r: Any, source: str, fld: str) -> RobotEntry:
    if not isinstance(r, dict):
        raise PlanFileError("expected an object with 'path'", source=source, field=fld)
    if "path" not in r:
        raise PlanFileError("missing 'path'", source=source, field=f"{fld}.path")
    pts = read_points(r["path"], source, f"{fld}.path")
    start = r.get("start")
    if start is not None:
        start = tuple(read_points([start], source, f"{fld}.start")[0])
    cells = r.get("cells")
    if cells is not None:
        if not isinstance(cells, list) or not all(
            isinstance(c, int) and not isinstance(c, bool) and c >= 0 for c in cells
        ):
            raise PlanFileError(
                "expected a list of cell numbers", source=source, field=f"{fld}.cells"
            )
        cells = tuple(cells)
    steps = r.get("steps")
    if steps is not None:
        if (
            not isinstance(steps, list)
            or len(steps) != len(pts)
            or not all(isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in steps)
            or any(b < a for a, b in zip(steps, steps[1:], strict=False))
        ):
            raise PlanFileError(
                "expected one non-decreasing step number per path point",
                source=source,
                field=f"{fld}.steps",
            )
        steps = tuple(steps)
    timed = r.get("timed")
    if timed is not None:
        timed = read_points(timed, source, f"{fld}.timed", dims=(3, 4))
        if timed.shape[1] != pts.shape[1] + 1 or np.any(np.diff(timed[:, 0]) < 0):
            raise PlanFileError(
                f"expected rows [t, {', '.join('xyz'[: pts.shape[1]])}] with non-decreasing times",
                source=source,
                field=f"{fld}.timed",
            )
    name, task = read_robot_fields(r, source, fld)
    return RobotEntry(start, cells, pts, steps, timed, name, task)


def read_robot_fields(
    entry: Mapping[str, Any], source: str, field: str
) -> tuple[str | None, str | None]:
    """``(name, task)`` of a robot (or drone) entry (absent: None); :class:`PlanFileError`
    for a value that is not text, or a task without a name."""
    name, task = entry.get("name"), entry.get("task")
    for key, value in (("name", name), ("task", task)):
        if value is not None and (not isinstance(value, str) or not value.strip()):
            raise PlanFileError("expected text", source=source, field=f"{field}.{key}")
    if task is not None and name is None:
        raise PlanFileError("a task needs the robot's 'name'", source=source, field=f"{field}.task")
    return name, task


def read_timed_rows(
    raw: Mapping[str, Any],
) -> tuple[list[np.ndarray], list[np.ndarray] | None]:
    """A plan file's robots' ``timed`` rows ``[t, x, y(, z)]`` and, when every robot has
    them, their ``timed_cycle`` rows (None otherwise).

    Raises
    ------
    PlanFileError
        For a robot without rows, or rows that are not numbers.
    """
    robots = raw.get("robots") or []
    try:
        timed = [np.asarray(r["timed"], dtype=float) for r in robots]
        cycle = None
        if robots and all("timed_cycle" in r for r in robots):
            cycle = [np.asarray(r["timed_cycle"], dtype=float) for r in robots]
    except (KeyError, TypeError, ValueError) as exc:
        raise PlanFileError(
            f"robots need 'timed' rows [t, x, y(, z)]: {exc}", field="robots"
        ) from None
    return timed, cycle


def read_json_document(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The JSON object of a plan or flight file; :class:`PlanFileError` when the file cannot
    be read, is not JSON or is not an object."""
    data, _ = read_document(path, kind="json", error=PlanFileError)
    if not isinstance(data, dict):
        raise PlanFileError("the top level must be a JSON object", source=str(path))
    return data


def check_format(data: Mapping[str, Any], source: str, expected: str) -> None:
    """:class:`PlanFileError` naming the field ``format`` unless it is ``expected``."""
    fmt = data.get("format")
    if fmt != expected:
        raise PlanFileError(
            f"expected format '{expected}', found {fmt!r}", source=source, field="format"
        )


def read_plan(path: str | os.PathLike[str]) -> PlanDocument:
    """Read and validate a plan file (see :func:`parse_plan`).

    Parameters
    ----------
    path
        A ``petriplan-plan/1`` JSON file.

    Returns
    -------
    PlanDocument
        Its status, spec, robots and statistics, validated.

    Raises
    ------
    PlanFileError
        Naming the file and the bad field.
    """
    return parse_plan(read_json_document(path), str(path))


def parse_plan(data: dict[str, Any], source: str) -> PlanDocument:
    """Validate the JSON object ``data`` of a plan file read from ``source``.

    Raises
    ------
    PlanFileError
        Naming ``source`` and the bad field.
    """
    check_format(data, source, FORMAT)
    status = data.get("status")
    if not isinstance(status, str):
        raise PlanFileError("missing or non-text status", source=source, field="status")
    spec = data.get("spec")
    if spec is not None and not isinstance(spec, str):
        raise PlanFileError("the spec must be text", source=source, field="spec")
    robots_raw = data.get("robots")
    if not isinstance(robots_raw, list):
        raise PlanFileError("expected a list of robots", source=source, field="robots")
    robots = tuple(_robot_entry(r, source, f"robots[{i}]") for i, r in enumerate(robots_raw))
    stats = data.get("stats") or {}
    if not isinstance(stats, dict):
        raise PlanFileError("expected an object", source=source, field="stats")
    return PlanDocument(status, spec, robots, stats, data)
