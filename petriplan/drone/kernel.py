"""The simulator's per-tick kernel: estimate, controller, mixer, motors and RK4 physics.

:func:`tick_kernel` is one 1 ms firmware tick, written once for one drone (scalars, compiled
with numba) or all drones (numpy rows).  :func:`advance_python` and :data:`advance_numba` run
it for many ticks; :class:`petriplan.drone.sim.Simulator` owns the arrays they update.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np

from petriplan.drone import controllers
from petriplan.drone.battery import (
    B_STATE,
    B_SUPPLY,
    B_VBAT,
    BK_LAW_V,
    PM_SHUTDOWN,
    battery_tick,
    compensate_kernel,
)
from petriplan.drone.control import (
    C_EST,
    C_OTHER,
    cap_angle,
    controller_kernel,
    mixer_uncapped,
    power_cap,
)
from petriplan.drone.estimator import (
    E_ACCM,
    E_ACTIVE,
    E_ATT,
    E_GYRO,
    E_POS,
    E_VEL,
    estimator_tick,
)
from petriplan.drone.model import (
    HAVE_NUMBA,
    K_G,
    K_MASS,
    any_true,
    derivative_kernel,
    inputs_kernel,
    jitable,
    numba,
    pwm_rpm_kernel,
    select,
    state_derivative,
)
from petriplan.drone.params import MAIN_LOOP_RATE_HZ, CrazyflieParams
from petriplan.drone.registry import P_MOTOR_SET, P_MOTOR_SET_ENABLE

__all__ = [
    "TICK_S",
    "N_NOISE",
    "tick_kernel",
    "advance_python",
    "advance_numba",
    "world_velocity_kernel",
    "simulation_constants",
    "rk4_step",
]

#: Length of one firmware tick (the main loop runs at 1 kHz).
TICK_S = 1.0 / MAIN_LOOP_RATE_HZ

# Simulation-constant vector indices.
SK_DT, SK_EUP_H, SK_EUP_F, SK_EDN_H, SK_EDN_F = range(5)
SK_SIG_POS, SK_SIG_VEL, SK_SIG_GYRO, SK_SIG_ACC = range(5, 9)
N_SK = 9
#: Gaussian samples per drone and tick: position 3, velocity 3, gyro 3, accelerometer 3.
N_NOISE = 12
#: BMI088 datasheet noise densities (typical): gyro 0.014 deg/s/sqrt(Hz), accelerometer
#: 175 ug/sqrt(Hz); over the firmware's second-order low-passes (sensors_bmi088_bmi388.c:
#: gyro 80 Hz, accelerometer 30 Hz; noise bandwidth about 1.11 times the cut-off) they leave
#: the standard deviations below, drawn white every tick.
GYRO_NOISE_STD_DPS = 0.014 * math.sqrt(1.11 * 80.0)
ACCEL_NOISE_STD_G = 175e-6 * math.sqrt(1.11 * 30.0)
#: Rate [1/s] at which the estimator's gravity reference pulls a roll/pitch error back
#: (sensfusion6.c's proportional gain 2 * 0.4 on half the error); yaw has no reference.
ATTITUDE_CORRECTION_PER_S = 0.4


def simulation_constants(
    p: CrazyflieParams, dt: float, sig_p: float, sig_v: float, sig_g: float, sig_a: float
) -> np.ndarray:
    """The kernel's constant vector (indices ``SK_*``): step, motor decay factors, noise."""
    sk = np.zeros(N_SK)
    sk[SK_DT] = dt
    sk[SK_EUP_H] = math.exp(-0.5 * dt / p.motor_tau_up_s)
    sk[SK_EUP_F] = math.exp(-dt / p.motor_tau_up_s)
    sk[SK_EDN_H] = math.exp(-0.5 * dt / p.motor_tau_down_s)
    sk[SK_EDN_F] = math.exp(-dt / p.motor_tau_down_s)
    sk[SK_SIG_POS] = sig_p
    sk[SK_SIG_VEL] = sig_v
    sk[SK_SIG_GYRO] = sig_g
    sk[SK_SIG_ACC] = sig_a
    return sk


