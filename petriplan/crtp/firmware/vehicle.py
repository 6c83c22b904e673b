"""One simulated Crazyflie's firmware: commander, supervisor, high-level commander, and the
parameter and log tables the CRTP services expose.

:class:`VirtualCrazyflie` drives drone ``index`` of a shared
:class:`~petriplan.drone.Simulator`.  Once per 10 ms control step, before the simulator runs
the next ten 1 ms ticks, :meth:`VirtualCrazyflie.control_step` does what the firmware's
stabilizer loop does around the controller: the high-level commander offers its setpoint,
the commander picks the active one, the supervisor updates its state (watchdog included) and
overrides the setpoint if needed, and the result goes to the simulator.

Parameters: the drone package's registry (:data:`petriplan.drone.PARAMETERS`: writing a gain
changes the simulated controller at the next tick), then a few of the CRTP layer's own
(``hlCommander.vtoff``, ``vland``, ``groupmask``, ``stabilizer.stop``).  Log variables: the
simulator's (:data:`petriplan.drone.LOG_VARIABLES`), then ``supervisor.info`` and
``sys.canfly``, ``sys.isFlying``, ``sys.isTumbled``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from petriplan.crtp.firmware.commander import Commander, Priority
from petriplan.crtp.firmware.high_level import HighLevelCommander
from petriplan.crtp.firmware.memory import MemorySubsystem
from petriplan.crtp.firmware.supervisor import (
    Condition,
    Supervisor,
    SupervisorState,
    WatchdogTimeouts,
)
from petriplan.drone import (
    LOG_VARIABLES,
    PARAMETERS,
    ParamSpec,
    ReadOnlyParamError,
    Setpoint,
    Simulator,
    StopSetpoint,
)
from petriplan.errors import InputError

__all__ = [
    "VirtualCrazyflie",
    "SwarmLog",
    "LogEntry",
    "CONTROL_STEP_MS",
    "DECKS",
    "PERSISTENT_PARAMS",
    "CONTROLLER_NAMES",
    "ESTIMATOR_NAMES",
    "FIRMWARE_VERSION",
    "DEVICE_TYPE",
]

#: Length of one control step (the high-level commander's and logging's 100 Hz) [ms].
CONTROL_STEP_MS = 10

#: The decks a default firmware build has drivers for, as their ``deck.<name>`` parameters
#: name them (read-only, 1 when the deck is attached); ``ServerConfig.decks`` picks some.
DECKS: tuple[str, ...] = (
    "bcAI",
    "bcActiveMarker",
    "bcBuzzer",
    "bcColorLedBot",
    "bcColorLedTop",
    "bcDWM1000",
    "bcFlow",
    "bcFlow2",
    "bcLedRing",
    "bcLighthouse4",
    "bcMultiranger",
    "bcUSD",
    "bcZRanger",
    "bcZRanger2",
)

#: Parameters the firmware flags ``PARAM_PERSISTENT`` (the ``PARAM_ADD`` lines of
#: attitude_pid_controller.c, position_controller_pid.c, controller_mellinger.c,
#: estimator_kalman.c, ledring12.c, supervisor.c, power_distribution_quadrotor.c, pm_stm32f4.c
#: at 2a18fc29) that this simulated drone has: their TOC type byte carries the extended flag
#: (0x10), their extended type is 1 (persistent), and ``persistent_store`` keeps them over a
#: reboot.
PERSISTENT_PARAMS: frozenset[str] = frozenset(
    [f"pid_attitude.{a}_{k}" for a in ("roll", "pitch", "yaw") for k in ("kp", "ki", "kd", "kff")]
    + [f"pid_rate.{a}_{k}" for a in ("roll", "pitch", "yaw") for k in ("kp", "ki", "kd", "kff")]
    + ["pid_attitude.yawMaxDelta", "pid_attitude.attFiltEn", "pid_attitude.attFiltCut"]
    + ["pid_rate.rateFiltEn", "pid_rate.omxFiltCut", "pid_rate.omyFiltCut", "pid_rate.omzFiltCut"]
    + [f"posCtlPid.{a}{k}" for a in "xyz" for k in ("Kp", "Ki", "Kd", "Kff")]
    + [f"posCtlPid.{n}" for n in ("thrustBase", "thrustMin", "rLimit", "pLimit")]
    + [f"posCtlPid.{a}VelMax" for a in "xyz"]
    + [f"velCtlPid.v{a}{k}" for a in "xyz" for k in ("Kp", "Ki", "Kd", "KFF")]
    + [f"ctrlMel.{n}" for n in ("kp_xy", "kd_xy", "ki_xy", "i_range_xy", "kp_z", "kd_z")]
    + [f"ctrlMel.{n}" for n in ("ki_z", "i_range_z", "mass", "massThrust", "kR_xy", "kR_z")]
    + [f"ctrlMel.{n}" for n in ("kw_xy", "kw_z", "ki_m_xy", "ki_m_z", "kd_omega_rp")]
    + ["ctrlMel.i_range_m_xy", "ctrlMel.i_range_m_z", "kalman.pNAcc_xy", "kalman.pNAcc_z"]
    + ["kalman.pNVel", "kalman.pNPos", "kalman.pNAtt", "kalman.mNBaro", "ring.effect"]
    + ["powerDist.idleThrust", "pm.lowVoltage", "pm.criticalLowVoltage"]
)

#: What the platform service reports (and the boot banner prints).
FIRMWARE_VERSION = b"2026.08+sim"
DEVICE_TYPE = b"Crazyflie 2.0 (sim)"

#: ``stabilizer.controller`` / ``stabilizer.estimator`` values and their firmware names
#: (controller.c ``controllerFunctions``, estimator.c ``estimatorFunctions``); 0 selects the
#: default (PID; the complementary estimator).
CONTROLLER_NAMES = {1: "PID", 2: "Mellinger", 3: "INDI", 4: "Brescianini", 5: "Lee"}
ESTIMATOR_NAMES = {1: "Complementary", 2: "Kalman", 3: "Error State UKF"}
#: decks with the down-facing VL53L1x range sensor (``range.zrange``) and its range [mm]
ZRANGER_DECKS = frozenset(("bcFlow", "bcFlow2", "bcZRanger", "bcZRanger2"))
ZRANGE_MAX_MM = 4000
#: ``radio.rssi`` (-dBm) of the simulated link: a strong one (the firmware logs what the
#: nRF51 measures; 35 is a drone a metre from the Crazyradio)
RADIO_RSSI = 35
#: the Color LED decks' logged temperature [deg C] (color_led_deck.c ``deckTemp``)
LED_DECK_TEMP_C = 25
_LED_LOG = ("deckTemp", "throttlePct")
_PERSISTENT_KEY = "params"  # this module's key in VirtualCrazyflie.persistent


@dataclass(frozen=True)
class LogEntry:
    """One log variable: firmware group and name, C type (``"float"``, ``"uint16"``...)."""

    group: str
    name: str
    c_type: str

    @property
    def full_name(self) -> str:
        return f"{self.group}.{self.name}"


@dataclass(frozen=True)
class _LocalParam:
    spec: ParamSpec
    get: Callable[[], float]
    set: Callable[[float], None]


def _stored_param(spec: ParamSpec, default: float) -> _LocalParam:
    """A parameter that only keeps the value written to it."""
    cell = [spec.coerce(default)]

    def get() -> float:
        return cell[0]

    def put(value: float) -> None:
        cell[0] = value

    return _LocalParam(spec, get, put)


def _world_velocity(state_row: np.ndarray | list[float]) -> np.ndarray:
    roll, pitch, yaw = state_row[6], state_row[7], state_row[8]
    sf, cf = math.sin(roll), math.cos(roll)
    st, ct = math.sin(pitch), math.cos(pitch)
    sp, cp = math.sin(yaw), math.cos(yaw)
    u, v, w = state_row[3], state_row[4], state_row[5]
    return np.array(
        [
            cp * ct * u + (cp * st * sf - sp * cf) * v + (cp * st * cf + sp * sf) * w,
            sp * ct * u + (sp * st * sf + cp * cf) * v + (sp * st * cf - cp * sf) * w,
            -st * u + ct * sf * v + ct * cf * w,
        ]
    )


def _log_entry(full_name: str, c_type: str) -> LogEntry:
    group, _, name = full_name.partition(".")
    return LogEntry(group, name, c_type)


class SwarmLog:
    """The simulator's log variables of every drone for the current tick, shared by the
    vehicles of one simulator: the first log block to ask for a variable in a tick computes
    it for all drones in one numpy pass (:meth:`Simulator.log_snapshot`); the others take
    their column.  Only variables some block asks for are computed."""

    def __init__(self, sim: Simulator) -> None:
        self.sim = sim
        self._tick = -1
        self._columns: dict[str, list] = {}

    def invalidate(self) -> None:
        """Forget this tick's values (the simulator changed without a tick passing)."""
        self._tick = -1

    def columns(self, names: Iterable[str]) -> dict[str, list]:
        """``name -> [value of drone 0, 1, ...]`` (Python numbers), at least for ``names``
        (simulator log variables only)."""
        tick = self.sim.tick
        if tick != self._tick:
            self._columns = {}
            self._tick = tick
        cols = self._columns
        missing = [n for n in names if n not in cols]
        if missing:
            for name, values in self.sim.log_snapshot(missing).items():
                cols[name] = values.tolist()
        return cols


