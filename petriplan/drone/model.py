r"""The Crazyflie 2.0 as a 12-state rigid body (Newton-Euler), vectorised over N drones.

State order (one row per drone, shape ``(N, 12)``)::

    [x, y, z, u, v, w, roll, pitch, yaw, p, q, r]

* ``x, y, z`` [m]: position of the centre of mass in the inertial ENU frame (x East,
  y North, z up).
* ``u, v, w`` [m/s]: velocity in the body frame (x forward, y left, z up).
* ``roll, pitch, yaw`` [rad]: ZYX Euler angles (yaw about z, then pitch about the new y,
  then roll about the new x), so ``R = Rz(yaw) Ry(pitch) Rx(roll)`` maps body to world.
  In this right-handed ENU convention a positive pitch puts the nose *down* (it accelerates
  the drone towards +x); the firmware's "legacy" pitch is the negative of this one.
* ``p, q, r`` [rad/s]: body angular rates about body x, y, z.

Rotors, "X" configuration, numbered as the Crazyflie (body coordinates, ``a = L/sqrt(2)``)::

    M4 (+a, +a) front-left    M1 (+a, -a) front-right     (x forward, y left)
    M3 (-a, +a) back-left     M2 (-a, -a) back-right

M1 and M3 spin counter-clockwise seen from above and M2, M4 clockwise.  This is what the
firmware's legacy mixer needs to be stable: it adds its yaw command to m1 and m3 after
negating the yaw-rate PID output (``controller_pid.c``), so speeding up m2 and m4 must turn
the drone counter-clockwise (+r).  With rotor speeds ``w_i`` [RPM]::

    U1 = C_T (w1^2 + w2^2 + w3^2 + w4^2)            total thrust along body z [N]
    U2 = C_T a (w3^2 + w4^2 - w1^2 - w2^2)          roll torque  [N m]
    U3 = C_T a (w2^2 + w3^2 - w1^2 - w4^2)          pitch torque [N m]
    U4 = C_D (w2^2 + w4^2 - w1^2 - w3^2)            yaw torque   [N m]

Equations of motion (gravity ``g`` along world -z; ``s``/``c``/``t`` = sin/cos/tan)::

    [x', y', z'] = R [u, v, w]
    u' = r v - q w + g s(pitch)
    v' = p w - r u - g c(pitch) s(roll)
    w' = q u - p v - g c(pitch) c(roll) + U1 / m
    roll'  = p + (q s(roll) + r c(roll)) t(pitch)
    pitch' = q c(roll) - r s(roll)
    yaw'   = (q s(roll) + r c(roll)) / c(pitch)
    p' = ((Iyy - Izz) q r + U2) / Ixx
    q' = ((Izz - Ixx) p r + U3) / Iyy
    r' = ((Ixx - Iyy) p q + U4) / Izz

that is ``m (v' + omega x v) = R^T m g + F``, ``J omega' + omega x J omega = tau`` and the
ZYX Euler-rate kinematics.  Not modelled: aerodynamic drag, rotor gyroscopic torque, blade
flapping, ground effect, off-diagonal inertia.

Differences from the seed paper's printed model (typos there, physics here):

1. Its p' row has ``p q`` where the gyroscopic coupling is ``q r`` ((Iyy - Izz) q r / Ixx).
2. Its p' row is driven by ``U4``; roll acceleration is driven by the roll torque ``U2``.
3. Its Euler-rate rows are printed under swapped labels (the row shown for the roll rate is
   the pitch-rate expression and vice versa); here each row is under its own angle.

The functions below are written once and work both on numpy arrays (one column per drone)
and, compiled with numba when it is installed, on scalars inside the simulator's kernel.
"""

from __future__ import annotations

import importlib
from typing import Any

import numpy as np

from petriplan.drone.params import CrazyflieParams
from petriplan.errors import InputError

