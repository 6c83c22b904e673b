"""Validation experiments for the Crazyflie model and controller (numbers only, no plots).

* :func:`hover_analysis` -- the analytic hover point from mass and C_T.
* :func:`equal_motor_hold` -- open-loop check that four equal rotors at that speed hold.
* :func:`climb` -- the seed paper's Figure 6 experiment: a step from the floor to 1.9 m with
  the firmware's position controller, with rise time (10-90 %), overshoot and 2 % settling.
* :func:`delay_study` -- position hold and a 1 m step with motion-capture-like (0.01 s) and
  Kinect-like (0.15 s) feedback delay, and a search for the gain reduction that makes the
  firmware controller tolerate the long delay (:func:`search_delay_tolerant_gains`).

Every result is a frozen dataclass; arrays inside are for plotting and CSV export.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from petriplan.drone.model import hover_state, state_derivative
from petriplan.drone.params import ControllerGains, CrazyflieParams
from petriplan.drone.setpoints import PositionSetpoint
from petriplan.drone.sim import TICK_S, BackendChoice, Recording, Simulator, rk4_step
from petriplan.errors import InputError

#: ``progress(done_s, total_s)``: simulated seconds done so far, of the whole run.
Progress = Callable[[float, float], None]

_PROGRESS_TICKS = 1000  # report after every simulated second

__all__ = [
    "HoverAnalysis",
    "EqualMotorHold",
    "StepMetrics",
    "ClimbResult",
    "DelayCase",
    "GainCandidate",
    "DelayStudy",
    "hover_analysis",
    "equal_motor_hold",
    "step_metrics",
    "climb",
    "gain_factors_to_gains",
    "search_delay_tolerant_gains",
    "delay_study",
]

#: Gains scaled by the delay search: the position loop ("pos") and velocity loop ("vel"),
#: proportional and integral terms on all three axes.
POS_GAIN_NAMES = tuple(f"posCtlPid.{a}{t}" for a in "xyz" for t in ("Kp", "Ki"))
VEL_GAIN_NAMES = tuple(f"velCtlPid.v{a}{t}" for a in "xyz" for t in ("Kp", "Ki"))


@dataclass(frozen=True)
class HoverAnalysis:
    """Hover point from m g = 4 C_T w^2 and the PWM fit."""

    hover_rpm: float
    hover_pwm: float
    thrust_per_motor_n: float
    max_thrust_to_weight: float
    firmware_thrust_base_pwm: int


@dataclass(frozen=True)
class EqualMotorHold:
    """Open-loop hover with four equal rotors at the analytic hover speed."""

    duration_s: float
    initial_acceleration_norm: float
    max_position_drift_m: float
    max_speed_mps: float
    max_attitude_rad: float


@dataclass(frozen=True)
class StepMetrics:
    """Step-response figures relative to the step start; ``nan`` where undefined."""

    rise_time_s: float
    overshoot_pct: float
    settling_time_s: float
    final_value: float
    final_error: float


@dataclass(frozen=True)
class ClimbResult:
    """Climb from the floor to ``height_m`` (seed Figure 6), sampled every 10 ms."""

    height_m: float
    feedback_delay_s: float
    t_s: np.ndarray
    z_m: np.ndarray
    metrics: StepMetrics
    hover_pwm_measured: float
    recording: Recording = field(repr=False)


@dataclass(frozen=True)
class DelayCase:
    """Hold and step errors for one delay and one gain set."""

    label: str
    gains_label: str
    feedback_delay_s: float
    gain_factors: tuple[tuple[str, float], ...]
    hold_rms_error_m: float
    hold_max_error_m: float
    step_rms_error_m: float
    step_max_error_m: float
    step_metrics: StepMetrics
    settled: bool
    hold_target_m: tuple[float, float, float]
    step_target_m: tuple[float, float, float]
    hold_t_s: np.ndarray = field(repr=False)
    hold_position_m: np.ndarray = field(repr=False)
    step_t_s: np.ndarray = field(repr=False)
    step_position_m: np.ndarray = field(repr=False)


@dataclass(frozen=True)
class GainCandidate:
    """One point of the gain search: scale factors and what they gave."""

    pos_factor: float
    vel_factor: float
    settled: bool
    step_settling_time_s: float
    step_overshoot_pct: float
    hold_rms_error_m: float


@dataclass(frozen=True)
class DelayStudy:
    """Cases side by side, the search behind the tolerant gains, and the set-up."""

    cases: tuple[DelayCase, ...]
    candidates: tuple[GainCandidate, ...]
    tolerant_pos_factor: float
    tolerant_vel_factor: float
    tolerant_gains: ControllerGains
    position_noise_std_m: float
    hold_window_s: tuple[float, float]
    step_window_s: tuple[float, float]

    def to_dict(self) -> dict:
        """A JSON-ready summary (no time series)."""

        def metrics(m: StepMetrics) -> dict:
            return {k: _json_float(getattr(m, k)) for k in m.__dataclass_fields__}

        return {
            "position_noise_std_m": self.position_noise_std_m,
            "hold_window_s": list(self.hold_window_s),
            "step_window_s": list(self.step_window_s),
            "tolerant_gain_factors": {
                "posCtlPid (Kp, Ki)": self.tolerant_pos_factor,
                "velCtlPid (Kp, Ki)": self.tolerant_vel_factor,
            },
            "tolerant_gains": {
                n: float(self.tolerant_gains.value(n)) for n in POS_GAIN_NAMES + VEL_GAIN_NAMES
            },
            "cases": [
                {
                    "label": c.label,
                    "gains_label": c.gains_label,
                    "feedback_delay_s": c.feedback_delay_s,
                    "gains": {k: v for k, v in c.gain_factors},
                    "hold_rms_error_m": c.hold_rms_error_m,
                    "hold_max_error_m": c.hold_max_error_m,
                    "step_rms_error_m": c.step_rms_error_m,
                    "step_max_error_m": c.step_max_error_m,
                    "step_x": metrics(c.step_metrics),
                    "settled": c.settled,
                }
                for c in self.cases
            ],
            "search": [
                {k: _json_float(getattr(g, k)) for k in g.__dataclass_fields__}
                for g in self.candidates
            ],
        }


def _json_float(v):
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    v = float(v)
    return v if math.isfinite(v) else None


def hover_analysis(
    params: CrazyflieParams | None = None, gains: ControllerGains | None = None
) -> HoverAnalysis:
    """The hover rotor speed and PWM from mass and C_T (see :class:`CrazyflieParams`)."""
    p = params or CrazyflieParams()
    g = gains or ControllerGains()
    w = p.hover_rpm()
    w_max = p.pwm_to_rpm(65535)
    return HoverAnalysis(
        hover_rpm=w,
        hover_pwm=p.rpm_to_pwm(w),
        thrust_per_motor_n=p.weight_n / 4.0,
        max_thrust_to_weight=4.0 * p.thrust_coeff_n_per_rpm2 * w_max**2 / p.weight_n,
        firmware_thrust_base_pwm=int(g.posCtlPid.thrustBase),
    )


def equal_motor_hold(
    params: CrazyflieParams | None = None, duration_s: float = 5.0, dt_s: float = 0.001
) -> EqualMotorHold:
    """Integrate (RK4, no controller) from rest at 1 m with all rotors at hover speed."""
    p = params or CrazyflieParams()
    s0 = hover_state((0.0, 0.0, 1.0))[None, :]
    rpm = np.full((1, 4), p.hover_rpm())
    acc0 = float(np.linalg.norm(state_derivative(s0, rpm, p)[0, 3:]))
    s = s0.copy()
    drift = speed = tilt = 0.0
    for _ in range(round(duration_s / dt_s)):
        s = rk4_step(s, rpm, p, dt_s)
        drift = max(drift, float(np.linalg.norm(s[0, 0:3] - s0[0, 0:3])))
        speed = max(speed, float(np.linalg.norm(s[0, 3:6])))
        tilt = max(tilt, float(np.max(np.abs(s[0, 6:9]))))
    return EqualMotorHold(duration_s, acc0, drift, speed, tilt)


def _crossing_time(t: np.ndarray, frac: np.ndarray, level: float) -> float:
    above = np.nonzero(frac >= level)[0]
    if len(above) == 0:
        return math.nan
    i = int(above[0])
    if i == 0:
        return float(t[0])
    f0, f1 = frac[i - 1], frac[i]
    return float(t[i - 1] + (level - f0) / (f1 - f0) * (t[i] - t[i - 1]))


def step_metrics(t_s, y, start: float, target: float, band: float = 0.02) -> StepMetrics:
    """Rise time (10 % to 90 % of the step), overshoot [% of the step] and settling time
    (last exit from the ``band`` fraction of the step around ``target``), all relative to
    ``t_s[0]``.  Settling is ``nan`` if the response is outside the band at the end."""
    t = np.asarray(t_s, dtype=float) - float(np.asarray(t_s)[0])
    y = np.asarray(y, dtype=float)
    span = target - start
    if span == 0:
        raise InputError("the step must have nonzero size", field="target")
    frac = (y - start) / span
    rise = _crossing_time(t, frac, 0.9) - _crossing_time(t, frac, 0.1)
    overshoot = max(0.0, (float(frac.max()) - 1.0) * 100.0)
    outside = np.nonzero(np.abs(y - target) > band * abs(span))[0]
    if len(outside) == 0:
        settling = 0.0
    elif outside[-1] == len(y) - 1:
        settling = math.nan
    else:
        settling = float(t[outside[-1] + 1])
    return StepMetrics(float(rise), overshoot, settling, float(y[-1]), float(y[-1] - target))


def climb(
    height_m: float = 1.9,
    duration_s: float = 20.0,
    *,
    feedback_delay_s: float = 0.0,
    position_noise_std_m: float = 0.0,
    seed: int = 0,
    params: CrazyflieParams | None = None,
    gains: ControllerGains | None = None,
    backend: BackendChoice = "auto",
    progress: Progress | None = None,
) -> ClimbResult:
    """Take off from the floor with a position setpoint at ``height_m`` (seed Figure 6).

    ``progress(done_s, total_s)`` is called after every simulated second."""
    if not (isinstance(height_m, (int, float)) and math.isfinite(height_m) and height_m > 0):
        raise InputError(f"must be a positive number, got {height_m!r}", field="height_m")
    if not (isinstance(duration_s, (int, float)) and math.isfinite(duration_s) and duration_s > 0):
        raise InputError(f"must be a positive number, got {duration_s!r}", field="duration_s")
    sim = Simulator(
        1,
        params,
        gains,
        feedback_delay_s=feedback_delay_s,
        position_noise_std_m=position_noise_std_m,
        rng=seed,
        initial_positions=[[0.0, 0.0, 0.0]],
        backend=backend,
        record=True,
    )
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, height_m))
    _step_reporting(sim, duration_s, progress, 0.0, duration_s)
    rec = sim.recording()
    z = rec.position_m[:, 0, 2]
    last = rec.t_s >= rec.t_s[-1] - 1.0
    return ClimbResult(
        height_m=float(height_m),
        feedback_delay_s=sim.feedback_delay_s,
        t_s=rec.t_s,
        z_m=z,
        metrics=step_metrics(rec.t_s, z, 0.0, height_m),
        hover_pwm_measured=float(rec.motor_pwm[last, 0, :].mean()),
        recording=rec,
    )


def _step_reporting(
    sim: Simulator,
    duration_s: float,
    progress: Progress | None,
    done_before_s: float,
    total_s: float,
) -> None:
    """``sim.step(duration_s)`` one simulated second at a time, calling ``progress`` (with
    the simulated time done of ``total_s``) after each second."""
    ticks = round(duration_s / TICK_S)
    if progress is None:
        sim.advance(ticks)
        return
    start = sim.tick
    while sim.tick - start < ticks:
        sim.advance(min(_PROGRESS_TICKS, ticks - (sim.tick - start)))
        progress(done_before_s + (sim.tick - start) * TICK_S, total_s)


def gain_factors_to_gains(
    pos_factor: float, vel_factor: float, base: ControllerGains | None = None
) -> ControllerGains:
    """``base`` with the position-loop and velocity-loop Kp and Ki scaled."""
    factors = {n: pos_factor for n in POS_GAIN_NAMES}
    factors.update({n: vel_factor for n in VEL_GAIN_NAMES})
    return (base or ControllerGains()).scaled(factors)


@dataclass(frozen=True)
class _Protocol:
    takeoff_s: float = 25.0
    hold_s: float = 10.0
    step_s: float = 15.0
    height_m: float = 1.0
    step_m: float = 1.0

    @property
    def duration_s(self) -> float:
        return self.takeoff_s + self.hold_s + self.step_s


def _run_protocol(
    delay_s: float,
    factors: list[tuple[float, float]],
    noise_m: float,
    seed: int,
    proto: _Protocol,
    params,
    base_gains,
    backend,
    progress: Progress | None = None,
    done_before_s: float = 0.0,
    total_s: float = 0.0,
) -> list[dict]:
    """Fly the hold-then-step protocol for one delay, one drone per gain-factor pair."""
    n = len(factors)
    sim = Simulator(
        n,
        params,
        base_gains,
        feedback_delay_s=delay_s,
        position_noise_std_m=noise_m,
        rng=seed,
        initial_positions=np.zeros((n, 3)),
        backend=backend,
        record=True,
    )
    for i, (fp, fv) in enumerate(factors):
        gains = gain_factors_to_gains(fp, fv, base_gains)
        for name in POS_GAIN_NAMES + VEL_GAIN_NAMES:
            sim.set_param(i, name, gains.value(name))
    hold_target = np.array([0.0, 0.0, proto.height_m])
    step_target = hold_target + [proto.step_m, 0.0, 0.0]
    sim.set_setpoint(None, PositionSetpoint(*hold_target))
    _step_reporting(sim, proto.takeoff_s + proto.hold_s, progress, done_before_s, total_s)
    sim.set_setpoint(None, PositionSetpoint(*step_target))
    _step_reporting(
        sim, proto.step_s, progress, done_before_s + proto.takeoff_s + proto.hold_s, total_s
    )
    rec = sim.recording()
    t = rec.t_s
    t_step = proto.takeoff_s + proto.hold_s
    hold = (t >= proto.takeoff_s) & (t < t_step)
    step = t >= t_step
    tail = t >= t[-1] - 2.0
    out = []
    for i in range(n):
        p = rec.position_m[:, i, :]
        eh = np.linalg.norm(p[hold] - hold_target, axis=1)
        es = np.linalg.norm(p[step] - step_target, axis=1)
        et = np.linalg.norm(p[tail] - step_target, axis=1)
        out.append(
            {
                "hold_rms": float(np.sqrt(np.mean(eh**2))),
                "hold_max": float(eh.max()),
                "step_rms": float(np.sqrt(np.mean(es**2))),
                "step_max": float(es.max()),
                "metrics": step_metrics(t[step], p[step, 0], hold_target[0], step_target[0]),
                "settled": bool(et.max() < 0.05 and eh.max() < 0.05),
                "hold_t": t[hold],
                "hold_p": p[hold],
                "step_t": t[step],
                "step_p": p[step],
                "hold_target": tuple(float(v) for v in hold_target),
                "step_target": tuple(float(v) for v in step_target),
            }
        )
    return out


def search_delay_tolerant_gains(
    feedback_delay_s: float = 0.15,
    pos_factors: tuple[float, ...] = (1.0, 0.7, 0.5, 0.35, 0.25),
    vel_factors: tuple[float, ...] = (1.0, 0.6, 0.4, 0.25, 0.15),
    *,
    position_noise_std_m: float = 0.002,
    seed: int = 0,
    params: CrazyflieParams | None = None,
    gains: ControllerGains | None = None,
    backend: BackendChoice = "auto",
    progress: Progress | None = None,
) -> tuple[GainCandidate, ...]:
    """Scale the position and velocity loops' Kp/Ki on a grid (one drone per grid point, in
    one vectorised run) and report each point; sorted best first: settled ones, then by 2 %
    settling time of the 1 m step.  ``progress(done_s, total_s)``: as in :func:`climb`."""
    grid = list(itertools.product(pos_factors, vel_factors))
    proto = _Protocol()
    runs = _run_protocol(
        feedback_delay_s,
        grid,
        position_noise_std_m,
        seed,
        proto,
        params,
        gains,
        backend,
        progress,
        0.0,
        proto.duration_s,
    )
    cands = [
        GainCandidate(
            fp,
            fv,
            r["settled"],
            r["metrics"].settling_time_s,
            r["metrics"].overshoot_pct,
            r["hold_rms"],
        )
        for (fp, fv), r in zip(grid, runs, strict=True)
    ]

    def key(c: GainCandidate):
        ts = c.step_settling_time_s if math.isfinite(c.step_settling_time_s) else math.inf
        return (not c.settled, ts, c.hold_rms_error_m)

    return tuple(sorted(cands, key=key))


def delay_study(
    delays_s: tuple[float, ...] = (0.01, 0.15),
    *,
    position_noise_std_m: float = 0.002,
    seed: int = 0,
    params: CrazyflieParams | None = None,
    gains: ControllerGains | None = None,
    backend: BackendChoice = "auto",
    progress: Progress | None = None,
) -> DelayStudy:
    """Hold at 1 m then a 1 m step in x, for each delay with the firmware gains and with
    the gains that :func:`search_delay_tolerant_gains` finds for the longest delay.

    Protocol: take off from the floor to (0, 0, 1) m, settle 25 s, measure the hold error
    for 10 s, then step to (1, 0, 1) m and measure 15 s.  Errors are 3-D distances from the
    setpoint.  Position noise (default 2 mm) comes from the same seed for every delay, so a
    gain set sees the same noise sequence at each delay and the delay is the only difference.
    ``progress(done_s, total_s)`` counts the simulated seconds of every run (the search, then
    one run per delay).
    """
    for d in delays_s:
        if not (isinstance(d, (int, float)) and math.isfinite(d) and d >= 0):
            raise InputError(f"delays must be >= 0, got {d!r}", field="delays_s")
    proto = _Protocol()
    longest = max(delays_s)
    total_s = proto.duration_s * (1 + len(delays_s))
    search_progress = None if progress is None else (lambda d, _t: progress(d, total_s))
    cands = search_delay_tolerant_gains(
        longest,
        position_noise_std_m=position_noise_std_m,
        seed=seed,
        params=params,
        gains=gains,
        backend=backend,
        progress=search_progress,
    )
    best = cands[0]
    tuned_label = f"pos x{best.pos_factor:g} vel x{best.vel_factor:g}"
    sets = [(1.0, 1.0, "firmware gains"), (best.pos_factor, best.vel_factor, tuned_label)]
    cases = []
    for j, d in enumerate(delays_s):
        runs = _run_protocol(
            d,
            [(fp, fv) for fp, fv, _ in sets],
            position_noise_std_m,
            seed,
            proto,
            params,
            gains,
            backend,
            progress,
            (1 + j) * proto.duration_s,
            total_s,
        )
        for (fp, fv, gains_label), r in zip(sets, runs, strict=True):
            cases.append(
                DelayCase(
                    label=f"{d * 1000:.0f} ms, {gains_label}",
                    gains_label=gains_label,
                    feedback_delay_s=d,
                    gain_factors=(("posCtlPid (Kp, Ki)", fp), ("velCtlPid (Kp, Ki)", fv)),
                    hold_rms_error_m=r["hold_rms"],
                    hold_max_error_m=r["hold_max"],
                    step_rms_error_m=r["step_rms"],
                    step_max_error_m=r["step_max"],
                    step_metrics=r["metrics"],
                    settled=r["settled"],
                    hold_target_m=r["hold_target"],
                    step_target_m=r["step_target"],
                    hold_t_s=r["hold_t"],
                    hold_position_m=r["hold_p"],
                    step_t_s=r["step_t"],
                    step_position_m=r["step_p"],
                )
            )
    t_step = proto.takeoff_s + proto.hold_s
    return DelayStudy(
        tuple(cases),
        cands,
        best.pos_factor,
        best.vel_factor,
        gain_factors_to_gains(best.pos_factor, best.vel_factor, gains),
        position_noise_std_m,
        (proto.takeoff_s, t_step),
        (t_step, t_step + proto.step_s),
    )
