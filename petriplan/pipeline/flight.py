"""Flying a planned 3D mission on simulated Crazyflie 2.0 drones, and judging the flight.

plan (Boolean MILP on the prism decomposition) -> per-drone waypoints synchronised at every
marking -> a smooth time-parametrised reference -> position setpoints at 100 Hz to the
firmware-like cascaded PID controller of every drone, all drones simulated together -> the
flown trajectories judged by the verifier (with the drones' ``robot_radius``).

The reference goes through the same waypoints as the plan, phase by phase: in phase i every
drone flies the legs it reaches during the plan's step i, each leg with a minimum-jerk profile
(at rest at every waypoint, peak speed ``speed_mps``); a phase starts when the slowest drone has
finished the previous one.  Stopping at waypoints keeps the drones on the straight legs between
cell faces (no corner cutting).  Because the firmware's PID position loop is a proportional
velocity command (a constant-speed reference would lag by ``v / Kp``), the setpoint leads the
reference by ``v_ref / Kp`` on each axis.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import shapely

from petriplan.errors import InputError
from petriplan.paths.trajectories import Trajectory
from petriplan.pipeline.boolean import MissionResult, mission_task_automata, plan_mission
from petriplan.pipeline.stages import stage
from petriplan.planners.boolean import BooleanOptions
from petriplan.spec.automata import Automaton
from petriplan.verify import Verdict, verify_paths

__all__ = [
    "DroneFlightStats",
    "FlightOptions",
    "FlightResult",
    "FlightStats",
    "fly_mission",
    "judge_flown",
    "reference_trajectories",
]


@dataclass(frozen=True)
class FlightOptions:
    """How :func:`fly_mission` flies a plan.

    Parameters
    ----------
    speed_mps
        Peak speed on every leg (minimum-jerk profile).
    sample_period_s
        Setpoint rate and recording period (a whole number of milliseconds).
    preroll_s
        Hover at the starts this long before the mission clock starts.
    settle_s
        Hold the final points this long after the last phase.
    lead
        Lead the setpoint by ``v_ref / Kp`` (see the module docstring).
    feedback_delay_s, position_noise_std_m, seed
        The simulated position feedback: its delay, its noise and the noise seed.
    max_duration_s
        Bound on the flight's simulated length (reference + ``settle_s``), checked before the
        flight's arrays are allocated; raise it for longer flights.
    progress
        ``progress(simulated_s, total_s)``, called about every simulated second of the flight
        (not compared).

    Raises
    ------
    InputError
        For a value out of range (field: its name).
    """

    speed_mps: float = 0.3
    sample_period_s: float = 0.01
    preroll_s: float = 3.0
    settle_s: float = 3.0
    lead: bool = True
    feedback_delay_s: float = 0.0
    position_noise_std_m: float = 0.0
    seed: int = 0
    max_duration_s: float = 3600.0
    progress: Callable[[float, float], None] | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        for name in ("speed_mps", "sample_period_s", "max_duration_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"{name} must be a positive number, not {v}", field=name)
        for name in ("preroll_s", "settle_s", "feedback_delay_s", "position_noise_std_m"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise InputError(f"{name} must be a number >= 0, not {v}", field=name)
        ticks = self.sample_period_s / 0.001
        if abs(ticks - round(ticks)) > 1e-9:
            raise InputError(
                "sample_period_s must be a whole number of milliseconds", field="sample_period_s"
            )


@dataclass(frozen=True)
class DroneFlightStats:
    """How one drone flew (metres, seconds).

    Parameters
    ----------
    rms_error, max_error, final_error : float
        Its distance from its reference: root mean square, largest, at the end.
    flight_time : float
        When it reached its last waypoint.
    min_obstacle_distance : float, optional
        Its least distance to an obstacle (None without obstacles).
    """

    rms_error: float
    max_error: float
    flight_time: float
    final_error: float
    min_obstacle_distance: float | None


@dataclass(frozen=True)
class FlightStats:
    """How the team flew (metres, seconds).

    Parameters
    ----------
    rms_error, max_error : float
        The team's distance from its references: root mean square and largest.
    min_separation : float, optional
        The least distance between two drones (None for one drone).
    min_obstacle_distance : float, optional
        The least distance of a drone to an obstacle (None without obstacles).
    duration : float
        The flight's length.
    speed_mps : float
        The reference's peak speed.
    robot_radius, margin : float
        The scenario's drone radius and safety margin.
    """

    rms_error: float
    max_error: float
    min_separation: float | None
    min_obstacle_distance: float | None
    duration: float
    speed_mps: float
    robot_radius: float
    margin: float


@dataclass(frozen=True, eq=False)
class FlightResult:
    """A simulated flight of a planned mission, and its verdict.

    Parameters
    ----------
    mission
        The planned mission.
    options
        The options it was flown with.
    t
        (T,) sample times [s] from the start of the mission clock.
    flown, reference
        (N, T, 3) flown and reference positions of every drone.
    verdict
        The verifier's verdict on the flown trajectories.
    drone_stats
        Tracking errors, flight time and obstacle distance of every drone.
    stats
        The team's errors, separation, clearance and the flight's duration.
    """

    mission: MissionResult
    options: FlightOptions
    t: np.ndarray
    flown: np.ndarray
    reference: np.ndarray
    verdict: Verdict
    drone_stats: tuple[DroneFlightStats, ...]
    stats: FlightStats

    @property
    def verified(self) -> bool:
        return self.verdict.ok


def _min_jerk(tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Position and velocity scalings of the minimum-jerk profile on [0, 1]."""
    tau = np.clip(tau, 0.0, 1.0)
    s = tau**3 * (10 - 15 * tau + 6 * tau**2)
    ds = 30 * tau**2 * (1 - tau) ** 2
    return s, ds


