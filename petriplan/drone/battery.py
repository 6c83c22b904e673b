"""The Crazyflie's 1-cell LiPo, its power management and the firmware's thrust compensation.

**Battery** (per drone, every 1 ms tick): the 250 mAh cell's open-circuit voltage is the
firmware's own typical LiPo curve (``pm_stm32f4.c`` ``LiPoTypicalChargeCurve``: 3.00 V empty,
3.78 V at 10 % ... 4.10 V at 90 %) extended to 4.20 V full, interpolated in the state of
charge; the terminal voltage ``pm.vbat`` is that minus an ohmic drop ``I R0`` and a
polarisation ``v1`` (one RC branch, ``v1' = (I R1 - v1) / tau1``), so it sags at once with the
motor current, sags further over seconds, recovers when the load goes and falls as the charge
is used.  The current is the electronics' idle draw plus the motors' electrical power over the
voltage, ``k sum(F_i^1.5) / V`` (propeller power grows as thrust^1.5; ``k`` calibrated so that
a 27 g drone hovers on about 2 A: some 7 minutes on a full battery).

**Power management** (``pmTask``, every 100 ms): ``pm.batteryLevel`` is
``pmBatteryChargeFromVoltage(vbat) * 10`` (0..90 %); ``pm.state`` is 0 (battery), 3 (low
power: ``vbat`` has stayed below ``pm.lowVoltage`` 3.2 V for more than 5 s,
``PM_BAT_LOW_TIMEOUT``), and 4 (shut down: in low power, below ``pm.criticalLowVoltage`` 3.0 V
for more than 5 s; ``pmSystemShutdown`` cuts the power, so the motors stop until the drone
is power-cycled).  1 (charging) and 2 (charged) need USB, which a flying drone has not.

**Thrust compensation** (``CONFIG_ENABLE_THRUST_BAT_COMPENSATED``, on by default, 2.1+
propellers; ``stabilizer.c`` ``batteryCompensation`` and ``motors.c``
``motorsCompensateBatteryVoltage``, read, not copied): each mixer output, read as a thrust
``T / 65535 * THRUST_MAX`` per motor, is turned into the motor voltage that gives that thrust
by inverting the firmware's cubic fit ``thrust(v)``, and the PWM becomes ``65535 v / Vs``
with ``Vs`` the battery voltage low-passed per tick (``Vs += 0.01 (vbat - Vs)``, from 4.2 V);
a thrust below ``THRUST_MIN`` or ``Vs`` below 2 V gives 0.  The cap to 65535 comes after.

The state lives in an array of shape ``(N_BAT, N)`` (rows ``B_*``), the constants in a vector
built by :func:`battery_constants` (indices ``BK_*``).
"""

from __future__ import annotations

import numpy as np

from petriplan.drone.model import K_CT, any_true, jitable, select
from petriplan.drone.params import CrazyflieParams
from petriplan.drone.registry import P_PM_CRIT_V, P_PM_LOW_V

__all__ = [
    "N_BAT",
    "LIPO_CURVE_V",
    "initial_battery_state",
    "battery_constants",
    "battery_tick",
    "compensate_kernel",
    "charge_level_pct",
    "VMOTOR2THRUST",
    "THRUST_MIN_N",
    "THRUST_MAX_N",
]

#: ``LiPoTypicalChargeCurve`` (0 %, 10 % ... 90 %) and 4.20 V at 100 %
LIPO_CURVE_V = np.array([3.00, 3.78, 3.83, 3.87, 3.89, 3.92, 3.96, 4.00, 4.04, 4.10, 4.20])
_SOC_GRID = np.linspace(0.0, 1.0, 11)
#: ``platform_defaults_cf2.h``, 2.1+ propellers: motor voltage -> thrust per motor [N]
VMOTOR2THRUST = (
    -0.02476537915958403,
    0.06523793527519485,
    -0.026792504967750107,
    0.006776789303971145,
)
THRUST_MIN_N = 0.012817578393224994
THRUST_MAX_N = 0.12
#: stabilizer.c's low-pass of the supply voltage, per tick, and its start value
SUPPLY_FILTER = 0.01
SUPPLY_START_V = 4.2
#: motorsCompensateBatteryVoltage's sanity limit
SUPPLY_MIN_V = 2.0
#: pmTask's period [ticks] and PM_BAT_LOW_TIMEOUT / PM_BAT_CRITICAL_LOW_TIMEOUT [ticks]
PM_PERIOD_TICKS = 100
PM_LOW_TIMEOUT_TICKS = 5000
#: pm.state values (pm.h PMStates)
PM_BATTERY, PM_CHARGING, PM_CHARGED, PM_LOW_POWER, PM_SHUTDOWN = range(5)

