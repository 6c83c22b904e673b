"""Vectorised simulator of N Crazyflies: physics, motors, estimate, firmware-like control.

One call of :meth:`Simulator.advance` runs whole firmware ticks of 1 ms.  In each tick, for
every drone at once:

1. the true position and world velocity enter a delay line (``feedback_delay_s``, rounded
   to whole ticks); the estimate fed to the position and velocity loops is the delayed value
   plus optional Gaussian noise.  A drone that has received external positions
   (:meth:`Simulator.set_external_position`) uses the estimator of
   :mod:`petriplan.drone.estimator` instead.  Attitude is taken undelayed (an on-board IMU
   estimate); the gyro gets optional noise;
2. the IMU: gyro and accelerometer samples with the BMI088's noise (on by default), and the
   attitude estimate's error; the controller of :mod:`petriplan.drone.control` runs
   (position/velocity at 100 Hz, attitude/rate at 500 Hz, from ``stabilizerStep`` 1) and the
   legacy mixer, the battery compensation and the cap set four PWM ratios
   (:mod:`petriplan.drone.battery`); the motors turn at the battery's voltage;
3. the physics advances ``1 ms / dt_physics_s`` RK4 steps of :mod:`petriplan.drone.model`
   with first-order motors (``tau_up`` speeding up, ``tau_down`` slowing down; the motor
   speed is integrated exactly at the RK4 stage times);
4. ground contact: a drone that would go below z = 0 is put on the floor, levelled and
   stopped (no bounce, no sliding), so a drone with motors off rests on the floor and lifts
   off as soon as its thrust exceeds its weight;
5. the battery discharges, and every 100 ms the power management updates ``pm.*``.

The tick itself is :func:`petriplan.drone.kernel.tick_kernel`; the log variables are
:mod:`petriplan.drone.logs`.

The per-tick kernel is written once; it runs on numpy arrays (all drones per operation) or,
when numba is installed, compiled and looped per drone (``backend="auto"``/``"numba"``).
Both give the same numbers to rounding (see the tests).  Randomness comes only from the
``rng`` given (a ``numpy.random.Generator`` or a seed; default seed 0).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np

from petriplan.drone import battery as bat_mod
from petriplan.drone import control as ctl
from petriplan.drone import estimator as est_mod
from petriplan.drone.control import (
    ReadOnlyParamError,
    param_spec,
)
from petriplan.drone.kernel import (
    ACCEL_NOISE_STD_G,
    GYRO_NOISE_STD_DPS,
    N_NOISE,
    SK_SIG_POS,
    TICK_S,
    advance_numba,
    advance_python,
    rk4_step,
    simulation_constants,
    world_velocity_kernel,
)
from petriplan.drone.logs import LOG_NAMES, LOG_VARIABLES, drone_log, swarm_log
from petriplan.drone.model import (
    HAVE_NUMBA,
    physics_constants,
)
from petriplan.drone.params import ControllerGains, CrazyflieParams
from petriplan.drone.setpoints import (
    Setpoint,
    StopSetpoint,
)
from petriplan.errors import InputError, InternalError, OptionalDependencyError

__all__ = [
    "Simulator",
    "Recording",
    "LOG_VARIABLES",
    "rk4_step",
    "TICK_S",
    "BackendChoice",
    "BACKENDS",
]

#: What ``Simulator(backend=...)`` accepts; ``"auto"`` is numba when it is installed.
BackendChoice = Literal["auto", "numba", "numpy"]
BACKENDS: tuple[str, ...] = get_args(BackendChoice)
#: The kernel a simulator runs.
Backend = Literal["numba", "numpy"]

#: Longest run of ticks inside one compiled call (1 s simulated): :meth:`Simulator.advance`
#: returns to the interpreter between runs, where signal handlers (Ctrl-C) get their turn.
MAX_TICKS_PER_CALL = 1000


@dataclass(frozen=True)
class Recording:
    """Sampled trajectories: ``t_s (T,)``, ``position_m``/``velocity_mps``/``euler_deg``
    ``(T, N, 3)`` (world frame; ENU ZYX angles, positive pitch = nose down) and
    ``motor_pwm (T, N, 4)``."""

    t_s: np.ndarray
    position_m: np.ndarray
    velocity_mps: np.ndarray
    euler_deg: np.ndarray
    motor_pwm: np.ndarray


def _check_number(value, field: str, *, minimum: float = 0.0, strict: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError(f"must be a number, got {value!r}", field=field)
    value = float(value)
    if not math.isfinite(value) or value < minimum or (strict and value == minimum):
        op = ">" if strict else ">="
        raise InputError(f"must be finite and {op} {minimum}, got {value}", field=field)
    return value


def _check_n_drones(n_drones: object) -> int:
    if isinstance(n_drones, bool) or not isinstance(n_drones, (int, np.integer)) or n_drones < 1:
        raise InputError(f"must be a positive integer, got {n_drones!r}", field="n_drones")
    return int(n_drones)


def _substeps(dt_physics_s: float) -> tuple[float, int]:
    """The RK4 step and the number of them in one tick (it must divide the tick)."""
    dt = _check_number(dt_physics_s, "dt_physics_s", strict=True)
    nsub = round(TICK_S / dt)
    if nsub < 1 or abs(nsub * dt - TICK_S) > 1e-12:
        raise InputError(f"must divide the 1 ms tick, got {dt}", field="dt_physics_s")
    return dt, nsub


def _make_rng(rng: np.random.Generator | int | None) -> np.random.Generator:
    if rng is None or isinstance(rng, (int, np.integer)):
        return np.random.default_rng(0 if rng is None else int(rng))
    if not isinstance(rng, np.random.Generator):
        raise InputError("must be a numpy.random.Generator or an integer seed", field="rng")
    return rng


def _choose_backend(backend: object) -> Backend:
    """The kernel to run: ``"numba"`` or ``"numpy"``."""
    if backend not in BACKENDS:
        raise InputError(f"must be 'auto', 'numba' or 'numpy', got {backend!r}", field="backend")
    if backend == "numba" and not HAVE_NUMBA:
        raise OptionalDependencyError("numba", "the compiled simulator backend")
    use_numba = backend == "numba" or (backend == "auto" and HAVE_NUMBA)
    return "numba" if use_numba else "numpy"


def _initial_pose(n: int, initial_positions, initial_yaw_deg) -> tuple[np.ndarray, np.ndarray]:
    """Checked ``(n, 3)`` start positions (none below the floor) and ``(n,)`` yaws [deg]."""
    if initial_positions is None:
        pos = np.zeros((n, 3))
        pos[:, 0] = 0.5 * np.arange(n)
    else:
        pos = np.asarray(initial_positions, dtype=float)
        if pos.shape != (n, 3) or not np.all(np.isfinite(pos)):
            raise InputError(f"must be a finite ({n}, 3) array", field="initial_positions")
        pos = np.maximum(pos, [-np.inf, -np.inf, 0.0])
    yaw = np.zeros(n) if initial_yaw_deg is None else np.asarray(initial_yaw_deg, dtype=float)
    if yaw.shape != (n,) or not np.all(np.isfinite(yaw)):
        raise InputError(f"must be a finite ({n},) array", field="initial_yaw_deg")
    return pos, yaw


def _battery_charge(charge, n: int) -> np.ndarray:
    """Checked ``(n,)`` initial states of charge in (0, 1]."""
    try:
        c = np.broadcast_to(np.asarray(charge, dtype=float), (n,)).copy()
    except (TypeError, ValueError):
        raise InputError(f"must be a number or ({n},) numbers", field="battery_charge") from None
    if not np.all(np.isfinite(c)) or np.any(c <= 0.0) or np.any(c > 1.0):
        raise InputError("must be in (0, 1]", field="battery_charge")
    return c


def _record_interval(record_every_s: float) -> int:
    """The recording interval in whole ticks."""
    every = _check_number(record_every_s, "record_every_s", strict=True)
    ticks = round(every / TICK_S)
    if ticks < 1 or abs(ticks * TICK_S - every) > 1e-9:
        raise InputError(f"must be a whole number of ms, got {every}", field="record_every_s")
    return ticks


class Simulator:
    """N Crazyflies with the firmware's PID controller, stepped together.

    Parameters
    ----------
    n_drones : int
        Number of drones N.
    params : CrazyflieParams, optional
        Airframe constants (shared by all drones).
    gains : ControllerGains, optional
        Initial controller parameters (copied per drone, then changeable with
        :meth:`set_param`).
    dt_physics_s : float
        RK4 step; must divide the 1 ms tick (0.001, 0.0005, ...).
    feedback_delay_s : float
        Delay of the position/velocity estimate (rounded to whole ms).
    position_noise_std_m, velocity_noise_std_mps : float
        White Gaussian noise added to the position/velocity estimate fed to the controller
        (drawn every tick; default 0).
    gyro_noise_std_dps, accel_noise_std_g : float, optional
        The IMU's white noise per tick (gyro [deg/s], accelerometer [g]); default the
        BMI088's (:data:`petriplan.drone.kernel.GYRO_NOISE_STD_DPS`, 0.13 deg/s, and
        ``ACCEL_NOISE_STD_G``, 1.0 mg); 0 disables.  The gyro feeds the rate loop, both drive
        the error of the attitude estimate the controller and the logs see.
    rng : numpy.random.Generator or int, optional
        Generator or seed for the noise (default: seed 0).
    initial_positions : array_like, optional
        ``(N, 3)`` start positions [m]; default a 0.5 m grid line on the floor along x.
    initial_yaw_deg : array_like, optional
        ``(N,)`` start yaws [deg].
    backend : {"auto", "numba", "numpy"}
        The kernel; ``"auto"`` is numba if installed.
    record : bool
        Keep a :class:`Recording` sampled every ``record_every_s`` (whole ms).
    record_every_s : float
        Sampling interval of the recording.
    battery_charge : float or array_like
        Initial state of charge of each drone's battery, in (0, 1] (default full); the
        capacity and the rest of the battery model are in ``params``
        (:mod:`petriplan.drone.battery`).
    thrust_compensation : bool
        The firmware's battery-voltage thrust compensation (on by default, as in the
        firmware built for 2.1+ propellers).

    Raises
    ------
    InputError
        For a bad argument.
    OptionalDependencyError
        For ``backend="numba"`` without numba installed.
    """

    def __init__(
        self,
        n_drones: int = 1,
        params: CrazyflieParams | None = None,
        gains: ControllerGains | None = None,
        *,
        dt_physics_s: float = TICK_S,
        feedback_delay_s: float = 0.0,
        position_noise_std_m: float = 0.0,
        velocity_noise_std_mps: float = 0.0,
        gyro_noise_std_dps: float | None = None,
        accel_noise_std_g: float | None = None,
        rng: np.random.Generator | int | None = None,
        initial_positions=None,
        initial_yaw_deg=None,
        backend: BackendChoice = "auto",
        record: bool = False,
        record_every_s: float = 0.01,
        battery_charge=1.0,
        thrust_compensation: bool = True,
    ) -> None:
        self._n = _check_n_drones(n_drones)
        self._params = params or CrazyflieParams()
        self._gains = gains or ControllerGains()
        dt, self._nsub = _substeps(dt_physics_s)
        self._delay_s = _check_number(feedback_delay_s, "feedback_delay_s")
        self._delay_ticks = round(self._delay_s / TICK_S)
        sig_p = _check_number(position_noise_std_m, "position_noise_std_m")
        sig_v = _check_number(velocity_noise_std_mps, "velocity_noise_std_mps")
        if gyro_noise_std_dps is None:
            gyro_noise_std_dps = GYRO_NOISE_STD_DPS
        if accel_noise_std_g is None:
            accel_noise_std_g = ACCEL_NOISE_STD_G
        sig_g = _check_number(gyro_noise_std_dps, "gyro_noise_std_dps")
        sig_a = _check_number(accel_noise_std_g, "accel_noise_std_g") * self._params.gravity_mps2
        self._noisy = (sig_p + sig_v + sig_g + sig_a) > 0.0
        self._estimate_noisy = (sig_p + sig_v) > 0.0
        self._rng = _make_rng(rng)
        self._backend = _choose_backend(backend)

        n = self._n
        pos, yaw = _initial_pose(n, initial_positions, initial_yaw_deg)
        self._x = np.zeros((12, n))
        self._x[0:3] = pos.T
        self._x[8] = np.radians(yaw)
        self._rpm = np.zeros((4, n))
        self._pwm = np.zeros((4, n))
        self._mem = ctl.initial_control_memory(n)
        self._prm = ctl.param_table(self._gains, n)
        self._sp = np.repeat(StopSetpoint().encode()[:, None], n, axis=1)
        self._setpoints: list[Setpoint] = [StopSetpoint()] * n
        self._hist = np.zeros((self._delay_ticks + 1, 6, n))
        self._hist[:, 0:3, :] = pos.T[None]
        self._k = physics_constants(self._params)
        self._sk = simulation_constants(self._params, dt, sig_p, sig_v, sig_g, sig_a)
        self._fc = ctl.lowpass_coefficients()
        self._zero_noise = np.zeros((1, N_NOISE, n))
        self._est = est_mod.initial_estimator_state(n)
        self._bk = bat_mod.battery_constants(self._params, thrust_compensation)
        self._bat = bat_mod.initial_battery_state(n, _battery_charge(battery_charge, n), self._bk)
        self._tick = 0
        self._pending_reset_clear = np.zeros(n, dtype=bool)

        self._record_every = 0
        self._rec: dict[str, list[np.ndarray]] | None = None
        if record:
            self._record_every = _record_interval(record_every_s)
            self._rec = {"t": [], "pos": [], "vel": [], "eul": [], "pwm": []}
            self._record_sample()

    # -- read-only views --------------------------------------------------------------
    @property
    def n_drones(self) -> int:
        return self._n

    @property
    def params(self) -> CrazyflieParams:
        return self._params

    @property
    def backend(self) -> Backend:
        """``"numba"`` or ``"numpy"``: the kernel in use."""
        return self._backend

    @property
    def time_s(self) -> float:
        return self._tick * TICK_S

    @property
    def tick(self) -> int:
        """Firmware ticks (ms) run so far."""
        return self._tick

    @property
    def feedback_delay_s(self) -> float:
        """The delay actually applied (whole ticks)."""
        return self._delay_ticks * TICK_S

    @property
    def state(self) -> np.ndarray:
        """A copy of the ``(N, 12)`` true states (see :mod:`petriplan.drone.model`)."""
        return self._x.T.copy()

    @property
    def positions_m(self) -> np.ndarray:
        return self._x[0:3].T.copy()

    @property
    def motor_pwm(self) -> np.ndarray:
        """``(N, 4)`` PWM ratios m1..m4 of the last tick."""
        return self._pwm.T.copy()

    @property
    def motor_rpm(self) -> np.ndarray:
        """``(N, 4)`` rotor speeds [RPM]."""
        return self._rpm.T.copy()

    # -- commands ---------------------------------------------------------------------
    def _indices(self, drones) -> np.ndarray:
        if drones is None:
            return np.arange(self._n)
        try:
            idx = np.arange(self._n)[drones]
        except (IndexError, TypeError, ValueError):
            raise InputError(
                f"not a drone index, slice or mask for {self._n} drones: {drones!r}", field="drone"
            ) from None
        idx = np.atleast_1d(idx)
        if isinstance(drones, (int, np.integer)) and not -self._n <= drones < self._n:
            raise InputError(f"drone index {drones} out of range", field="drone")
        return idx

    def set_setpoint(self, drones, setpoint: Setpoint) -> None:
        """Give ``setpoint`` to some drones; it holds until replaced.

        Parameters
        ----------
        drones : int, slice, sequence, boolean mask or None
            The drones (``None``: all).
        setpoint : Setpoint
            One of the setpoint classes of :mod:`petriplan.drone.setpoints`.

        Raises
        ------
        InputError
            For a selection that names no drones of this simulator or a non-setpoint.
        """
        if not isinstance(setpoint, Setpoint):
            raise InputError(f"not a setpoint: {setpoint!r}", field="setpoint")
        idx = self._indices(drones)
        self._sp[:, idx] = setpoint.encode()[:, None]
        for i in idx:
            self._setpoints[int(i)] = setpoint

    def setpoint(self, drone: int) -> Setpoint:
        return self._setpoints[int(self._indices(drone)[0])]

    def set_state(self, drones, state) -> None:
        """Teleport drones to ``(12,)`` or ``(len(drones), 12)`` states; the delay line is
        refilled with the new position and velocity (the controller memory is kept)."""
        idx = self._indices(drones)
        s = np.broadcast_to(np.asarray(state, dtype=float), (len(idx), 12))
        if not np.all(np.isfinite(s)):
            raise InputError("state must be finite", field="state")
        self._x[:, idx] = s.T
        vel = np.asarray(world_velocity_kernel(self._x[:, idx]))
        self._hist[:, 0:3, idx] = s[:, 0:3].T[None]
        self._hist[:, 3:6, idx] = vel[None]

    # -- parameters -------------------------------------------------------------------
    def get_param(self, drone: int, full_name: str) -> float | int:
        """Current value of ``"group.name"`` on one drone (int for integer types)."""
        spec = param_spec(full_name)
        i = int(self._indices(drone)[0])
        value = self._prm[ctl.PARAM_INDEX[full_name], i]
        return float(value) if spec.c_type == "float" else int(value)

    def set_param(self, drones, full_name: str, value: float) -> float | int:
        """Set ``"group.name"`` on the selected drones; takes effect at the next tick.

        Returns
        -------
        float or int
            The value as stored (float32-rounded, or an integer).

        Raises
        ------
        UnknownParamError
            For an unknown name (it is also a ``KeyError``).
        ReadOnlyParamError
            For a read-only parameter.
        InputError
            For a value the parameter's C type cannot hold.
        """
        spec = param_spec(full_name)
        if spec.read_only:
            raise ReadOnlyParamError("parameter is read-only", field=full_name)
        stored = spec.coerce(value)
        idx = self._indices(drones)
        row = ctl.PARAM_INDEX[full_name]
        self._prm[row, idx] = stored
        if row == ctl.P_RESET_ESTIMATION:
            self._pending_reset_clear[idx] = stored != 0
            if stored != 0:
                act = idx[self._est[est_mod.E_ACTIVE, idx] != 0.0]
                est_mod.reset_estimator(self._est, act, self._prm)
                est_mod.reset_yaw(self._est, act, np.degrees(self._x[8, act]), self._prm)
        return stored if spec.c_type == "float" else int(stored)

    def reboot(self, drones) -> None:
        """A power cycle of the selected drones where they are: motors off (stop setpoint),
        controller and estimator re-initialised, external positions forgotten, the
        boot-time parameters (the attitude/rate filter switches and cut-offs) read anew, the
        power management restarted (a shut-down drone is back on, with the charge it had).
        Parameters keep their values: a CRTP layer restores the firmware defaults first."""
        idx = self._indices(drones)
        self.set_setpoint(idx, StopSetpoint())
        self._mem[:, idx] = ctl.initial_control_memory(len(idx))
        ctl.latch_boot_parameters(self._prm, idx)
        self._est[:, idx] = est_mod.initial_estimator_state(len(idx))
        bat_mod.restart_power_management(self._bat, idx, self._tick)
        self._pwm[:, idx] = 0.0

    # -- external positions -----------------------------------------------------------
    def set_external_position(
        self, drones, position_m, *, std_m: float | None = None, quaternion=None
    ) -> None:
        """Fuse an external position (mocap, cflib's ``send_extpos`` / ``send_extpose``) into
        the estimate of the selected drones, now (between ticks: as it arrives).

        From its first external position on, a drone's controller uses the estimator of
        :mod:`petriplan.drone.estimator` (IMU prediction, one update per measurement) instead
        of the true state; a late measurement makes the estimate lag as on the drone.

        Parameters
        ----------
        drones : int, slice, sequence, boolean mask or None
            The drones (``None``: all).
        position_m : array_like
            ``(3,)`` or ``(len(drones), 3)`` measured world positions [m].
        std_m : float, optional
            Standard deviation of the measurement [m]; default each drone's
            ``locSrv.extPosStdDev`` (the firmware's, since extpos packets carry none).
        quaternion : array_like, optional
            ``(4,)`` or ``(len(drones), 4)`` measured attitude ``(qx, qy, qz, qw)``; its yaw
            corrects the yaw estimate (std ``locSrv.extQuatStdDev``).

        Raises
        ------
        InputError
            For a bad selection, a non-finite position or quaternion, a negative std, or a
            drone selected twice.
        """
        idx = self._indices(drones)
        if len(np.unique(idx)) != len(idx):
            raise InputError("a drone is selected twice", field="drone")
        pos = est_mod.check_positions(position_m, len(idx))
        std = np.full(len(idx), np.nan)
        if std_m is not None:
            std[:] = _check_number(std_m, "std_m", strict=True)
        yaw = None
        if quaternion is not None:
            yaw = est_mod.quaternion_yaw_deg(quaternion, len(idx))
        est_mod.update_position(self._est, idx, pos, std, self._prm)
        if yaw is not None:
            true_yaw = np.degrees(self._x[8, idx])
            est_mod.update_yaw(self._est, idx, yaw, true_yaw, self._prm)

    @property
    def external_position_active(self) -> np.ndarray:
        """``(N,)`` booleans: the drones whose estimate comes from external positions."""
        return self._est[est_mod.E_ACTIVE] != 0.0

    def clear_external_position(self, drones) -> None:
        """Return the selected drones to the simulator's own (true-state) estimate, as after a
        power cycle; their estimator restarts from its reset state at the next external
        position."""
        idx = self._indices(drones)
        fresh = est_mod.initial_estimator_state(len(idx))
        self._est[: est_mod.E_ATT, idx] = fresh[: est_mod.E_ATT]

    # -- time -------------------------------------------------------------------------
    def step(self, duration_s: float) -> None:
        """Advance by ``duration_s`` (rounded to whole 1 ms ticks)."""
        self.advance(round(_check_number(duration_s, "duration_s") / TICK_S))

    def advance(self, n_ticks: int) -> None:
        """Run ``n_ticks`` firmware ticks of 1 ms (each ``1 ms / dt_physics_s`` RK4 steps)."""
        if isinstance(n_ticks, bool) or not isinstance(n_ticks, (int, np.integer)) or n_ticks < 0:
            raise InputError(f"must be a non-negative integer, got {n_ticks!r}", field="n_ticks")
        remaining = int(n_ticks)
        while remaining > 0:
            # the compiled loop does not see signals: come back to Python at least every
            # simulated second, so Ctrl-C / SIGTERM stop a long run within a few milliseconds
            chunk = min(remaining, MAX_TICKS_PER_CALL)
            if self._rec is not None:
                chunk = min(chunk, self._record_every - self._tick % self._record_every)
            self._run(chunk)
            remaining -= chunk
            if self._rec is not None and self._tick % self._record_every == 0:
                self._record_sample()
        if n_ticks and self._pending_reset_clear.any():
            self._prm[ctl.P_RESET_ESTIMATION, self._pending_reset_clear] = 0.0
            self._pending_reset_clear[:] = False

    def warm_up(self) -> None:
        """Compile (or load from numba's cache) the kernel now, without moving the clock, so
        the first real step is not seconds late (a server calls this before it answers)."""
        if self._backend == "numba":
            self._run(0)

    def _run(self, n: int) -> None:
        if self._noisy and self._estimate_noisy:
            noise = self._rng.standard_normal((n, N_NOISE, self._n))
            use = 1
        elif self._noisy:  # IMU noise only (the default): draw its 6 channels, half the cost
            noise = np.zeros((n, N_NOISE, self._n))
            noise[:, 6:] = self._rng.standard_normal((n, N_NOISE - 6, self._n))
            use = 1
        else:
            noise, use = self._zero_noise, 0
        run = advance_python
        if self._backend == "numba":
            if advance_numba is None:
                raise InternalError("the numba backend was chosen without numba")
            run = advance_numba
        run(
            n,
            self._tick,
            self._x,
            self._rpm,
            self._pwm,
            self._mem,
            self._prm,
            self._sp,
            self._hist,
            noise,
            use,
            self._est,
            self._bat,
            self._delay_ticks,
            self._nsub,
            self._k,
            self._sk,
            self._fc,
            self._bk,
        )
        self._tick += n

    # -- outputs ----------------------------------------------------------------------
    def _record_sample(self) -> None:
        if self._rec is None:
            raise InternalError("_record_sample called on a simulator that does not record")
        self._rec["t"].append(np.array(self.time_s))
        self._rec["pos"].append(self._x[0:3].T.copy())
        self._rec["vel"].append(np.stack(world_velocity_kernel(self._x), axis=1))
        self._rec["eul"].append(np.degrees(self._x[6:9].T))
        self._rec["pwm"].append(self._pwm.T.copy())

    def recording(self) -> Recording:
        """The samples so far (raises :class:`InputError` if ``record`` was not set)."""
        if self._rec is None:
            raise InputError("the simulator was created with record=False", field="record")
        r = self._rec
        return Recording(
            np.array(r["t"]),
            np.array(r["pos"]),
            np.array(r["vel"]),
            np.array(r["eul"]),
            np.array(r["pwm"]),
        )

    def log_variables(self, drone: int) -> dict[str, float]:
        """Firmware log variables of one drone (names and meaning in
        :mod:`petriplan.drone.logs`, :data:`LOG_VARIABLES`)."""
        i = int(self._indices(drone)[0])
        return drone_log(
            self._x[:, i],
            self._mem[:, i],
            self._est[:, i],
            self._bat[:, i],
            self._pwm[:, i],
            self._sp[:, i],
            float(self._sk[SK_SIG_POS]),
        )

    def log_snapshot(self, names: Iterable[str] | None = None) -> dict[str, np.ndarray]:
        """Firmware log variables of every drone now, ``name -> (N,)`` array (drone ``i`` at
        ``[i]``, equal to ``log_variables(i)[name]``), for ``names`` only (default: all of
        :data:`~petriplan.drone.logs.LOG_VARIABLES`); one numpy pass per variable.

        Raises
        ------
        InputError
            A name that is not a log variable of the simulator.
        """
        wanted = None if names is None else tuple(names)
        if wanted is not None:
            unknown = [n for n in wanted if n not in LOG_NAMES]
            if unknown:
                raise InputError(f"no log variable {unknown[0]!r}", field="names")
        return swarm_log(
            self._x,
            self._mem,
            self._est,
            self._bat,
            self._pwm,
            self._sp,
            float(self._sk[SK_SIG_POS]),
            wanted,
        )