class VirtualCrazyflie:
    """The firmware state of drone ``index`` of ``sim`` (not thread-safe: one owner).

    ``swarm_log``: the :class:`SwarmLog` shared with the other vehicles of ``sim`` (a server
    gives one to all its drones); default: one of its own.
    """

    def __init__(
        self,
        sim: Simulator,
        index: int,
        *,
        timeouts: WatchdogTimeouts | None = None,
        decks: tuple[str, ...] = (),
        swarm_log: SwarmLog | None = None,
    ) -> None:
        self.sim = sim
        self.index = int(index)
        self.swarm_log = SwarmLog(sim) if swarm_log is None else swarm_log
        self._timeouts = timeouts
        #: the decks attached (names of :data:`DECKS`)
        self.decks = tuple(decks)
        #: state that survives :meth:`reset` (a power cycle): EEPROM, persistent parameters;
        #: each user keeps its own key
        self.persistent: dict[str, object] = {}
        #: False while the STM32 is switched off by the nRF51 (cflib's PowerSwitch): the
        #: firmware neither controls the motors nor answers
        self.powered = True
        #: packets the services received (the RPYT service uses it to tell whether a link
        #: is still sending)
        self.packets_seen = 0
        self._defaults = {s.full_name: sim.get_param(self.index, s.full_name) for s in PARAMETERS}
        self.log_entries: tuple[LogEntry, ...] = (
            *(_log_entry(name, c_type) for name, c_type in LOG_VARIABLES),
            LogEntry("supervisor", "info", "uint16"),
            LogEntry("sys", "canfly", "uint8"),
            LogEntry("sys", "isFlying", "uint8"),
            LogEntry("sys", "isTumbled", "uint8"),
            LogEntry("radio", "rssi", "uint8"),
            LogEntry("radio", "isConnected", "uint8"),
            LogEntry("range", "zrange", "uint16"),
            LogEntry("memTst", "errCntW", "uint32"),
            *(LogEntry(f"colorLed{side}", n, "uint8") for side in ("Bot", "Top") for n in _LED_LOG),
        )
        self._log_cache: tuple[int, dict[str, float | int]] | None = None
        #: the simulator's names among a block's names (log_row's plans)
        self._log_plans: dict[tuple[str, ...], tuple[str, ...]] = {}
        #: the log variables the firmware objects (not the simulator) answer
        self._firmware_log: dict[str, Callable[[], float | int]] = {
            "supervisor.info": self.info_bits,
            "sys.canfly": lambda: int(self.supervisor.can_fly),
            "sys.isFlying": lambda: int(self.supervisor.is_flying),
            "sys.isTumbled": lambda: int(bool(self.supervisor.conditions & Condition.IS_TUMBLED)),
            "radio.rssi": lambda: RADIO_RSSI,
            "radio.isConnected": lambda: 1,
            "range.zrange": self._zrange_mm,
            "memTst.errCntW": lambda: self.memory.tester.write_error_count,
        }
        for side in ("Bot", "Top"):  # a cool deck that never throttles
            self._firmware_log[f"colorLed{side}.deckTemp"] = lambda: LED_DECK_TEMP_C
            self._firmware_log[f"colorLed{side}.throttlePct"] = lambda: 0
        self.reset()

    # -- life cycle -------------------------------------------------------------------
    def reset(self) -> None:
        """Power-on state of the firmware objects (the simulated body is not touched)."""
        self.sim.clear_external_position(self.index)  # a power cycle forgets external positions
        self.high_level = HighLevelCommander()
        #: the memories (port 4); the EEPROM's contents live in :attr:`persistent`
        self.memory = MemorySubsystem(lambda: self.high_level, self.decks, self.persistent)
        self.supervisor = Supervisor(self._timeouts, printer=self.debug_print)
        self.commander = Commander(on_preempt=self._stop_high_level, on_relax=self._tell_high_level)
        self._applied: Setpoint | None = None
        self._last = (np.zeros(3), np.zeros(3), 0.0)
        self._log_cache = None
        self.swarm_log.invalidate()
        hl, sup = self.high_level, self.supervisor
        self._local: tuple[_LocalParam, ...] = (
            _LocalParam(
                ParamSpec(
                    "hlCommander", "vtoff", "float", False, "default take-off velocity [m/s]"
                ),
                lambda: hl.default_takeoff_velocity_mps,
                lambda v: setattr(hl, "default_takeoff_velocity_mps", v),
            ),
            _LocalParam(
                ParamSpec("hlCommander", "vland", "float", False, "default landing velocity [m/s]"),
                lambda: hl.default_landing_velocity_mps,
                lambda v: setattr(hl, "default_landing_velocity_mps", v),
            ),
            _LocalParam(
                ParamSpec(
                    "hlCommander",
                    "groupmask",
                    "uint8",
                    False,
                    "groups of this drone for high-level commands (0: none)",
                ),
                lambda: hl.group_mask,
                lambda v: setattr(hl, "group_mask", int(v)),
            ),
            _LocalParam(
                ParamSpec(
                    "stabilizer",
                    "stop",
                    "uint8",
                    False,
                    "nonzero: emergency stop (the supervisor locks)",
                ),
                lambda: sup.emergency_stop_param,
                lambda v: setattr(sup, "emergency_stop_param", int(v)),
            ),
        )
        self._local += tuple(self._deck_param(name) for name in DECKS)
        self._local += self._board_params()
        tester = self.memory.tester
        self._local += (
            _LocalParam(
                ParamSpec(
                    "lighthouse",
                    "systemType",
                    "uint8",
                    False,
                    "Lighthouse system type: 1 = LH1, 2 = LH2 (a change clears the geometry "
                    "and calibration, stored for the next boot)",
                ),
                lambda: self.memory.lighthouse.system_type,
                lambda v: self.memory.lighthouse.set_system_type(int(v)),
            ),
            _LocalParam(
                ParamSpec(
                    "memTst",
                    "resetW",
                    "uint8",
                    False,
                    "nonzero: the memory tester's write-error count restarts at the next write",
                ),
                lambda: tester.write_reset,
                lambda v: setattr(tester, "write_reset", int(v)),
            ),
        )
        self._local_defaults = tuple(p.get() for p in self._local)
        self._console: list[str] = []

    def _board_params(self) -> tuple[_LocalParam, ...]:
        """Parameters of a default build that only store a value here: the LED bitmask
        (led.c), the LED ring's effect settings (ledring12.c: there is no ring to light),
        the MCU's flash size and id and the self-test flag (system.c)."""
        mcu_id = (0x00420000 + self.index, 0x34385130, 0x20375743)
        table: tuple[tuple[str, str, str, bool, float], ...] = (
            ("led", "bitmask", "uint8", False, 0),
            ("ring", "effect", "uint8", False, 6),
            ("ring", "solidRed", "uint8", False, 20),
            ("ring", "solidGreen", "uint8", False, 20),
            ("ring", "solidBlue", "uint8", False, 20),
            ("ring", "headlightEnable", "uint8", False, 0),
            ("ring", "emptyCharge", "float", False, 3.1),
            ("ring", "fullCharge", "float", False, 4.2),
            ("ring", "fadeColor", "uint32", False, 0),
            ("ring", "fadeTime", "float", False, 0.5),
            ("cpu", "flash", "uint16", True, 1024),
            ("cpu", "id0", "uint32", True, mcu_id[0]),
            ("cpu", "id1", "uint32", True, mcu_id[1]),
            ("cpu", "id2", "uint32", True, mcu_id[2]),
            ("system", "selftestPassed", "int8", True, 1),
            ("led_deck_ctrl", "rgb888", "uint32", False, 0),  # led_deck_controller.c
            ("colorLedBot", "wrgb8888", "uint32", False, 0),  # color_led_deck.c
            ("colorLedBot", "brightCorr", "uint8", False, 1),
            ("colorLedTop", "wrgb8888", "uint32", False, 0),
            ("colorLedTop", "brightCorr", "uint8", False, 1),
        )
        out = []
        for group, name, c_type, read_only, default in table:
            spec = ParamSpec(group, name, c_type, read_only, f"{group}.{name} (stored only)")
            out.append(_stored_param(spec, default))
        return tuple(out)

    # -- console ----------------------------------------------------------------------
    def debug_print(self, module: str, text: str) -> None:
        """Print ``"<module>: <text>"`` on the console (the firmware's ``DEBUG_PRINT``)."""
        self._console.append(f"{module}: {text}")

    def take_console_text(self) -> str:
        """The console text printed since the last call (the console service sends it)."""
        text = "".join(self._console)
        self._console.clear()
        return text

    def _print_banner(self) -> None:
        """The boot messages of system.c, controller.c and estimator.c (abridged)."""
        fw = FIRMWARE_VERSION.decode()
        ids = [int(self.get_param(self._param_index(f"cpu.id{k}"))) for k in (2, 1, 0)]
        self.debug_print("SYS", "----------------------------\n")
        self.debug_print("SYS", f"{DEVICE_TYPE.decode()} is up and running!\n")
        self.debug_print("SYS", f"Build 0:{fw} ({fw}) CLEAN\n")
        self.debug_print(
            "SYS", "I am 0x{:08X}{:08X}{:08X} and I have 1024KB of flash!\n".format(*ids)
        )
        self.debug_print("CFGBLK", "v1, verification [OK]\n")
        self.debug_print("DECK_CORE", f"{len(self.decks)} deck(s) found\n")
        self._print_choice("estimator")
        self._print_choice("controller")
        self.debug_print("SYS", "Self test passed!\n")
        self.debug_print("SYS", "Free heap: 17440 bytes\n")

    def _print_choice(self, which: str) -> None:
        value = int(self.sim.get_param(self.index, f"stabilizer.{which}"))
        if which == "controller":
            n = value if value in CONTROLLER_NAMES else 1
            self.debug_print("CONTROLLER", f"Using {CONTROLLER_NAMES[n]} ({n}) controller\n")
        else:
            n = value if value in ESTIMATOR_NAMES else 1
            self.debug_print("ESTIMATOR", f"Using {ESTIMATOR_NAMES[n]} ({n}) estimator\n")

    def _deck_param(self, name: str) -> _LocalParam:
        attached = int(name in self.decks)
        return _LocalParam(
            ParamSpec("deck", name, "uint8", True, f"1: the {name[2:]} deck is attached"),
            lambda: attached,
            lambda v: None,
        )

    def restore_default_params(self) -> None:
        """Put every writable simulator parameter of this drone back to its boot value."""
        for spec in PARAMETERS:
            if not spec.read_only:
                self.sim.set_param(self.index, spec.full_name, self._defaults[spec.full_name])

    # -- time -------------------------------------------------------------------------
    @property
    def now_ms(self) -> int:
        """Firmware tick count [ms] (the simulator's)."""
        return self.sim.tick

    # -- parameters -------------------------------------------------------------------
    @property
    def param_specs(self) -> tuple[ParamSpec, ...]:
        return PARAMETERS + tuple(p.spec for p in self._local)

    def get_param(self, param_id: int) -> float | int:
        """Value of parameter ``param_id`` (an index into :attr:`param_specs`)."""
        n = len(PARAMETERS)
        if param_id < n:
            return self.sim.get_param(self.index, PARAMETERS[param_id].full_name)
        p = self._local[param_id - n]
        value = p.get()
        return float(value) if p.spec.c_type == "float" else int(value)

    def set_param(self, param_id: int, value: float) -> float | int:
        """Set parameter ``param_id``; raises ``ReadOnlyParamError`` or ``InputError``."""
        n = len(PARAMETERS)
        if param_id < n:
            name = PARAMETERS[param_id].full_name
            before = self.sim.get_param(self.index, name)
            stored = self.sim.set_param(self.index, name, value)
            if name in ("stabilizer.controller", "stabilizer.estimator") and stored != before:
                # stabilizer.c re-initialises the controller (estimator) on a change, and
                # controllerInit / stateEstimatorSwitchTo print which one runs
                self._print_choice(name.partition(".")[2])
            return stored
        p = self._local[param_id - n]
        if p.spec.read_only:  # pragma: no cover - all local parameters are writable
            raise ReadOnlyParamError("parameter is read-only", field=p.spec.full_name)
        stored = p.spec.coerce(value)
        p.set(stored)
        return stored if p.spec.c_type == "float" else int(stored)

    def _param_index(self, full_name: str) -> int:
        for i, spec in enumerate(self.param_specs):
            if spec.full_name == full_name:
                return i
        raise KeyError(full_name)

    # -- persistent parameters (param_logic.c paramPersistent*) -----------------------
    def is_persistent(self, param_id: int) -> bool:
        """True if the firmware can store parameter ``param_id`` persistently."""
        return self.param_specs[param_id].full_name in PERSISTENT_PARAMS

    def _stored(self) -> dict[str, float | int]:
        store = self.persistent.get(_PERSISTENT_KEY)
        if not isinstance(store, dict):
            store = self.persistent[_PERSISTENT_KEY] = {}
        return store

    def persistent_store(self, param_id: int) -> bool:
        """Keep the current value of ``param_id`` over reboots; False if not persistent."""
        if not self.is_persistent(param_id):
            return False
        self._stored()[self.param_specs[param_id].full_name] = self.get_param(param_id)
        return True

    def persistent_state(self, param_id: int) -> float | int | None:
        """The stored value of ``param_id``, or None if nothing is stored."""
        return self._stored().get(self.param_specs[param_id].full_name)

    def persistent_clear(self, param_id: int) -> bool:
        """Forget the stored value (the firmware's ``storageDelete`` succeeds either way)."""
        self._stored().pop(self.param_specs[param_id].full_name, None)
        return True

    def _apply_persistent(self) -> None:
        """At boot, stored values replace the defaults (``paramLogicStorageInit``)."""
        for name, value in self._stored().items():
            try:
                self.set_param(self._param_index(name), value)
            except (KeyError, InputError):  # a parameter that no longer exists
                continue

    def default_param(self, param_id: int) -> float | int:
        n = len(PARAMETERS)
        if param_id < n:
            return self._defaults[PARAMETERS[param_id].full_name]
        value = self._local_defaults[param_id - n]
        return float(value) if self._local[param_id - n].spec.c_type == "float" else int(value)

    # -- logging ----------------------------------------------------------------------
    def log_values(self) -> dict[str, float | int]:
        """Every log variable now (computed once per tick)."""
        now = self.now_ms
        if self._log_cache is not None and self._log_cache[0] == now:
            return self._log_cache[1]
        values: dict[str, float | int] = dict(self.sim.log_variables(self.index))
        for name, get in self._firmware_log.items():
            values[name] = get()
        self._log_cache = (now, values)
        return values

    def log_row(self, names: tuple[str, ...], *, fresh: bool = False) -> list[float | int]:
        """The values of the log variables ``names`` now, in order (equal to
        ``[log_values()[n] for n in names]``): the simulator's from the tick's shared
        :class:`SwarmLog` columns, or with ``fresh`` from this drone's state as it is now
        (a one-shot sample may follow a command in the same tick)."""
        if fresh:
            sim_values: dict = self.sim.log_variables(self.index)
            return [self._log_value(n, sim_values) for n in names]
        firmware = self._firmware_log
        simulated = self._log_plans.get(names)
        if simulated is None:
            simulated = self._log_plans[names] = tuple(n for n in names if n not in firmware)
        cols = self.swarm_log.columns(simulated)
        i = self.index
        return [firmware[n]() if n in firmware else cols[n][i] for n in names]

    def _log_value(self, name: str, sim_values: dict) -> float | int:
        get = self._firmware_log.get(name)
        return sim_values[name] if get is None else get()

    def _zrange_mm(self) -> int:
        """``range.zrange``: the down-facing VL53L1x of a Flow or Z-ranger deck, the distance
        along the body's z axis to the floor (z = 0) in mm, 0..4000 (0 without such a deck)."""
        if not any(d in ZRANGER_DECKS for d in self.decks):
            return 0
        state = self.sim.state[self.index]
        tilt = math.cos(float(state[6])) * math.cos(float(state[7]))
        if tilt <= 0.1:
            return ZRANGE_MAX_MM
        return int(min(max(float(state[2]) / tilt * 1000.0, 0.0), ZRANGE_MAX_MM))

    def info_bits(self) -> int:
        t = self.now_ms / 1000.0
        hl = self.high_level
        return self.supervisor.info_bits(
            hl_active=hl.active,
            hl_finished=hl.planner.is_finished(t),
            hl_disabled=hl.planner.is_disabled,
        )

    @property
    def supervisor_state(self) -> SupervisorState:
        return self.supervisor.state

    # -- control ----------------------------------------------------------------------
    def _stop_high_level(self) -> None:
        self.high_level.stop(0)

    def _tell_high_level(self) -> None:
        self.high_level.tell_state(*self._last)

    def power_off(self) -> None:
        """The nRF51 cuts the STM32's power (``SYSOFF``): motors off, nothing answers."""
        self.powered = False
        self.sim.set_setpoint(self.index, StopSetpoint())
        self._applied = StopSetpoint()

    def power_on(self) -> None:
        """The STM32 boots again (``SYSON``, or a reset): parameters back to their defaults
        (then the persistent ones), firmware state reset, the boot banner printed; the body
        stays where it is."""
        self.restore_default_params()
        self.reset()
        self.powered = True
        self.boot()

    def control_step(self, state_row: np.ndarray, pwm_row: np.ndarray) -> Setpoint:
        """One 100 Hz step before the physics runs; returns the setpoint given to the drone.

        ``state_row`` is the drone's ``(12,)`` state and ``pwm_row`` its ``(4,)`` motor PWM.
        """
        if not self.powered:
            return StopSetpoint()
        now = self.now_ms
        row = state_row.tolist()  # Python floats: cheaper to index and compute with
        pos = np.array(row[0:3], float)
        vel = _world_velocity(row)
        yaw = row[8]
        self._last = (pos, vel, yaw)
        sup = self.supervisor
        self.high_level.block(not sup.can_fly)
        if sup.can_fly:
            hl_sp = self.high_level.setpoint(now / 1000.0, pos, vel, yaw)
            if hl_sp is not None:
                self.commander.set_setpoint(hl_sp, Priority.HIGHLEVEL, now)
        active = self.commander.active
        sup.update(
            now,
            setpoint_age_ms=now - active.timestamp_ms,
            motor_pwm_max=float(pwm_row.max()),
            roll_rad=row[6],
            pitch_rad=row[7],
        )
        final = sup.override(active.setpoint, row[2])
        if final != self._applied:
            self.sim.set_setpoint(self.index, final)
            self._applied = final
        return final

    def boot(self, steps: int = 5) -> None:
        """Run the supervisor through its start-up states (no time passes)."""
        state = self.sim.state[self.index]
        # the high-level commander plans from where the body is, even before the first step
        self._last = (np.array(state[0:3], float), _world_velocity(state), float(state[8]))
        self.high_level.tell_state(*self._last)
        for _ in range(steps):
            self.supervisor.update(
                self.now_ms,
                setpoint_age_ms=0,
                motor_pwm_max=0.0,
                roll_rad=float(state[6]),
                pitch_rad=float(state[7]),
            )
        self.sim.set_setpoint(self.index, StopSetpoint())
        self._applied = StopSetpoint()
        self._apply_persistent()
        # the simulator's power cycle: controller and estimator re-initialised, the boot-time
        # parameters (filters) latched with the values just set, power management restarted
        self.sim.reboot(self.index)
        self._console.clear()
        self._print_banner()