numba: Any  # the module, or None where it is not installed
try:  # optional compiled backend; every result is the same without it
    numba = importlib.import_module("numba")
    from numba.extending import overload, register_jitable

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised only where numba is absent
    numba = None
    HAVE_NUMBA = False

__all__ = [
    "STATE_NAMES",
    "HAVE_NUMBA",
    "physics_constants",
    "pwm_to_rpm",
    "rpm_to_pwm",
    "motor_inputs",
    "state_derivative",
    "rotation_body_to_world",
    "world_velocity",
    "hover_rpm",
    "hover_state",
    "linearize_hover",
]

STATE_NAMES = ("x", "y", "z", "u", "v", "w", "roll", "pitch", "yaw", "p", "q", "r")


def jitable(func):
    """Mark a function callable from numba kernels (and still as plain Python)."""
    return register_jitable(func) if HAVE_NUMBA else func


def select(cond, a, b):
    """``np.where`` that stays a scalar on scalars (numba's ``np.where`` returns 0-d arrays)."""
    return np.where(cond, a, b)


def any_true(cond) -> bool:
    """``cond.any()`` for arrays, ``cond`` itself for scalars; lets a kernel skip masked
    work that would change nothing (a large saving for the numpy path)."""
    return bool(np.any(cond))


if HAVE_NUMBA:

    @overload(any_true)
    def _any_true_overload(cond):  # pragma: no cover - compiled
        if isinstance(cond, numba.types.Boolean):

            def impl(cond):
                return cond

            return impl

        def impl_arr(cond):
            return np.any(cond)

        return impl_arr

    @overload(select)
    def _select_overload(cond, a, b):  # pragma: no cover - compiled
        if isinstance(cond, numba.types.Boolean):

            def impl(cond, a, b):
                return a if cond else b

            return impl

        def impl_arr(cond, a, b):
            return np.where(cond, a, b)

        return impl_arr


# Indices into the physics-constant vector built by physics_constants().
K_MASS, K_G, K_IXX, K_IYY, K_IZZ, K_CT, K_CD, K_ARM, K_PWM_A, K_PWM_B = range(10)
N_PHYSICS_CONSTANTS = 10


def physics_constants(params: CrazyflieParams) -> np.ndarray:
    """The numbers the kernel needs, as a float64 vector indexed by the ``K_*`` constants."""
    k = np.empty(N_PHYSICS_CONSTANTS)
    k[K_MASS] = params.mass_kg
    k[K_G] = params.gravity_mps2
    k[K_IXX] = params.ixx_kg_m2
    k[K_IYY] = params.iyy_kg_m2
    k[K_IZZ] = params.izz_kg_m2
    k[K_CT] = params.thrust_coeff_n_per_rpm2
    k[K_CD] = params.torque_coeff_nm_per_rpm2
    k[K_ARM] = params.moment_arm_m
    k[K_PWM_A] = params.pwm_to_rpm_slope_rpm
    k[K_PWM_B] = params.pwm_to_rpm_offset_rpm
    return k


@jitable
def pwm_rpm_kernel(pwm, k):
    """Steady-state RPM of a PWM ratio; PWM 0 (or below) is motor off."""
    return select(pwm > 0.0, k[K_PWM_A] * pwm + k[K_PWM_B], 0.0 * pwm)


@jitable
def inputs_kernel(w1, w2, w3, w4, k):
    """(U1, U2, U3, U4) from the four rotor speeds [RPM]; see the module docstring."""
    s1 = w1 * w1
    s2 = w2 * w2
    s3 = w3 * w3
    s4 = w4 * w4
    ct = k[K_CT]
    u1 = ct * (s1 + s2 + s3 + s4)
    u2 = ct * k[K_ARM] * (s3 + s4 - s1 - s2)
    u3 = ct * k[K_ARM] * (s2 + s3 - s1 - s4)
    u4 = k[K_CD] * (s2 + s4 - s1 - s3)
    return u1, u2, u3, u4