B_CHARGE = 0  # remaining charge [Ah]
B_V1 = 1  # polarisation voltage [V]
B_VBAT = 2  # terminal voltage [V]
B_SUPPLY = 3  # stabilizer.c's filtered supply voltage [V]
B_CURRENT = 4  # battery current [A]
B_LOW_TICK = 5  # last pm tick with vbat above pm.lowVoltage
B_CRIT_TICK = 6  # last pm tick with vbat above pm.criticalLowVoltage
B_STATE = 7  # pm.state
B_LEVEL = 8  # pm.batteryLevel [%]
B_OCV = 9  # open-circuit voltage [V], updated with the power management (it changes slowly)
N_BAT = 10

BK_CAPACITY, BK_R0, BK_R1, BK_TAU1, BK_IDLE, BK_POWER, BK_LAW_V, BK_COMP = range(8)
N_BK = 8


def battery_constants(p: CrazyflieParams, compensation: bool) -> np.ndarray:
    """The kernel's battery vector (indices ``BK_*``)."""
    bk = np.zeros(N_BK)
    bk[BK_CAPACITY] = p.battery_capacity_mah / 1000.0
    bk[BK_R0] = p.battery_r0_ohm
    bk[BK_R1] = p.battery_r1_ohm
    bk[BK_TAU1] = p.battery_tau1_s
    bk[BK_IDLE] = p.battery_idle_current_a
    bk[BK_POWER] = p.motor_power_w_per_n15
    bk[BK_LAW_V] = p.pwm_law_voltage_v
    bk[BK_COMP] = 1.0 if compensation else 0.0
    return bk


def open_circuit_voltage(soc):
    """Open-circuit voltage [V] at a state of charge in [0, 1]."""
    return np.interp(np.clip(soc, 0.0, 1.0), _SOC_GRID, LIPO_CURVE_V)


def initial_battery_state(n_drones: int, charge: np.ndarray, bk: np.ndarray) -> np.ndarray:
    """The battery state of drones at rest with ``charge`` (fractions in (0, 1])."""
    bat = np.zeros((N_BAT, n_drones))
    bat[B_CHARGE] = charge * bk[BK_CAPACITY]
    bat[B_CURRENT] = bk[BK_IDLE]
    bat[B_VBAT] = open_circuit_voltage(charge) - bk[BK_IDLE] * bk[BK_R0]
    bat[B_SUPPLY] = SUPPLY_START_V
    bat[B_LEVEL] = charge_level_pct(bat[B_VBAT])
    bat[B_OCV] = open_circuit_voltage(charge)
    return bat


@jitable
def charge_level_pct(v):
    """``pmBatteryChargeFromVoltage(v) * 10``: ten times the number of the curve's first
    ten points below ``v``, at most 90."""
    n = 0.0 * v
    for i in range(10):
        n = n + select(v > LIPO_CURVE_V[i], 1.0, 0.0)
    return 10.0 * np.minimum(n, 9.0)