@jitable
def _motor_stage(cmd, rpm, sk):
    """Rotor speed at half and full substep for a constant command (exact first order)."""
    up = cmd > rpm
    eh = select(up, sk[SK_EUP_H], sk[SK_EDN_H])
    ef = select(up, sk[SK_EUP_F], sk[SK_EDN_F])
    return cmd + (rpm - cmd) * eh, cmd + (rpm - cmd) * ef


@jitable
def _eval(b, d, h, ua, k):
    return derivative_kernel(
        b[3] + h * d[3],
        b[4] + h * d[4],
        b[5] + h * d[5],
        b[6] + h * d[6],
        b[7] + h * d[7],
        b[8] + h * d[8],
        b[9] + h * d[9],
        b[10] + h * d[10],
        b[11] + h * d[11],
        ua[0],
        ua[1],
        ua[2],
        ua[3],
        k,
    )


@jitable
def _physics_substep(x, rpm, c1, c2, c3, c4, k, sk):
    """One RK4 step of the rigid body with the motors, then ground contact (in place)."""
    h = sk[SK_DT]
    a1, e1 = _motor_stage(c1, rpm[0], sk)
    a2, e2 = _motor_stage(c2, rpm[1], sk)
    a3, e3 = _motor_stage(c3, rpm[2], sk)
    a4, e4 = _motor_stage(c4, rpm[3], sk)
    u0 = inputs_kernel(rpm[0], rpm[1], rpm[2], rpm[3], k)
    uh = inputs_kernel(a1, a2, a3, a4, k)
    ue = inputs_kernel(e1, e2, e3, e4, k)
    b = (x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9], x[10], x[11])
    d1 = derivative_kernel(
        b[3], b[4], b[5], b[6], b[7], b[8], b[9], b[10], b[11], u0[0], u0[1], u0[2], u0[3], k
    )
    d2 = _eval(b, d1, 0.5 * h, uh, k)
    d3 = _eval(b, d2, 0.5 * h, uh, k)
    d4 = _eval(b, d3, h, ue, k)
    new = (
        b[0] + h / 6.0 * (d1[0] + 2.0 * d2[0] + 2.0 * d3[0] + d4[0]),
        b[1] + h / 6.0 * (d1[1] + 2.0 * d2[1] + 2.0 * d3[1] + d4[1]),
        b[2] + h / 6.0 * (d1[2] + 2.0 * d2[2] + 2.0 * d3[2] + d4[2]),
        b[3] + h / 6.0 * (d1[3] + 2.0 * d2[3] + 2.0 * d3[3] + d4[3]),
        b[4] + h / 6.0 * (d1[4] + 2.0 * d2[4] + 2.0 * d3[4] + d4[4]),
        b[5] + h / 6.0 * (d1[5] + 2.0 * d2[5] + 2.0 * d3[5] + d4[5]),
        b[6] + h / 6.0 * (d1[6] + 2.0 * d2[6] + 2.0 * d3[6] + d4[6]),
        b[7] + h / 6.0 * (d1[7] + 2.0 * d2[7] + 2.0 * d3[7] + d4[7]),
        b[8] + h / 6.0 * (d1[8] + 2.0 * d2[8] + 2.0 * d3[8] + d4[8]),
        b[9] + h / 6.0 * (d1[9] + 2.0 * d2[9] + 2.0 * d3[9] + d4[9]),
        b[10] + h / 6.0 * (d1[10] + 2.0 * d2[10] + 2.0 * d3[10] + d4[10]),
        b[11] + h / 6.0 * (d1[11] + 2.0 * d2[11] + 2.0 * d3[11] + d4[11]),
    )
    for i in range(12):
        x[i] = new[i]
    grounded = new[2] < 0.0
    if any_true(grounded):
        x[2] = select(grounded, 0.0, new[2])
        for i in range(3, 12):
            if i != 8:
                x[i] = select(grounded, 0.0, new[i])
    rpm[0] = e1
    rpm[1] = e2
    rpm[2] = e3
    rpm[3] = e4