@jitable
def derivative_kernel(u, v, w, phi, theta, psi, p, q, r, u1, u2, u3, u4, k):
    """Time derivatives of the 12 states (positions do not enter).

    Returns a 12-tuple in state order.  Works element-wise on arrays and on scalars.
    """
    sphi = np.sin(phi)
    cphi = np.cos(phi)
    sth = np.sin(theta)
    cth = np.cos(theta)
    spsi = np.sin(psi)
    cpsi = np.cos(psi)
    g = k[K_G]
    # position kinematics: world velocity = R @ body velocity
    xd = (
        cpsi * cth * u
        + (cpsi * sth * sphi - spsi * cphi) * v
        + (cpsi * sth * cphi + spsi * sphi) * w
    )
    yd = (
        spsi * cth * u
        + (spsi * sth * sphi + cpsi * cphi) * v
        + (spsi * sth * cphi - cpsi * sphi) * w
    )
    zd = -sth * u + cth * sphi * v + cth * cphi * w
    # translational dynamics in the body frame: v' = -omega x v + R^T g + F/m
    ud = r * v - q * w + g * sth
    vd = p * w - r * u - g * cth * sphi
    wd = q * u - p * v - g * cth * cphi + u1 / k[K_MASS]
    # ZYX Euler-angle rates
    tmp = q * sphi + r * cphi
    phid = p + tmp * sth / cth
    thetad = q * cphi - r * sphi
    psid = tmp / cth
    # rotational dynamics: J omega' = tau - omega x J omega (principal axes)
    ixx = k[K_IXX]
    iyy = k[K_IYY]
    izz = k[K_IZZ]
    pd = ((iyy - izz) * q * r + u2) / ixx
    qd = ((izz - ixx) * p * r + u3) / iyy
    rd = ((ixx - iyy) * p * q + u4) / izz
    return xd, yd, zd, ud, vd, wd, phid, thetad, psid, pd, qd, rd


# ---------------------------------------------------------------------------------------
# Public numpy API: arrays of shape (N, 12) and (N, 4), pure functions.


def _as_2d(a, width: int, what: str) -> np.ndarray:
    arr = np.asarray(a, dtype=float)
    if arr.ndim == 1:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != width:
        raise InputError(f"must have shape (N, {width}), got {np.shape(a)}", field=what)
    return arr


def pwm_to_rpm(pwm, params: CrazyflieParams | None = None) -> np.ndarray:
    """Steady-state rotor speed [RPM] for PWM ratios (any shape); PWM 0 gives 0 RPM."""
    k = physics_constants(params or CrazyflieParams())
    return np.asarray(pwm_rpm_kernel(np.asarray(pwm, dtype=float), k))


def rpm_to_pwm(rpm, params: CrazyflieParams | None = None) -> np.ndarray:
    """PWM ratio for rotor speeds on the affine fit (not clipped, not rounded)."""
    p = params or CrazyflieParams()
    return (np.asarray(rpm, dtype=float) - p.pwm_to_rpm_offset_rpm) / p.pwm_to_rpm_slope_rpm


def motor_inputs(motor_rpm, params: CrazyflieParams | None = None) -> np.ndarray:
    """``(N, 4)`` rotor speeds [RPM] -> ``(N, 4)`` inputs ``[U1 N, U2, U3, U4 N m]``."""
    w = _as_2d(motor_rpm, 4, "motor_rpm")
    k = physics_constants(params or CrazyflieParams())
    return np.stack(inputs_kernel(w[:, 0], w[:, 1], w[:, 2], w[:, 3], k), axis=1)


