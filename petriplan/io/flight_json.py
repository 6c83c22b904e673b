"""Simulated flight files (``petriplan-flight/1``, written by ``petriplan fly``), written
atomically and read back validated.

::

    {"format": "petriplan-flight/1", "dt": 0.01, "spec": "...", "verified": true,
     "drones": [{"t": [0.0, 0.01], "xyz": [[0.3, 2.2, 0.3], [0.3, 2.2, 0.31]],
                 "reference": [[...], ...], "stats": {"rms_error": 0.01, ...}}],
     "stats": {"rms_error": 0.02, "max_error": 0.06, "min_separation": 0.31, "duration": 14.2},
     "plan": {...the plan's statistics...}, "problems": []}

Times in seconds from the start of the mission (after the drones hover at their starts),
positions in metres, errors = distance between the flown and the reference position.  A flight
over CRTP has a document of its own (:mod:`petriplan.io.mission_json`).
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from petriplan.errors import PlanFileError
from petriplan.io.plan_json import (
    check_format,
    jsonable,
    read_json_document,
    read_points,
    read_robot_fields,
    stats_document,
    write_plan,
)

__all__ = [
    "robot_fields",
    "FORMAT",
    "FlightDocument",
    "FlownDrone",
    "flight_document",
    "parse_flight",
    "read_flight",
    "read_track",
    "read_text_field",
    "write_flight",
]

FORMAT = "petriplan-flight/1"


def _round(rows: Iterable[Iterable[float]], digits: int = 4) -> list[list[float]]:
    return [[round(float(v), digits) for v in row] for row in rows]


def flight_document(result: Any) -> dict[str, Any]:
    """The flight file content of a simulated flight.

    Parameters
    ----------
    result
        A :class:`~petriplan.pipeline.flight.FlightResult`.

    Returns
    -------
    dict
        The ``petriplan-flight/1`` document, plain JSON types (positions rounded to 0.1 mm).
    """
    plan = result.mission.plan
    t = [round(float(v), 6) for v in result.t]
    drones = []
    for i in range(result.flown.shape[0]):
        drones.append(
            {
                **robot_fields(result.mission, i),
                "t": t,
                "xyz": _round(result.flown[i]),
                "reference": _round(result.reference[i]),
                "stats": asdict(result.drone_stats[i]),
            }
        )
    doc = {
        "format": FORMAT,
        "dt": result.options.sample_period_s,
        "spec": result.mission.spec_text,
        "scenario": result.mission.scenario.name,
        "verified": bool(result.verdict.ok),
        "problems": list(result.verdict.problems),
        "drones": drones,
        "stats": asdict(result.stats),
        "plan": {
            "status": plan.status.value,
            **{k: v for k, v in stats_document(plan.stats).items() if k != "search"},
        },
    }
    out: dict[str, Any] = jsonable(doc)
    return out


def write_flight(target: str, doc: Mapping[str, Any]) -> None:
    """Write a flight document atomically (``-``: standard output)."""
    write_plan(target, doc)


@dataclass(frozen=True, eq=False)
class FlownDrone:
    """One drone of a flight file: sample times (T,), flown positions (T, 3) and, when the
    file has them, the reference positions (T, 3)."""

    t: np.ndarray
    xyz: np.ndarray
    reference: np.ndarray | None = None
    #: the robot's name and its own task, when the file has them
    name: str | None = None
    task: str | None = None


@dataclass(frozen=True, eq=False)
class FlightDocument:
    """A simulated flight file, validated: the mission it flew, its recorded verdict, the
    drones' tracks and the raw JSON object."""

    spec: str | None
    scenario: str | None
    verified: bool
    drones: tuple[FlownDrone, ...]
    raw: dict[str, Any]


def robot_fields(mission: Any, i: int) -> dict[str, str]:
    """``name``, ``type`` and (when it has one) ``task`` of robot ``i`` of a planned mission,
    as flight and CRTP mission files write them for each drone."""
    scenario = mission.scenario
    tasks = dict(getattr(mission, "tasks", {}) or {})
    name = scenario.robot_names[i]
    out = {"name": name, "type": scenario.robot_types[i]}
    if name in tasks:
        out["task"] = tasks[name]
    return out


def read_text_field(data: Mapping[str, Any], key: str, source: str) -> str | None:
    """``data[key]``: text or absent/null; otherwise :class:`PlanFileError` naming ``key``."""
    value = data.get(key)
    if value is not None and not isinstance(value, str):
        raise PlanFileError(f"the {key} must be text", source=source, field=key)
    return value


def read_track(entry: Any, source: str, field: str) -> tuple[np.ndarray, np.ndarray]:
    """``(t, xyz)`` of a drone entry ``{"t": [...], "xyz": [[x, y, z], ...]}``: times finite
    and non-decreasing, one 3D position a time; otherwise :class:`PlanFileError`."""
    if not isinstance(entry, dict):
        raise PlanFileError("expected an object with 't' and 'xyz'", source=source, field=field)
    t = entry.get("t")
    if (
        not isinstance(t, list)
        or not t
        or not all(
            isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in t
        )
        or any(b < a for a, b in zip(t, t[1:], strict=False))
    ):
        raise PlanFileError(
            "expected a non-empty list of non-decreasing times", source=source, field=f"{field}.t"
        )
    xyz = read_points(entry.get("xyz"), source, f"{field}.xyz", dims=(3,))
    if len(xyz) != len(t):
        raise PlanFileError(
            f"expected one position a time ({len(t)}), found {len(xyz)}",
            source=source,
            field=f"{field}.xyz",
        )
    return np.asarray(t, dtype=float), xyz


def read_flight(path: str | os.PathLike[str]) -> FlightDocument:
    """Read and validate a simulated flight file (``petriplan-flight/1``).

    Raises
    ------
    PlanFileError
        Naming the file and the bad field (``format`` for another kind of document).
    """
    return parse_flight(read_json_document(path), str(path))


def parse_flight(data: dict[str, Any], source: str) -> FlightDocument:
    """Validate the JSON object ``data`` of a flight file read from ``source``.

    Raises
    ------
    PlanFileError
        Naming ``source`` and the bad field.
    """
    check_format(data, source, FORMAT)
    spec = read_text_field(data, "spec", source)
    scenario = read_text_field(data, "scenario", source)
    verified = data.get("verified")
    if not isinstance(verified, bool):
        raise PlanFileError("expected true or false", source=source, field="verified")
    drones_raw = data.get("drones")
    if not isinstance(drones_raw, list) or not drones_raw:
        raise PlanFileError("expected a non-empty list of drones", source=source, field="drones")
    drones = []
    for i, entry in enumerate(drones_raw):
        t, xyz = read_track(entry, source, f"drones[{i}]")
        reference = None
        if entry.get("reference") is not None:
            reference = read_points(entry["reference"], source, f"drones[{i}].reference", dims=(3,))
            if len(reference) != len(t):
                raise PlanFileError(
                    "expected one reference position a time",
                    source=source,
                    field=f"drones[{i}].reference",
                )
        name, task = read_robot_fields(entry, source, f"drones[{i}]")
        drones.append(FlownDrone(t, xyz, reference, name, task))
    return FlightDocument(spec, scenario, verified, tuple(drones), data)