@jitable
def world_velocity_kernel(x):
    """World-frame velocity ``R [u, v, w]`` of states ``x`` (rows in state order)."""
    sf, cf = np.sin(x[6]), np.cos(x[6])
    st, ct = np.sin(x[7]), np.cos(x[7])
    sp, cp = np.sin(x[8]), np.cos(x[8])
    u, v, w = x[3], x[4], x[5]
    return (
        cp * ct * u + (cp * st * sf - sp * cf) * v + (cp * st * cf + sp * sf) * w,
        sp * ct * u + (sp * st * sf + cp * cf) * v + (sp * st * cf - cp * sf) * w,
        -st * u + ct * sf * v + ct * cf * w,
    )


@jitable
def body_z_to_world(roll, pitch, yaw, f):
    """The world components of a force ``f`` along body z (radians, ZYX ENU angles)."""
    sf, cf = np.sin(roll), np.cos(roll)
    st, ct = np.sin(pitch), np.cos(pitch)
    sp, cp = np.sin(yaw), np.cos(yaw)
    return (cp * st * cf + sp * sf) * f, (sp * st * cf - cp * sf) * f, ct * cf * f


@jitable
def specific_force_kernel(x, rpm, k):
    """What the accelerometer measures along body z [m/s^2] (the model has no drag, so body
    x and y read 0): thrust over mass, and at least g on the floor, which carries the rest."""
    u1 = inputs_kernel(rpm[0], rpm[1], rpm[2], rpm[3], k)[0]
    fz = u1 / k[K_MASS]
    return select(x[2] <= 0.0, np.maximum(fz, k[K_G]), fz)


@jitable
def _estimate(tick, x, rpm, hist, nz, est, delay, k, sk, prm):
    """The position/velocity estimate the controller gets: the delay line plus noise, or the
    external-position estimator where the drone has one; also runs that estimator."""
    vwx, vwy, vwz = world_velocity_kernel(x)
    slots = delay + 1
    ws = tick % slots
    hist[ws, 0] = x[0]
    hist[ws, 1] = x[1]
    hist[ws, 2] = x[2]
    hist[ws, 3] = vwx
    hist[ws, 4] = vwy
    hist[ws, 5] = vwz
    rs = (tick + 1) % slots
    ex = hist[rs, 0] + sk[SK_SIG_POS] * nz[0]
    ey = hist[rs, 1] + sk[SK_SIG_POS] * nz[1]
    ez = hist[rs, 2] + sk[SK_SIG_POS] * nz[2]
    evx = hist[rs, 3] + sk[SK_SIG_VEL] * nz[3]
    evy = hist[rs, 4] + sk[SK_SIG_VEL] * nz[4]
    evz = hist[rs, 5] + sk[SK_SIG_VEL] * nz[5]
    fz = specific_force_kernel(x, rpm, k) + sk[SK_SIG_ACC] * nz[11]
    est[E_ACCM] = sk[SK_SIG_ACC] * nz[9] / k[K_G]
    est[E_ACCM + 1] = sk[SK_SIG_ACC] * nz[10] / k[K_G]
    est[E_ACCM + 2] = fz / k[K_G]
    act = est[E_ACTIVE] != 0.0
    if any_true(act):
        ax, ay, az = body_z_to_world(
            x[6] + np.radians(est[E_ATT]),
            x[7] - np.radians(est[E_ATT + 1]),
            x[8] + np.radians(est[E_ATT + 2]),
            fz,
        )
        estimator_tick(tick, est, ax, ay, az - k[K_G], prm)
        ex = select(act, est[E_POS], ex)
        ey = select(act, est[E_POS + 1], ey)
        ez = select(act, est[E_POS + 2], ez)
        evx = select(act, est[E_VEL], evx)
        evy = select(act, est[E_VEL + 1], evy)
        evz = select(act, est[E_VEL + 2], evz)
    return ex, ey, ez, evx, evy, evz


