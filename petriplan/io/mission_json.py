"""CRTP mission files (``petriplan-crtp-mission/1``, written by ``petriplan mission``): the
flight logged over CRTP, written atomically and read back validated.

::

    {"format": "petriplan-crtp-mission/1", "source": "crtp", "spec": "...", "scenario": "lab",
     "uris": ["udp://127.0.0.1:19850", ...], "tolerance_m": 0.1, "verified": true,
     "problems": [],
     "drones": [{"t": [0.0, 0.02], "xyz": [[0.3, 2.2, 0.0], ...], "start": [0.3, 2.2, 0.3],
                 "judged": [41, 702], "waypoints": [[...], ...]}],
     "stats": {"reached_all_waypoints": true, "min_separation_m": 0.31, ...}}

``t`` is the firmware's clock [s], ``xyz`` the logged positions [m] of the whole flight (take-off
and landing included), ``start`` the planned start and ``judged`` the ``[first, end)`` samples
that the verifier judges: from the moment the drone reaches its start (within ``tolerance_m``)
to the moment it reaches its final waypoint.  ``waypoints`` are the step-aligned go-tos it was
sent after its take-off.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from petriplan.errors import PlanFileError
from petriplan.io.flight_json import (
    read_text_field,
    read_track,
    robot_fields,
)
from petriplan.io.plan_json import (
    check_format,
    jsonable,
    read_json_document,
    read_points,
    read_robot_fields,
    write_plan,
)

__all__ = [
    "FORMAT",
    "CrtpMissionDocument",
    "LoggedDrone",
    "mission_document",
    "parse_mission",
    "read_mission",
    "write_mission",
]

FORMAT = "petriplan-crtp-mission/1"


def mission_document(result: Any) -> dict[str, Any]:
    """The CRTP mission file content of a flown mission.

    Parameters
    ----------
    result
        A :class:`~petriplan.pipeline.mission.CrtpMission`.

    Returns
    -------
    dict
        The ``petriplan-crtp-mission/1`` document, plain JSON types (times and positions
        rounded to 0.1 ms and 0.1 mm).
    """
    trajs = result.mission.trajectories
    drones = []
    for i, (lg, wp) in enumerate(zip(result.logged, result.waypoints, strict=True)):
        a, b = result.spans[i] if result.spans else (0, len(lg))
        drones.append(
            {
                **robot_fields(result.mission, i),
                "t": [round(float(v), 4) for v in lg[:, 0]],
                "xyz": [[round(float(v), 4) for v in row] for row in lg[:, 1:]],
                "start": [float(v) for v in trajs[i].points[0]],
                "judged": [int(a), int(b)],
                "waypoints": wp.tolist(),
            }
        )
    doc = {
        "format": FORMAT,
        "source": "crtp",
        "spec": result.mission.spec_text,
        "scenario": result.mission.scenario.name,
        "uris": list(result.uris),
        "tolerance_m": float(result.tolerance_m),
        "verified": result.verified,
        "problems": list(result.verdict.problems),
        "drones": drones,
        "stats": asdict(result.stats),
    }
    out: dict[str, Any] = jsonable(doc)
    return out


def write_mission(target: str, doc: Mapping[str, Any]) -> None:
    """Write a CRTP mission document atomically (``-``: standard output)."""
    write_plan(target, doc)


@dataclass(frozen=True, eq=False)
class LoggedDrone:
    """One drone of a CRTP mission file: the logged times (T,) and positions (T, 3), its
    planned start and the ``(first, end)`` samples judged."""

    t: np.ndarray
    xyz: np.ndarray
    start: np.ndarray
    judged: tuple[int, int]
    #: the robot's name and its own task, when the file has them
    name: str | None = None
    task: str | None = None

    @property
    def judged_xyz(self) -> np.ndarray:
        """The judged part of the logged positions."""
        a, b = self.judged
        return self.xyz[a:b]


@dataclass(frozen=True, eq=False)
class CrtpMissionDocument:
    """A CRTP mission file, validated: the mission it flew, the links, the tolerance of its
    judged parts, its recorded verdict, the drones' logs and the raw JSON object."""

    spec: str | None
    scenario: str | None
    uris: tuple[str, ...]
    tolerance_m: float
    verified: bool
    drones: tuple[LoggedDrone, ...]
    raw: dict[str, Any]


def read_mission(path: str | os.PathLike[str]) -> CrtpMissionDocument:
    """Read and validate a CRTP mission file (``petriplan-crtp-mission/1``).

    Raises
    ------
    PlanFileError
        Naming the file and the bad field (``format`` for another kind of document).
    """
    return parse_mission(read_json_document(path), str(path))


def parse_mission(data: dict[str, Any], source: str) -> CrtpMissionDocument:
    """Validate the JSON object ``data`` of a CRTP mission file read from ``source``.

    Raises
    ------
    PlanFileError
        Naming ``source`` and the bad field.
    """
    check_format(data, source, FORMAT)
    spec = read_text_field(data, "spec", source)
    scenario = read_text_field(data, "scenario", source)
    uris = data.get("uris")
    if not isinstance(uris, list) or not all(isinstance(u, str) for u in uris):
        raise PlanFileError("expected a list of link URIs", source=source, field="uris")
    tol = data.get("tolerance_m")
    if isinstance(tol, bool) or not isinstance(tol, int | float) or not tol > 0:
        raise PlanFileError("expected a positive number", source=source, field="tolerance_m")
    verified = data.get("verified")
    if not isinstance(verified, bool):
        raise PlanFileError("expected true or false", source=source, field="verified")
    drones_raw = data.get("drones")
    if not isinstance(drones_raw, list) or not drones_raw:
        raise PlanFileError("expected a non-empty list of drones", source=source, field="drones")
    drones = tuple(_logged_drone(d, source, f"drones[{i}]") for i, d in enumerate(drones_raw))
    return CrtpMissionDocument(spec, scenario, tuple(uris), float(tol), verified, drones, data)


def _logged_drone(entry: Any, source: str, field: str) -> LoggedDrone:
    t, xyz = read_track(entry, source, field)
    start = read_points([entry.get("start")], source, f"{field}.start", dims=(3,))[0]
    span = entry.get("judged")
    if (
        not isinstance(span, list)
        or len(span) != 2
        or not all(isinstance(v, int) and not isinstance(v, bool) for v in span)
        or not 0 <= span[0] <= span[1] <= len(t)
    ):
        raise PlanFileError(
            f"expected [first, end] sample indices with 0 <= first <= end <= {len(t)}",
            source=source,
            field=f"{field}.judged",
        )
    name, task = read_robot_fields(entry, source, field)
    return LoggedDrone(t, xyz, start, (span[0], span[1]), name, task)