def state_derivative(state, motor_rpm, params: CrazyflieParams | None = None) -> np.ndarray:
    """``d state / dt`` for ``(N, 12)`` states driven by ``(N, 4)`` rotor speeds [RPM].

    Parameters
    ----------
    state : array_like
        ``(N, 12)`` (or ``(12,)``) states in the order of :data:`STATE_NAMES`.
    motor_rpm : array_like
        ``(N, 4)`` (or ``(4,)``) rotor speeds m1..m4 [RPM].
    params : CrazyflieParams, optional
        Airframe constants (default: :class:`CrazyflieParams`).

    Returns
    -------
    numpy.ndarray
        ``(N, 12)`` time derivatives.

    Raises
    ------
    InputError
        For arrays of the wrong shape or row counts that differ.
    """
    s = _as_2d(state, 12, "state")
    w = _as_2d(motor_rpm, 4, "motor_rpm")
    if s.shape[0] != w.shape[0]:
        raise InputError("must have as many rows as `state`", field="motor_rpm")
    k = physics_constants(params or CrazyflieParams())
    u1, u2, u3, u4 = inputs_kernel(w[:, 0], w[:, 1], w[:, 2], w[:, 3], k)
    cols = [s[:, i] for i in range(3, 12)]
    return np.stack(derivative_kernel(*cols, u1, u2, u3, u4, k), axis=1)


def rotation_body_to_world(roll, pitch, yaw) -> np.ndarray:
    """ZYX rotation matrices ``(N, 3, 3)`` mapping body vectors to the world frame."""
    phi, th, psi = (np.atleast_1d(np.asarray(a, dtype=float)) for a in (roll, pitch, yaw))
    cf, sf, ct, st = np.cos(phi), np.sin(phi), np.cos(th), np.sin(th)
    cp, sp = np.cos(psi), np.sin(psi)
    r = np.empty(phi.shape + (3, 3))
    r[..., 0, 0] = cp * ct
    r[..., 0, 1] = cp * st * sf - sp * cf
    r[..., 0, 2] = cp * st * cf + sp * sf
    r[..., 1, 0] = sp * ct
    r[..., 1, 1] = sp * st * sf + cp * cf
    r[..., 1, 2] = sp * st * cf - cp * sf
    r[..., 2, 0] = -st
    r[..., 2, 1] = ct * sf
    r[..., 2, 2] = ct * cf
    return r


def world_velocity(state) -> np.ndarray:
    """``(N, 3)`` inertial velocity ``R [u, v, w]`` of ``(N, 12)`` states."""
    s = _as_2d(state, 12, "state")
    r = rotation_body_to_world(s[:, 6], s[:, 7], s[:, 8])
    return np.einsum("nij,nj->ni", r, s[:, 3:6])


def hover_rpm(params: CrazyflieParams | None = None) -> float:
    """Rotor speed [RPM] at which four equal rotors carry the weight."""
    return (params or CrazyflieParams()).hover_rpm()


def hover_state(position_m=(0.0, 0.0, 1.0), yaw_rad: float = 0.0) -> np.ndarray:
    """A ``(12,)`` state at rest at ``position_m`` with the given yaw."""
    s = np.zeros(12)
    s[0:3] = position_m
    s[8] = yaw_rad
    return s


def linearize_hover(params: CrazyflieParams | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Analytic small-angle linearisation about hover (yaw 0): ``dx' = A dx + B dU``.

    ``dU = [dU1 N, dU2, dU3, dU4 N m]`` is the deviation of the inputs from hover
    ``[m g, 0, 0, 0]``.  The nonzero structure: positions integrate body velocities, the
    horizontal velocities are driven by gravity through the tilt (u' = g pitch,
    v' = -g roll), w' by dU1/m, Euler rates equal body rates, body rates by the torques.
    """
    p = params or CrazyflieParams()
    a = np.zeros((12, 12))
    b = np.zeros((12, 4))
    a[0, 3] = a[1, 4] = a[2, 5] = 1.0
    a[3, 7] = p.gravity_mps2
    a[4, 6] = -p.gravity_mps2
    a[6, 9] = a[7, 10] = a[8, 11] = 1.0
    b[5, 0] = 1.0 / p.mass_kg
    b[9, 1] = 1.0 / p.ixx_kg_m2
    b[10, 2] = 1.0 / p.iyy_kg_m2
    b[11, 3] = 1.0 / p.izz_kg_m2
    return a, b