@jitable
def _attitude_error(est, nz, k, sk):
    """The attitude estimate's error [deg] after one tick: the gyro noise integrates into it
    and, for roll and pitch, the gravity reference (itself noisy: the accelerometer's x/y
    noise tilts it) pulls it back; yaw only drifts (external quaternions correct it)."""
    g_noise = sk[SK_SIG_GYRO] * TICK_S
    pull = ATTITUDE_CORRECTION_PER_S * TICK_S
    tilt_y = np.degrees(sk[SK_SIG_ACC] * nz[10] / k[K_G])  # about body x
    tilt_x = np.degrees(sk[SK_SIG_ACC] * nz[9] / k[K_G])  # about body y (legacy pitch)
    est[E_ATT] += g_noise * nz[6] - pull * (est[E_ATT] - tilt_y)
    est[E_ATT + 1] += -g_noise * nz[7] - pull * (est[E_ATT + 1] - tilt_x)
    est[E_ATT + 2] += g_noise * nz[8]


@jitable
def tick_kernel(tick, x, rpm, pwm, mem, prm, sp, hist, nz, est, bat, delay, nsub, k, sk, fc, bk):
    """One 1 ms firmware tick for one drone (scalars) or all drones (numpy rows)."""
    ex, ey, ez, evx, evy, evz = _estimate(tick, x, rpm, hist, nz, est, delay, k, sk, prm)
    mem[C_EST] = ex
    mem[C_EST + 1] = ey
    mem[C_EST + 2] = ez
    mem[C_EST + 3] = evx
    mem[C_EST + 4] = evy
    mem[C_EST + 5] = evz
    gx = np.degrees(x[9]) + sk[SK_SIG_GYRO] * nz[6]
    gy = np.degrees(x[10]) + sk[SK_SIG_GYRO] * nz[7]
    gz = np.degrees(x[11]) + sk[SK_SIG_GYRO] * nz[8]
    est[E_GYRO] = gx
    est[E_GYRO + 1] = gy
    est[E_GYRO + 2] = gz
    _attitude_error(est, nz, k, sk)
    # the accelerometer [g] where the controllers read sensors->acc
    mem[C_OTHER + controllers.M_ACC] = est[E_ACCM]
    mem[C_OTHER + controllers.M_ACC + 1] = est[E_ACCM + 1]
    mem[C_OTHER + controllers.M_ACC + 2] = est[E_ACCM + 2]
    mem[C_OTHER + controllers.M_ACC_VALID] = 1.0
    controller_kernel(
        tick + 1,  # stabilizerStep: the firmware's loop counts from 1
        ex,
        ey,
        ez,
        evx,
        evy,
        evz,
        np.degrees(x[6]) + est[E_ATT],
        -np.degrees(x[7]) + est[E_ATT + 1],
        cap_angle(np.degrees(x[8]) + est[E_ATT + 2]),
        gx,
        gy,
        gz,
        mem,
        prm,
        sp,
        fc,
    )
    _motors(tick, x, rpm, pwm, mem, prm, bat, nsub, k, sk, bk)


@jitable
def _motor_power_set(m, j, prm, comp):
    """``motorsSetRatio``'s override of motor ``j`` (0..3) by ``motorPowerSet``: enable 1 sets
    each motor to its own ``mN``, 2 all to ``m1``, 3 all to ``m1`` battery-compensated
    (capped at 65535; the supply filter is the stabilizer's, the same low-pass as motors.c's
    own; ``comp`` is ``m1`` so compensated); other values leave the controller's PWM."""
    en = prm[P_MOTOR_SET_ENABLE]
    m1 = prm[P_MOTOR_SET]
    out = select(en == 1.0, prm[P_MOTOR_SET + j], m)
    out = select(en == 2.0, m1, out)
    return select(en == 3.0, comp, out)