def reference_trajectories(
    trajectories: list[Trajectory] | tuple[Trajectory, ...], speed_mps: float, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray, float, list[float]]:
    """Reference positions and velocities (N, len(t), d) of the team at times ``t``, the end of
    the last phase, and each drone's own end of motion."""
    peak = 1.875  # minimum-jerk peak speed / mean speed
    legs = []  # per drone: (phase, length)
    n_phases = max(int(tr.steps.max()) for tr in trajectories)
    durations = np.zeros(n_phases + 1)
    for tr in trajectories:
        seg = np.linalg.norm(np.diff(tr.points, axis=0), axis=1)
        dur = peak * seg / speed_mps
        per = np.bincount(tr.steps[1:], weights=dur, minlength=n_phases + 1)
        durations = np.maximum(durations, per)
        legs.append(dur)
    bounds = np.concatenate([[0.0], np.cumsum(durations[1:])])
    N, T, dim = len(trajectories), len(t), trajectories[0].points.shape[1]
    pos = np.empty((N, T, dim))
    vel = np.zeros((N, T, dim))
    ends = []
    for r, (tr, dur) in enumerate(zip(trajectories, legs, strict=True)):
        p = tr.points
        pos[r] = p[0]
        clock = 0.0
        for j in range(1, len(p)):
            clock = max(clock, bounds[int(tr.steps[j]) - 1])
            t0, t1 = clock, clock + dur[j - 1]
            inside = (t >= t0) & (t < t1)
            if t1 > t0:
                s, ds = _min_jerk((t[inside] - t0) / (t1 - t0))
                pos[r, inside] = p[j - 1] + s[:, None] * (p[j] - p[j - 1])
                vel[r, inside] = ds[:, None] * (p[j] - p[j - 1]) / (t1 - t0)
            pos[r, t >= t1] = p[j]
            clock = t1
        ends.append(clock)
    return pos, vel, float(bounds[-1]), ends


def _distance_to_prism(points: np.ndarray, prism) -> np.ndarray:
    """Euclidean distance from points (n, 3) to a prism (0 inside)."""
    d_xy = shapely.distance(prism.footprint, shapely.points(points[:, :2]))
    d_z = np.maximum(0.0, np.maximum(prism.zmin - points[:, 2], points[:, 2] - prism.zmax))
    return np.hypot(d_xy, d_z)


def fly_mission(
    scenario: Any,
    spec: Any = None,
    *,
    options: FlightOptions | None = None,
    plan_options: BooleanOptions | None = None,
    decomposition: str | None = None,
    tasks: Mapping[str, str] | None = None,
) -> FlightResult | MissionResult:
    """Plan ``scenario`` (3D) and fly the plan on simulated drones, then judge the flight.

    Parameters
    ----------
    scenario
        A 3D scenario.
    spec
        The Boolean mission (default: the scenario's).
    options
        The flight's reference, simulation and bounds (:class:`FlightOptions`).
    plan_options, decomposition
        For the planner (:func:`~petriplan.pipeline.boolean.plan_mission`).
    tasks
        The robots' own tasks (default: the scenario's), planned with the mission and judged
        on the flown trajectories.

    Returns
    -------
    FlightResult or MissionResult
        The flight and its verdict; the :class:`MissionResult` alone when there is no plan to
        fly (its status says why).

    Raises
    ------
    InputError
        For a 2D scenario; (field ``max_duration_s``) before any of the flight's arrays is
        allocated, when the flight (reference + ``settle_s``) would last longer than
        ``options.max_duration_s`` of simulated time.
    """
    options = options or FlightOptions()
    if getattr(scenario, "dim", 2) != 3:
        raise InputError(
            "flying needs a 3D scenario (workspace [xmin, ymin, zmin, xmax, ymax, zmax])",
            source=scenario.source,
            field="workspace",
        )
    mission = plan_mission(
        scenario, spec, decomposition=decomposition, options=plan_options, tasks=tasks
    )
    if not mission.plan.has_plan or mission.trajectories is None:
        return mission
    trajs = list(mission.trajectories)
    t_end, total_s = _flight_length(trajs, options)
    n_samples = int(math.ceil(total_s / options.sample_period_s)) + 1
    t = np.arange(n_samples) * options.sample_period_s
    ref, vref, _, ends = reference_trajectories(trajs, options.speed_mps, t)
    stage("fly")
    flown = _simulate(scenario, ref, vref, options, total_s)
    verdict = judge_flown(scenario, mission.spec, flown, tasks=mission_task_automata(mission))
    drone_stats, stats = _flight_stats(scenario, flown, ref, ends, t_end, options)
    return FlightResult(mission, options, t, flown, ref, verdict, drone_stats, stats)


