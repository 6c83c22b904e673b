"""The seed's whole architecture in one call: planner -> client PC -> CRTP -> drones.

:func:`run_mission` plans a 3D scenario with the Boolean planner, serves one simulated Crazyflie
per robot over CRTP/UDP on loopback (or uses drones already served elsewhere), connects to all of
them with Bitcraze's own ``cflib`` (``Swarm``), flies every drone through its planned waypoints
with the high-level commander, logs the positions through CRTP logging, and judges the logged
trajectories with the verifier.

Drones start on the floor below their planned starts and take off straight up to them; landing
comes after the mission.  The part of each logged trajectory that is judged runs from the moment
the drone reaches its start to the moment it reaches its final waypoint (take-off and landing
are not part of the plan).  The drones are synchronised plan step by plan step: every drone's
waypoints are grouped by the step of the plan they belong to and padded with waits so that the
``k``-th go-to of every drone belongs to the same step.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from petriplan.errors import InputError
from petriplan.paths.trajectories import Trajectory
from petriplan.pipeline.boolean import MissionResult, mission_task_automata, plan_mission
from petriplan.planners.boolean import BooleanOptions
from petriplan.spec.automata import Automaton
from petriplan.verify import Verdict, verify_paths

if TYPE_CHECKING:
    from petriplan.crtp.client import FlightResult

__all__ = [
    "CrtpFlightStats",
    "CrtpMission",
    "run_mission",
    "step_aligned_waypoints",
    "judge_logged",
    "judged_segment",
    "judged_span",
    "check_link_uri",
    "rest_to_rest_pieces",
]


@dataclass(frozen=True)
class CrtpFlightStats:
    """How the drones flew over CRTP (metres, seconds).

    Parameters
    ----------
    reached_all_waypoints : bool
        Whether every drone came within the tolerance of every waypoint.
    final_error_m : tuple of float
        Every drone's distance from its last waypoint at the end.
    min_separation_m : float
        The least distance between two drones' logged positions.
    segments : int
        Synchronised go-tos flown.
    flight_seconds : float
        Their total duration.
    samples : tuple of int
        Logged position samples of every drone.
    started_by_broadcast : bool
        Uploaded trajectories started by one broadcast packet (every drone in the same
        control step), not one packet per link.
    compressed_trajectories : int
        Uploaded trajectories that needed the compressed format (more pieces than the
        memory holds as poly4d).
    """

    reached_all_waypoints: bool
    final_error_m: tuple[float, ...]
    min_separation_m: float
    segments: int
    flight_seconds: float
    samples: tuple[int, ...]
    started_by_broadcast: bool = False
    compressed_trajectories: int = 0


@dataclass(frozen=True, eq=False)
class CrtpMission:
    """A mission planned and flown over CRTP, and its verdict.

    Parameters
    ----------
    mission
        The planned mission (scenario, spec, plan, trajectories).
    uris
        The link of every drone, in robot order.
    waypoints
        What each drone was sent after its take-off to its start (step-aligned, see
        :func:`step_aligned_waypoints`).
    logged
        (T_i, 4) rows ``t [s], x, y, z`` of each drone's whole logged flight.
    judged
        The judged part of each logged trajectory (T'_i, 3), see :func:`judged_segment`.
    verdict
        The verifier's verdict on the judged parts.
    stats
        Waypoints reached, final errors, separation, segments, flight time, samples.
    spans
        ``(first, end)`` sample indices of every judged part in its logged trajectory.
    tolerance_m
        Distance within which a drone counts as at a waypoint.
    """

    mission: MissionResult
    uris: tuple[str, ...]
    waypoints: tuple[np.ndarray, ...]
    logged: tuple[np.ndarray, ...]
    judged: tuple[np.ndarray, ...]
    verdict: Verdict
    stats: CrtpFlightStats
    spans: tuple[tuple[int, int], ...] = ()
    tolerance_m: float = 0.1

    @property
    def verified(self) -> bool:
        return self.verdict.ok


def step_aligned_waypoints(
    trajectories: list[Trajectory] | tuple[Trajectory, ...],
) -> list[np.ndarray]:
    """Waypoints (without the start) grouped by plan step, every group padded to the longest
    group of that step with repeats of its last point (a wait), so that index k means the same
    step for every drone."""
    n_steps = max(int(t.steps.max()) for t in trajectories)
    out: list[list[np.ndarray]] = [[] for _ in trajectories]
    for step in range(1, n_steps + 1):
        groups = [tr.points[tr.steps == step] for tr in trajectories]
        width = max(len(g) for g in groups)
        for i, (tr, g) in enumerate(zip(trajectories, groups, strict=True)):
            last = out[i][-1] if out[i] else tr.points[0]
            padded = list(g) + [g[-1] if len(g) else last] * (width - len(g))
            out[i].extend(padded)
    return [np.array(w, dtype=float).reshape(-1, 3) for w in out]


def judged_span(
    positions: np.ndarray, start: np.ndarray, end: np.ndarray, tol: float
) -> tuple[int, int]:
    """``(first, end)`` indices of the part of a logged trajectory from its first sample within
    ``tol`` of ``start`` to its last sample within ``tol`` of ``end`` (after that first
    sample); ``(0, 0)`` when no sample comes within ``tol`` of ``start``."""
    p = np.asarray(positions, dtype=float)
    near_start = np.flatnonzero(np.linalg.norm(p - start, axis=1) <= tol)
    if not len(near_start):
        return 0, 0
    a = int(near_start[0])
    near_end = np.flatnonzero(np.linalg.norm(p[a:] - end, axis=1) <= tol)
    if not len(near_end):
        return a, len(p)
    return a, a + int(near_end[-1]) + 1


def judged_segment(
    positions: np.ndarray, start: np.ndarray, end: np.ndarray, tol: float
) -> np.ndarray:
    """The part of a logged trajectory from its first sample within ``tol`` of ``start`` to its
    last sample within ``tol`` of ``end`` (after that first sample)."""
    p = np.asarray(positions, dtype=float)
    a, b = judged_span(p, start, end, tol)
    return p[a:b]


def judge_logged(
    scenario: Any,
    spec: Any,
    judged: Sequence[np.ndarray],
    starts: Sequence[np.ndarray],
    tolerance_m: float,
    tasks: Mapping[str, Automaton] | None = None,
) -> Verdict:
    """The verifier's verdict on the judged parts of logged flights (a drone whose part is
    empty never came within ``tolerance_m`` of its start: a problem, and its start stands in
    for its path), with every robot's own task (``tasks``) judged on its drone's part."""
    problems_extra = [
        f"drone {i}: the log never came within {tolerance_m} m of its start"
        for i, j in enumerate(judged)
        if len(j) == 0
    ]
    paths = [
        j if len(j) else np.asarray(s, dtype=float).reshape(1, -1)
        for j, s in zip(judged, starts, strict=True)
    ]
    verdict = verify_paths(scenario, spec, paths, start_tolerance=tolerance_m, tasks=tasks)
    if problems_extra:
        verdict = Verdict(
            False,
            verdict.spec,
            verdict.satisfied,
            verdict.visited,
            verdict.final,
            verdict.robots,
            verdict.problems + tuple(problems_extra),
        )
    return verdict


#: URI schemes of cflib's link drivers.
LINK_SCHEMES = ("udp", "radio", "usb", "serial", "tcp", "prrt")


def check_link_uri(uri: str, field: str = "uri") -> str:
    """``uri`` if it names a cflib link (``udp://HOST:PORT``, ``radio://0/80/2M``, ...);
    :class:`InputError` otherwise (before anything connects)."""
    from urllib.parse import urlsplit

    if not isinstance(uri, str) or "://" not in uri:
        raise InputError(
            f"not a link URI: {uri!r} (for example udp://127.0.0.1:19850)", field=field
        )
    parts = urlsplit(uri)
    if parts.scheme not in LINK_SCHEMES:
        raise InputError(
            f"unknown link type '{parts.scheme}' in {uri} (one of {', '.join(LINK_SCHEMES)})",
            field=field,
        )
    if parts.scheme in ("udp", "tcp"):
        try:
            port = parts.port
        except ValueError:
            port = -1
        if not parts.hostname or port is None or not 1 <= port <= 65535:
            raise InputError(
                f"{uri}: expected {parts.scheme}://HOST:PORT with a port in 1..65535", field=field
            )
    return uri


def _check_input(
    scenario: Any, uris: list[str] | None, broadcast_uri: str | None, trajectories: bool
) -> None:
    """A 3D scenario, one cflib link URI a drone (when given) and a UDP broadcast URI (when
    given, for uploaded trajectories), before anything connects."""
    if getattr(scenario, "dim", 2) != 3:
        raise InputError(
            "a CRTP mission needs a 3D scenario", source=scenario.source, field="workspace"
        )
    if uris is not None and len(uris) != scenario.n_robots:
        raise InputError(f"{len(uris)} URI(s) for {scenario.n_robots} drones", field="uri")
    for uri in uris or ():
        check_link_uri(uri)
    if broadcast_uri is not None:
        if not trajectories:
            raise InputError(
                "a broadcast URI starts uploaded trajectories: fly with trajectories",
                field="broadcast_uri",
            )
        if uris is None:
            raise InputError(
                "drones served here are started by their server's broadcast port: give a "
                "broadcast URI only with the drones' URIs",
                field="broadcast_uri",
            )
        if not check_link_uri(broadcast_uri, "broadcast_uri").startswith("udp://"):
            raise InputError(
                f"broadcasts go over UDP: udp://HOST:PORT, got {broadcast_uri}",
                field="broadcast_uri",
            )


def run_mission(
    scenario: Any,
    spec: Any = None,
    *,
    speed_mps: float = 0.4,
    uris: list[str] | None = None,
    base_port: int = 0,
    plan_options: BooleanOptions | None = None,
    decomposition: str | None = None,
    log_period_ms: int = 20,
    tolerance_m: float = 0.1,
    tasks: Mapping[str, str] | None = None,
    trajectories: bool = False,
    broadcast_uri: str | None = None,
) -> CrtpMission | MissionResult:
    """Plan and fly ``scenario`` through CRTP, and judge the logged flight.

    Parameters
    ----------
    scenario
        A 3D scenario.
    spec
        The Boolean mission (default: the scenario's).
    speed_mps
        The go-to speed.
    uris
        Fly the drones served there (one per robot, in robot order, already at their starts'
        footprints on the floor); default: serve simulated drones here on 127.0.0.1.
    base_port
        The first UDP port when serving here (0: free ports).
    plan_options, decomposition
        For the planner (:func:`~petriplan.pipeline.boolean.plan_mission`).
    log_period_ms
        The position log period.
    tolerance_m
        A waypoint counts as reached within this distance.
    tasks
        The robots' own tasks (default: the scenario's), also judged on the logs.
    trajectories
        Upload each drone's timed path as one trajectory (:func:`rest_to_rest_pieces` of the
        synchronised time law at ``speed_mps``; poly4d, or compressed when it has more
        pieces than the memory holds as poly4d) through cflib's memory API and start them
        all at once, instead of flying synchronised go-tos: drones served here by one
        broadcast ``start_trajectory`` (the server's broadcast port), drones at ``uris`` by
        one broadcast to ``broadcast_uri`` when given, else one packet per link.
    broadcast_uri
        The broadcast port of the server of the drones at ``uris``
        (``udp://HOST:PORT``, see :mod:`petriplan.crtp.broadcast`).

    Returns
    -------
    CrtpMission or MissionResult
        The flight and its verdict; the :class:`MissionResult` alone when there is no plan to
        fly (its status says why).

    Raises
    ------
    InputError
        For a 2D scenario, ``uris`` of the wrong number or form (field ``uri``), a malformed
        ``broadcast_uri`` or a trajectory that fits no memory format, before anything
        connects.
    """
    _check_input(scenario, uris, broadcast_uri, trajectories)
    mission = plan_mission(
        scenario, spec, decomposition=decomposition, options=plan_options, tasks=tasks
    )
    if not mission.plan.has_plan or mission.trajectories is None:
        return mission
    trajs = list(mission.trajectories)
    waypoints = step_aligned_waypoints(trajs)
    plan = _flight_plan(trajs, waypoints, speed_mps, trajectories)
    links = _Links(uris, broadcast_uri, base_port)
    flown_uris, flight = _fly(
        scenario, plan, links, speed_mps, log_period_ms, tolerance_m, trajectories
    )
    logged = [np.c_[dt.t_s, dt.position_m] for dt in flight.trajectories]
    spans = [
        judged_span(dt.position_m, tr.points[0], tr.points[-1], tolerance_m)
        for tr, dt in zip(trajs, flight.trajectories, strict=True)
    ]
    judged = [
        np.asarray(dt.position_m, dtype=float)[a:b]
        for dt, (a, b) in zip(flight.trajectories, spans, strict=True)
    ]
    starts = [tr.points[0] for tr in trajs]
    verdict = judge_logged(
        scenario, mission.spec, judged, starts, tolerance_m, mission_task_automata(mission)
    )
    return CrtpMission(
        mission,
        tuple(flown_uris),
        tuple(waypoints),
        tuple(logged),
        tuple(judged),
        verdict,
        _flight_stats(flight, logged),
        tuple(spans),
        tolerance_m,
    )


def _flight_stats(flight: FlightResult, logged: list[np.ndarray]) -> CrtpFlightStats:
    return CrtpFlightStats(
        reached_all_waypoints=bool(all(all(r) for r in flight.reached)),
        final_error_m=tuple(float(e) for e in flight.final_error_m),
        min_separation_m=float(flight.min_separation_m),
        segments=len(flight.segment_durations_s),
        flight_seconds=float(sum(flight.segment_durations_s)),
        samples=tuple(int(len(lg)) for lg in logged),
        started_by_broadcast=bool(flight.started_by_broadcast),
        compressed_trajectories=sum(bool(c) for c in flight.compressed),
    )


def _flight_plan(trajs: list[Trajectory], waypoints, speed_mps: float, uploaded: bool) -> list:
    """Per drone: its poly4d pieces (``uploaded``), else its start then its step-aligned
    waypoints (take off to the start, then the go-tos)."""
    if uploaded:
        from petriplan.paths.timing import timed_waypoints

        return [rest_to_rest_pieces(t) for t in timed_waypoints(trajs, speed_mps)]
    return [np.vstack([tr.points[:1], w]) for tr, w in zip(trajs, waypoints, strict=True)]


def rest_to_rest_pieces(timed: np.ndarray) -> list[tuple[float, np.ndarray]]:
    """Poly4d pieces ``(duration, coeffs (4, 8))`` of one timed trajectory (rows ``t, x, y,
    z``, e.g. :func:`~petriplan.paths.timing.timed_waypoints`): between consecutive rows a
    7th-order rest-to-rest move along the straight segment (zero velocity, acceleration and
    jerk at both ends: ``p0 + (p1 - p0) s(t / T)``, ``s = 35 u^4 - 84 u^5 + 70 u^6 - 20 u^7``),
    a hold where the point repeats; yaw 0.  The drone stays on the planned segments and
    reaches every waypoint at its time."""
    rows = np.asarray(timed, dtype=float)
    shape = np.array([0.0, 0.0, 0.0, 0.0, 35.0, -84.0, 70.0, -20.0])
    pieces = []
    for a, b in zip(rows[:-1], rows[1:], strict=True):
        duration = float(b[0] - a[0])
        if duration <= 1e-6:
            continue
        coeffs = np.zeros((4, 8))
        coeffs[:3, 0] = a[1:4]
        coeffs[:3] += np.outer(b[1:4] - a[1:4], shape / duration ** np.arange(8))
        pieces.append((duration, coeffs))
    if not pieces:  # a drone that never moves: hold its start for a moment
        hold = np.zeros((4, 8))
        hold[:3, 0] = rows[0, 1:4]
        pieces.append((1.0, hold))
    return pieces


@dataclass(frozen=True)
class _Links:
    """Where the drones are: ``uris`` (None: served here from ``base_port``) and the
    broadcast port of their server (found by itself when served here)."""

    uris: list[str] | None
    broadcast_uri: str | None
    base_port: int


def _fly(
    scenario: Any,
    legs: list[Any],
    links: _Links,
    speed_mps: float,
    log_period_ms: int,
    tolerance_m: float,
    uploaded: bool = False,
) -> tuple[list[str], FlightResult]:
    """Fly every drone through its legs with cflib (or, ``uploaded``, its poly4d pieces): the
    drones at ``links.uris``, or simulated ones served here for the flight (on the floor
    below their starts).  Returns the links flown."""
    import tempfile

    from petriplan.crtp.client import FlightOptions, fly_trajectories, fly_waypoints

    cache = tempfile.TemporaryDirectory(prefix="petriplan-toc-")  # cflib's TOC cache
    # drones served here are simulated and stop with the servers: Ctrl-C need not land them
    options = FlightOptions(
        log_period_ms=log_period_ms,
        tolerance_m=tolerance_m,
        cache_dir=cache.name,
        land_on_interrupt=links.uris is not None,
    )
    server = None
    uris, broadcast_uri = links.uris, links.broadcast_uri
    if uris is None:
        from petriplan.crtp.server import CrazyflieServer, ServerConfig

        floor = np.array(scenario.robots, dtype=float)
        floor[:, 2] = 0.0
        config = ServerConfig(
            n_drones=scenario.n_robots,
            base_port=links.base_port,
            initial_positions_m=tuple(map(tuple, floor)),
            drone_decks=tuple(scenario.robot_type(i).decks for i in range(scenario.n_robots)),
        )
        try:
            server = CrazyflieServer(config).start()
        except BaseException:
            cache.cleanup()
            raise
        uris, broadcast_uri = list(server.uris), server.broadcast_uri
    try:
        if uploaded:
            flight = fly_trajectories(uris, legs, broadcast_uri=broadcast_uri, options=options)
            return uris, flight
        return uris, fly_waypoints(uris, legs, speed_mps, options=options)
    finally:
        if server is not None:
            server.stop()
        cache.cleanup()