@jitable
def _motors(tick, x, rpm, pwm, mem, prm, bat, nsub, k, sk, bk):
    """Mixer, battery compensation, cap, then the motors at the battery's voltage through
    the physics substeps, and the battery's tick."""
    u1, u2, u3, u4 = mixer_uncapped(mem)
    supply = bat[B_SUPPLY]
    m1, m2, m3, m4 = power_cap(
        compensate_kernel(u1, supply, bk),
        compensate_kernel(u2, supply, bk),
        compensate_kernel(u3, supply, bk),
        compensate_kernel(u4, supply, bk),
    )
    if any_true(prm[P_MOTOR_SET_ENABLE] != 0.0):
        comp = np.minimum(compensate_kernel(prm[P_MOTOR_SET], supply, bk), 65535.0)
        m1 = _motor_power_set(m1, 0, prm, comp)
        m2 = _motor_power_set(m2, 1, prm, comp)
        m3 = _motor_power_set(m3, 2, prm, comp)
        m4 = _motor_power_set(m4, 3, prm, comp)
    off = bat[B_STATE] == PM_SHUTDOWN
    pwm[0] = select(off, 0.0, m1)
    pwm[1] = select(off, 0.0, m2)
    pwm[2] = select(off, 0.0, m3)
    pwm[3] = select(off, 0.0, m4)
    volts = bat[B_VBAT] / bk[BK_LAW_V]
    c1 = pwm_rpm_kernel(pwm[0] * volts, k)
    c2 = pwm_rpm_kernel(pwm[1] * volts, k)
    c3 = pwm_rpm_kernel(pwm[2] * volts, k)
    c4 = pwm_rpm_kernel(pwm[3] * volts, k)
    for _ in range(nsub):
        _physics_substep(x, rpm, c1, c2, c3, c4, k, sk)
    battery_tick(tick, bat, rpm, k, bk, prm, TICK_S)


def advance_python(
    n,
    tick0,
    x,
    rpm,
    pwm,
    mem,
    prm,
    sp,
    hist,
    noise,
    use_noise,
    est,
    bat,
    delay,
    nsub,
    k,
    sk,
    fc,
    bk,
):
    """``n`` ticks from ``tick0`` on numpy arrays (all drones per operation)."""
    for j in range(n):
        tick_kernel(
            tick0 + j,
            x,
            rpm,
            pwm,
            mem,
            prm,
            sp,
            hist,
            noise[j * use_noise],
            est,
            bat,
            delay,
            nsub,
            k,
            sk,
            fc,
            bk,
        )


def _kernel_digest() -> int:
    """A hash of the package's source files.  numba's on-disk cache only watches the file
    of the compiled function; closing over this digest puts the other files (``control.py``,
    ``model.py``, the controllers', the estimator's...) into the cache key, so an edited
    kernel source is never served from a stale cache."""
    h = hashlib.sha256()
    for path in sorted(Path(__file__).parent.glob("*.py")):
        try:
            h.update(path.read_bytes())
        except OSError:  # pragma: no cover - sources not on disk
            h.update(path.name.encode())
    return int(h.hexdigest()[:15], 16)


def _compile_numba(digest: int):  # pragma: no cover - compiled
    def advance(
        n,
        tick0,
        x,
        rpm,
        pwm,
        mem,
        prm,
        sp,
        hist,
        noise,
        use_noise,
        est,
        bat,
        delay,
        nsub,
        k,
        sk,
        fc,
        bk,
    ):
        if digest < 0:  # never true; makes the digest part of numba's cache key
            return
        for j in range(n):
            for i in range(x.shape[1]):
                tick_kernel(
                    tick0 + j,
                    x[:, i],
                    rpm[:, i],
                    pwm[:, i],
                    mem[:, i],
                    prm[:, i],
                    sp[:, i],
                    hist[:, :, i],
                    noise[j * use_noise, :, i],
                    est[:, i],
                    bat[:, i],
                    delay,
                    nsub,
                    k,
                    sk,
                    fc,
                    bk,
                )

    return numba.njit(cache=True)(advance)


#: The compiled :func:`advance_python` (None without numba).
advance_numba: Callable[..., None] | None = _compile_numba(_kernel_digest()) if HAVE_NUMBA else None


def rk4_step(state, motor_rpm, params: CrazyflieParams | None = None, dt_s: float = TICK_S):
    """One open-loop RK4 step of ``(N, 12)`` states at constant ``(N, 4)`` rotor speeds
    (no motor dynamics, no ground); a pure function for model checks."""
    s = np.asarray(state, dtype=float)
    k1 = state_derivative(s, motor_rpm, params)
    k2 = state_derivative(s + 0.5 * dt_s * k1, motor_rpm, params)
    k3 = state_derivative(s + 0.5 * dt_s * k2, motor_rpm, params)
    k4 = state_derivative(s + dt_s * k3, motor_rpm, params)
    return s + dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