@jitable
def compensate_kernel(m, supply, bk):
    """``motorsCompensateBatteryVoltage`` of one uncapped mixer output ``m`` at the filtered
    supply voltage (the input unchanged with compensation off); truncated as the firmware's
    int32 list stores it."""
    if not any_true(bk[BK_COMP] != 0.0):
        return m
    c0, c1, c2, c3 = VMOTOR2THRUST
    thrust = m / 65535.0 * THRUST_MAX_N
    # v^3 + b v^2 + c v + d = 0 with d carrying the thrust; Cardano with v = t - b/3
    b, c, d = c2 / c3, c1 / c3, (c0 - thrust) / c3
    shift = -b / 3.0
    pp = c - b * b / 3.0
    qq = 2.0 * b * b * b / 27.0 - b * c / 3.0 + d
    disc = np.sqrt(qq * qq / 4.0 + pp * pp * pp / 27.0)
    volt = np.cbrt(-qq / 2.0 + disc) + np.cbrt(-qq / 2.0 - disc) + shift
    pwm = np.trunc(65535.0 * volt / supply)
    return select((thrust < THRUST_MIN_N) | (supply < SUPPLY_MIN_V), 0.0 * m, pwm)


@jitable
def battery_tick(tick, bat, rpm, k, bk, prm, dt):
    """Advance one drone's (or every drone's) battery by one tick of ``dt`` seconds with the
    rotor speeds of now; the supply filter and, every 100 ms, the power management."""
    ct = k[K_CT]
    load = 0.0 * bat[B_VBAT]
    for i in range(4):
        f = ct * rpm[i] * rpm[i]
        load = load + f * np.sqrt(f)
    vbat = np.maximum(bat[B_VBAT], 0.5)
    current = bk[BK_IDLE] + bk[BK_POWER] * load / vbat
    charge = np.maximum(bat[B_CHARGE] - current * dt / 3600.0, 0.0)
    v1 = bat[B_V1] + (current * bk[BK_R1] - bat[B_V1]) * (dt / bk[BK_TAU1])
    if tick % PM_PERIOD_TICKS == 0:  # 0.06 mAh per 100 ms at hover: below 0.1 mV
        bat[B_OCV] = np.interp(charge / bk[BK_CAPACITY], _SOC_GRID, LIPO_CURVE_V)
    vbat = np.maximum(bat[B_OCV] - current * bk[BK_R0] - v1, 0.0)
    bat[B_CHARGE] = charge
    bat[B_V1] = v1
    bat[B_VBAT] = vbat
    bat[B_CURRENT] = current
    bat[B_SUPPLY] = bat[B_SUPPLY] + SUPPLY_FILTER * (vbat - bat[B_SUPPLY])
    if tick % PM_PERIOD_TICKS == 0:
        _pm_update(tick, bat, prm)


@jitable
def _pm_update(tick, bat, prm):
    """``pmTask``'s step: battery level, low-voltage time stamps, state, shutdown."""
    v = bat[B_VBAT]
    bat[B_LEVEL] = charge_level_pct(v)
    bat[B_LOW_TICK] = select(v > prm[P_PM_LOW_V], 0.0 * v + tick, bat[B_LOW_TICK])
    bat[B_CRIT_TICK] = select(v > prm[P_PM_CRIT_V], 0.0 * v + tick, bat[B_CRIT_TICK])
    off = bat[B_STATE] == PM_SHUTDOWN
    low = tick - bat[B_LOW_TICK] > PM_LOW_TIMEOUT_TICKS
    state = select(low, 0.0 * v + PM_LOW_POWER, 0.0 * v + PM_BATTERY)
    crit = (state == PM_LOW_POWER) & (tick - bat[B_CRIT_TICK] > PM_LOW_TIMEOUT_TICKS)
    state = select(crit | off, 0.0 * v + PM_SHUTDOWN, state)
    bat[B_STATE] = state


def restart_power_management(bat: np.ndarray, idx: np.ndarray, tick: int) -> None:
    """A power cycle of drones ``idx`` at ``tick``: state battery, timers restarted, the
    supply filter back at its start value (the charge and the polarisation stay)."""
    bat[B_STATE, idx] = PM_BATTERY
    bat[B_LOW_TICK, idx] = tick
    bat[B_CRIT_TICK, idx] = tick
    bat[B_SUPPLY, idx] = SUPPLY_START_V