def judge_flown(
    scenario: Any,
    spec: Any,
    flown: Sequence[np.ndarray] | np.ndarray,
    tasks: Mapping[str, Automaton] | None = None,
) -> Verdict:
    """The verifier's verdict on flown trajectories (every drone's (T, 3) positions), the
    starts judged within the scenario's ``margin``, and every robot's own task (``tasks``) on
    its drone's trajectory."""
    return verify_paths(
        scenario,
        spec,
        [np.asarray(f) for f in flown],
        start_tolerance=scenario.margin,
        tasks=tasks,
    )


def _flight_length(trajs: list[Trajectory], options: FlightOptions) -> tuple[float, float]:
    """The end of the reference and the flight's length (reference, then ``settle_s`` of
    hovering at the end); :class:`InputError` beyond ``max_duration_s``."""
    _, _, t_end, _ = reference_trajectories(trajs, options.speed_mps, np.array([0.0]))
    total_s = t_end + options.settle_s
    if not total_s <= options.max_duration_s:  # also catches an overflow to inf
        raise InputError(
            f"the flight lasts {total_s:.0f} s of simulated time; the limit is "
            f"{options.max_duration_s:g} s (`max_duration_s`)",
            field="max_duration_s",
        )
    return t_end, total_s


def _simulate(
    scenario: Any,
    ref: np.ndarray,
    vref: np.ndarray,
    options: FlightOptions,
    total_s: float,
) -> np.ndarray:
    """(N, T, 3) positions of the drones flown together after hovering ``preroll_s`` at their
    starts, one setpoint a sample of the reference (led by ``v_ref / Kp``)."""
    from petriplan.drone import PositionSetpoint, Simulator
    from petriplan.drone.model import hover_state

    N, n_samples = ref.shape[0], ref.shape[1]
    dt = options.sample_period_s
    sim = Simulator(
        N,
        initial_positions=scenario.robots,
        feedback_delay_s=options.feedback_delay_s,
        position_noise_std_m=options.position_noise_std_m,
        rng=options.seed,
    )
    for i in range(N):
        x, y, z = (float(v) for v in scenario.robots[i])
        sim.set_state(i, hover_state(scenario.robots[i]))
        sim.set_setpoint(i, PositionSetpoint(x, y, z, 0.0))
    sim.step(options.preroll_s)
    kp = np.array([[sim.get_param(i, f"posCtlPid.{a}Kp") for a in "xyz"] for i in range(N)])
    flown = np.empty((N, n_samples, 3))
    ticks = round(dt / 0.001)
    # every sample returns to Python (sim.advance runs at most dt of simulated time), so
    # Ctrl-C / SIGTERM stop the loop at once; progress about every simulated second
    report_every = max(1, round(1.0 / dt))
    progress = options.progress
    for j in range(n_samples):
        if progress is not None and j % report_every == 0:
            progress(j * dt, total_s)
        flown[:, j] = sim.state[:, 0:3]
        cmd = ref[:, j] + (vref[:, j] / kp if options.lead else 0.0)
        for i in range(N):
            sim.set_setpoint(
                i, PositionSetpoint(float(cmd[i, 0]), float(cmd[i, 1]), float(cmd[i, 2]), 0.0)
            )
        sim.advance(ticks)
    if progress is not None:
        progress(total_s, total_s)
    return flown


def _flight_stats(
    scenario: Any,
    flown: np.ndarray,
    ref: np.ndarray,
    ends: list[float],
    t_end: float,
    options: FlightOptions,
) -> tuple[tuple[DroneFlightStats, ...], FlightStats]:
    """Tracking errors and clearances of every drone, and of the team."""
    N = flown.shape[0]
    err = np.linalg.norm(flown - ref, axis=2)  # (N, T)
    drones = []
    for i in range(N):
        d_obs = [_distance_to_prism(flown[i], o).min() for o in scenario.obstacles]
        drones.append(
            DroneFlightStats(
                rms_error=float(np.sqrt(np.mean(err[i] ** 2))),
                max_error=float(err[i].max()),
                flight_time=float(ends[i]),
                final_error=float(err[i, -1]),
                min_obstacle_distance=float(min(d_obs)) if d_obs else None,
            )
        )
    sep = np.inf
    for a in range(N):
        for b in range(a + 1, N):
            sep = min(sep, float(np.linalg.norm(flown[a] - flown[b], axis=1).min()))
    obstacle_d = [d.min_obstacle_distance for d in drones if d.min_obstacle_distance is not None]
    stats = FlightStats(
        rms_error=float(np.sqrt(np.mean(err**2))),
        max_error=float(err.max()),
        min_separation=None if not np.isfinite(sep) else sep,
        min_obstacle_distance=min(obstacle_d) if obstacle_d else None,
        duration=float(t_end),
        speed_mps=options.speed_mps,
        robot_radius=scenario.robot_radius,
        margin=scenario.margin,
    )
    return tuple(drones), stats
