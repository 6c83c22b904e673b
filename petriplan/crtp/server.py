"""The simulated-Crazyflie server: N drones, one UDP port each, in real time.

::

    from petriplan.crtp import CrazyflieServer, ServerConfig

    with CrazyflieServer(ServerConfig(n_drones=3)) as server:
        print(server.uris)          # ['udp://127.0.0.1:19850', ..., 'udp://127.0.0.1:19852']
        ...                         # connect cflib to those URIs

One thread serves everything: it waits on all sockets at once (``selectors``, always with a
timeout), answers packets as they arrive, and, while a client is connected, runs the
simulation in 10 ms control steps (ten 1 ms physics ticks of the shared
:class:`~petriplan.drone.Simulator` each) paced by ``time.monotonic``.  If the machine falls
behind by more than ``max_lag_s`` the simulation slips (runs slower than the wall clock)
rather than bursting.  With no client for ``idle_timeout_s`` the simulation pauses (no CPU is
used) unless ``run_when_idle``; ``realtime=False`` never advances on its own (tests step it
with :meth:`CrazyflieServer.advance`).  ``stop()`` wakes the thread, joins it with a timeout
and closes the sockets.

The server is the only owner of the simulator and the firmware objects; other threads reach
them through the thread-safe methods here or inside ``with server.lock:``.
"""

from __future__ import annotations

import contextlib
import dataclasses
import logging
import math
import selectors
import socket
import threading
import time
from dataclasses import dataclass

import numpy as np

from petriplan.crtp.broadcast import BroadcastListener, BroadcastStats
from petriplan.crtp.errors import TransportError
from petriplan.crtp.firmware import (
    CONTROL_STEP_MS,
    DECKS,
    Poly4D,
    VirtualCrazyflie,
    encode_poly4d,
)
from petriplan.crtp.firmware.supervisor import WatchdogTimeouts
from petriplan.crtp.firmware.vehicle import SwarmLog
from petriplan.crtp.packet import CRTPPacket
from petriplan.crtp.realtime import RealtimeMeter, RealtimeStats
from petriplan.crtp.services import Router, default_services
from petriplan.crtp.services.log import LogService
from petriplan.crtp.services.param import ParamService
from petriplan.crtp.transport import DEFAULT_SOCKET_BUFFER_BYTES, TransportStats, UdpTransport
from petriplan.drone import Simulator
from petriplan.errors import InputError, InternalError

__all__ = ["ServerConfig", "CrazyflieServer", "DroneStatus", "DEFAULT_BASE_PORT"]

logger = logging.getLogger(__name__)

#: cflib's UDP scan probes ports 19850-19859.
DEFAULT_BASE_PORT = 19850
_MAX_STEPS_PER_WAKEUP = 5
_IDLE_WAIT_S = 0.2


def _positive(value, field: str, *, allow_zero: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"must be a finite number, got {value!r}", field=field)
    if value < 0 or (value == 0 and not allow_zero):
        raise InputError(f"must be {'>= 0' if allow_zero else '> 0'}, got {value!r}", field=field)
    return float(value)


@dataclass(frozen=True)
class ServerConfig:
    """Server settings.

    ``n_drones`` drones listen on ``host:base_port + i`` (``base_port=0``: ports picked by the
    system, read them from :attr:`CrazyflieServer.uris`).  ``initial_positions_m``: ``(N, 3)``
    start positions [m] (default: a 0.5 m line along x on the floor).  ``idle_timeout_s``: a
    client silent this long counts as gone (cflib pings every 0.1 s).  ``max_lag_s``: how far
    the simulation may trail the wall clock before it slips.  The noise and delay fields go to
    the :class:`~petriplan.drone.Simulator` (``seed`` seeds its noise).
    ``max_packets_per_wakeup``: datagrams read from one drone's socket before the loop steps
    the simulation if it is due (the rest wait in the socket).  ``socket_buffer_bytes``: the
    ``SO_RCVBUF`` / ``SO_SNDBUF`` request of every socket (0: the system default, which holds
    only 256 small datagrams on Linux).  ``broadcast``: also listen on a broadcast port
    (:mod:`petriplan.crtp.broadcast`), ``broadcast_port`` (default None: ``base_port - 1``,
    19849, or a system-picked port if that one is taken or ``base_port`` is 0; 0: always
    system-picked).  ``decks``: the decks every drone carries (``deck.<name>`` parameter
    names, :data:`~petriplan.crtp.firmware.DECKS`); ``drone_decks``: one tuple per drone of
    further decks (a scenario's robot types say which).

    Raises
    ------
    InputError
        For a field out of its range (the error's ``field`` names it).
    """

    n_drones: int = 1
    host: str = "127.0.0.1"
    base_port: int = DEFAULT_BASE_PORT
    initial_positions_m: tuple[tuple[float, float, float], ...] | None = None
    realtime: bool = True
    run_when_idle: bool = False
    idle_timeout_s: float = 1.0
    max_lag_s: float = 0.1
    max_packets_per_wakeup: int = 256
    feedback_delay_s: float = 0.0
    position_noise_std_m: float = 0.0
    seed: int = 0
    watchdog: WatchdogTimeouts = WatchdogTimeouts()
    decks: tuple[str, ...] = ()
    drone_decks: tuple[tuple[str, ...], ...] | None = None
    socket_buffer_bytes: int = DEFAULT_SOCKET_BUFFER_BYTES
    broadcast: bool = True
    broadcast_port: int | None = None

    def __post_init__(self) -> None:
        n = self.n_drones
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 1000:
            raise InputError(f"must be a whole number in 1..1000, got {n!r}", field="n_drones")
        p = self.base_port
        if isinstance(p, bool) or not isinstance(p, int) or not (p == 0 or 1 <= p <= 65535 - n + 1):
            raise InputError(
                f"must be 0 or a UDP port leaving room for {n} drones (1..{65536 - n}), got {p!r}",
                field="base_port",
            )
        if not isinstance(self.host, str) or not self.host:
            raise InputError("must be an IPv4 address", field="host")
        try:
            socket.inet_aton(self.host)
        except OSError:
            raise InputError(f"not an IPv4 address: {self.host!r}", field="host") from None
        if self.initial_positions_m is not None:
            pos = np.asarray(self.initial_positions_m, dtype=float)
            if pos.shape != (n, 3) or not np.all(np.isfinite(pos)):
                raise InputError(
                    f"must be {n} finite (x, y, z) positions", field="initial_positions_m"
                )
            object.__setattr__(
                self, "initial_positions_m", tuple(tuple(float(v) for v in row) for row in pos)
            )
        _positive(self.idle_timeout_s, "idle_timeout_s")
        _positive(self.max_lag_s, "max_lag_s")
        _positive(self.feedback_delay_s, "feedback_delay_s", allow_zero=True)
        _positive(self.position_noise_std_m, "position_noise_std_m", allow_zero=True)
        if isinstance(self.decks, str) or not all(d in DECKS for d in self.decks):
            raise InputError(
                f"must be deck names among {', '.join(DECKS)}, got {self.decks!r}", field="decks"
            )
        object.__setattr__(self, "decks", tuple(self.decks))
        if self.drone_decks is not None:
            per = tuple(tuple(d) for d in self.drone_decks)
            if len(per) != n or any(x not in DECKS for d in per for x in d):
                raise InputError(
                    f"must be {n} lists of deck names among {', '.join(DECKS)}, got "
                    f"{self.drone_decks!r}",
                    field="drone_decks",
                )
            object.__setattr__(self, "drone_decks", per)
        b = self.broadcast_port
        if b is not None and (
            isinstance(b, bool)
            or not isinstance(b, int)
            or not 0 <= b <= 65535
            or (p != 0 and p <= b < p + n)
        ):
            raise InputError(
                f"must be 0 or a UDP port outside the drones' {p}..{p + n - 1}, got {b!r}",
                field="broadcast_port",
            )
        for name in ("max_packets_per_wakeup", "socket_buffer_bytes"):
            m = getattr(self, name)
            low = 1 if name == "max_packets_per_wakeup" else 0
            if isinstance(m, bool) or not isinstance(m, int) or m < low:
                raise InputError(f"must be a whole number >= {low}, got {m!r}", field=name)

    def decks_of(self, drone: int) -> tuple[str, ...]:
        """The decks drone ``drone`` carries: :attr:`decks`, then its :attr:`drone_decks`."""
        own = () if self.drone_decks is None else self.drone_decks[drone]
        return self.decks + tuple(d for d in own if d not in self.decks)


@dataclass(frozen=True)
class DroneStatus:
    """A snapshot of one simulated drone (for status lines and tests)."""

    index: int
    uri: str
    client: str | None
    connected: bool
    position_m: tuple[float, float, float]
    supervisor_state: str
    info_bits: int
    motor_pwm: tuple[int, int, int, int]
    packets_in: int
    packets_out: int


class _Endpoint:
    """One drone: its transport, firmware and services."""

    def __init__(
        self,
        sim: Simulator,
        index: int,
        transport: UdpTransport,
        timeouts: WatchdogTimeouts,
        decks: tuple[str, ...] = (),
        swarm_log: SwarmLog | None = None,
    ) -> None:
        self.transport = transport
        self.vehicle = VirtualCrazyflie(
            sim, index, timeouts=timeouts, decks=decks, swarm_log=swarm_log
        )
        #: True while a broadcast is dispatched: its replies go nowhere
        self.muted = False
        self.build_services()

    def send(self, packet: CRTPPacket) -> bool:
        return not self.muted and self.transport.send_packet(packet)

    def build_services(self) -> None:
        self.services = default_services(self.vehicle, self.send)
        self.router = Router(self.services)
        self.log = next(s for s in self.services if isinstance(s, LogService))
        self.param = next(s for s in self.services if isinstance(s, ParamService))

    def active(self, now_s: float, idle_timeout_s: float) -> bool:
        return (
            self.transport.client is not None
            and self.transport.seconds_since_rx(now_s) < idle_timeout_s
        )


class CrazyflieServer:
    """Simulated Crazyflies speaking CRTP over UDP (see the module docstring).

    Use it as a context manager, or call :meth:`start` and :meth:`stop`.

    Parameters
    ----------
    config : ServerConfig, optional
        Drones, ports, timing and simulator settings (default: one drone on port 19850).
    simulator : Simulator, optional
        The simulator to serve (it must have ``config.n_drones`` drones); otherwise one is
        built from the config.

    Raises
    ------
    InputError
        For a simulator whose drone count differs from the config's.
    TransportError
        From :meth:`start`, if a port is taken.
    """

    def __init__(
        self, config: ServerConfig | None = None, *, simulator: Simulator | None = None
    ) -> None:
        self.config = cfg = config or ServerConfig()
        if simulator is None:
            pos = None if cfg.initial_positions_m is None else np.array(cfg.initial_positions_m)
            simulator = Simulator(
                cfg.n_drones,
                initial_positions=pos,
                feedback_delay_s=cfg.feedback_delay_s,
                position_noise_std_m=cfg.position_noise_std_m,
                rng=cfg.seed,
            )
        elif simulator.n_drones != cfg.n_drones:
            raise InputError(
                f"the simulator has {simulator.n_drones} drones, the config {cfg.n_drones}",
                field="simulator",
            )
        self.simulator = simulator
        #: Held by the server thread while it handles packets or steps; hold it to read or
        #: change the simulator or firmware objects from another thread.
        self.lock = threading.RLock()
        self._endpoints: list[_Endpoint] = []
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._wake_r: socket.socket | None = None
        self._wake_w: socket.socket | None = None
        self._broadcast: BroadcastListener | None = None
        self._anchor_s = 0.0
        self._running = False
        self._meter = RealtimeMeter()

    # -- life cycle -------------------------------------------------------------------
    def start(self) -> CrazyflieServer:
        """Bind every port, boot the drones and start the server thread.

        Returns
        -------
        CrazyflieServer
            ``self`` (already started: a second call does nothing).

        Raises
        ------
        TransportError
            If a port cannot be bound (no socket is left open).
        """
        if self._thread is not None:
            return self
        cfg = self.config
        transports: list[UdpTransport] = []
        try:
            for i in range(cfg.n_drones):
                port = 0 if cfg.base_port == 0 else cfg.base_port + i
                transports.append(
                    UdpTransport(cfg.host, port, buffer_bytes=cfg.socket_buffer_bytes).open()
                )
        except TransportError:
            for t in transports:
                t.close()
            raise
        # compile the physics kernel before the first client can ask anything: a first
        # compilation inside the serving thread would stall every answer for seconds
        try:
            self._broadcast = self._open_broadcast() if cfg.broadcast else None
            self.simulator.warm_up()
        except BaseException:  # a taken port, or Ctrl-C while compiling: leave no socket open
            for t in transports:
                t.close()
            if self._broadcast is not None:
                self._broadcast.close()
                self._broadcast = None
            raise
        swarm_log = SwarmLog(self.simulator)  # one per-tick log snapshot for all drones
        self._endpoints = [
            _Endpoint(self.simulator, i, t, cfg.watchdog, cfg.decks_of(i), swarm_log)
            for i, t in enumerate(transports)
        ]
        for ep in self._endpoints:
            ep.vehicle.boot()
        self._wake_r, self._wake_w = socket.socketpair()
        self._wake_r.setblocking(False)
        self._stop.clear()
        self._thread = threading.Thread(target=self._serve, name="crtp-server", daemon=True)
        self._thread.start()
        logger.info("serving %d simulated Crazyflie(s) on %s", cfg.n_drones, ", ".join(self.uris))
        return self

    def _open_broadcast(self) -> BroadcastListener:
        cfg = self.config
        port = cfg.broadcast_port
        if port is None:
            port = cfg.base_port - 1 if cfg.base_port > 1 else 0
        listener = BroadcastListener(cfg.host, port, buffer_bytes=cfg.socket_buffer_bytes)
        try:
            return listener.open()
        except TransportError as exc:
            if cfg.broadcast_port is not None or port == 0:
                raise
            logger.warning("broadcast port %d: %s; using a system-picked port", port, exc)
            return BroadcastListener(cfg.host, 0, buffer_bytes=cfg.socket_buffer_bytes).open()

    def stop(self, timeout_s: float = 5.0) -> None:
        """Stop the thread (joined within ``timeout_s``) and close every socket."""
        thread, self._thread = self._thread, None
        if thread is not None:
            self._stop.set()
            self._wake()
            thread.join(timeout_s)
            if thread.is_alive():  # pragma: no cover - the loop never blocks that long
                logger.warning("CRTP server thread did not stop within %.1f s", timeout_s)
        for ep in self._endpoints:
            ep.transport.close()
        if self._broadcast is not None:
            self._broadcast.close()
        for s in (self._wake_r, self._wake_w):
            if s is not None:
                s.close()
        self._wake_r = self._wake_w = None

    def __enter__(self) -> CrazyflieServer:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    @property
    def is_running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    @property
    def uris(self) -> list[str]:
        """cflib URIs of the drones, ``udp://host:port`` (after :meth:`start`)."""
        return [ep.transport.uri for ep in self._endpoints]

    @property
    def ports(self) -> list[int]:
        return [ep.transport.port for ep in self._endpoints]

    @property
    def broadcast_uri(self) -> str | None:
        """``udp://host:port`` of the broadcast port (after :meth:`start`; None without one):
        give it to :class:`~petriplan.crtp.broadcast.Broadcaster`."""
        return None if self._broadcast is None else self._broadcast.uri

    @property
    def broadcast_port(self) -> int | None:
        return None if self._broadcast is None else self._broadcast.port

    @property
    def time_s(self) -> float:
        """Simulation time [s]."""
        return self.simulator.time_s

    @property
    def slips(self) -> int:
        """How often the loop fell more than ``max_lag_s`` behind and slipped."""
        return self._meter.slips

    @property
    def steps(self) -> int:
        """10 ms control steps run so far (real-time and :meth:`advance` ones)."""
        return self._meter.steps

    def realtime_stats(self, window_s: float = 2.0) -> RealtimeStats:
        """The real-time factor over the last ``window_s`` seconds and since the start,
        slips, lag and the server thread's load (see
        :class:`~petriplan.crtp.realtime.RealtimeStats`)."""
        window_s = _positive(window_s, "window_s")
        with self.lock:
            now = time.monotonic()
            lag = max(0.0, now - (self._anchor_s + self.simulator.time_s)) if self._running else 0.0
            return self._meter.stats(now, running=self._running, lag_s=lag, window_s=window_s)

    def realtime_factor(self, window_s: float = 2.0) -> float:
        """Simulated seconds per wall second over the last ``window_s`` of running time."""
        return self.realtime_stats(window_s).factor

    @property
    def simulating(self) -> bool:
        """True while the real-time clock drives the simulation (a client is connected)."""
        return self._running

    # -- thread-safe access -----------------------------------------------------------
    def vehicle(self, drone: int) -> VirtualCrazyflie:
        """The firmware object of ``drone`` (use it inside ``with server.lock:``)."""
        return self._endpoints[drone].vehicle

    def status(self) -> list[DroneStatus]:
        """A snapshot of every drone."""
        now = time.monotonic()
        with self.lock:
            pos = self.simulator.positions_m
            pwm = self.simulator.motor_pwm
            out = []
            for i, ep in enumerate(self._endpoints):
                c = ep.transport.client
                out.append(
                    DroneStatus(
                        i,
                        ep.transport.uri,
                        None if c is None else f"{c[0]}:{c[1]}",
                        ep.active(now, self.config.idle_timeout_s),
                        (float(pos[i, 0]), float(pos[i, 1]), float(pos[i, 2])),
                        ep.vehicle.supervisor_state.name,
                        ep.vehicle.info_bits(),
                        (int(pwm[i, 0]), int(pwm[i, 1]), int(pwm[i, 2]), int(pwm[i, 3])),
                        ep.transport.stats.received,
                        ep.transport.stats.sent,
                    )
                )
            return out

    def link_stats(self) -> list[TransportStats]:
        """A copy of every drone's transport counters (received, sent, dropped, probes,
        connections, send errors, the socket's receive buffer)."""
        with self.lock:
            return [dataclasses.replace(ep.transport.stats) for ep in self._endpoints]

    def broadcast_stats(self) -> BroadcastStats | None:
        """A copy of the broadcast port's counters (None without a broadcast port)."""
        with self.lock:
            b = self._broadcast
            return None if b is None else dataclasses.replace(b.stats)

    def get_param(self, drone: int, full_name: str) -> float | int:
        with self.lock:
            return self.simulator.get_param(drone, full_name)

    def toc_item_requests(self, drone: int) -> tuple[int, int]:
        """How many parameter and log TOC items ``drone`` has been asked for."""
        with self.lock:
            ep = self._endpoints[drone]
            return ep.param.item_requests, ep.log.item_requests

    def advance(self, duration_s: float) -> None:
        """Run ``duration_s`` of simulation now (whole 10 ms steps), whatever the clock."""
        n = round(_positive(duration_s, "duration_s", allow_zero=True) * 1000 / CONTROL_STEP_MS)
        with self.lock:
            for _ in range(n):
                self._step()

    def reboot(self, drone: int) -> None:
        """Power-cycle ``drone``: firmware state, parameters, log blocks and thrust lock reset;
        the body is put back at its start position, at rest."""
        with self.lock:
            ep = self._endpoints[drone]
            start = np.zeros(12)
            if self.config.initial_positions_m is not None:
                start[0:3] = self.config.initial_positions_m[drone]
            else:
                start[0] = 0.5 * drone
            self.simulator.set_state(drone, start)
            ep.vehicle.restore_default_params()
            ep.vehicle.reset()
            ep.build_services()
            ep.vehicle.boot()

    def upload_trajectory(
        self, drone: int, pieces: list[Poly4D], *, trajectory_id: int = 1, offset_bytes: int = 0
    ) -> None:
        """Write ``pieces`` into ``drone``'s trajectory memory and define ``trajectory_id``
        on them, so that cflib's ``start_trajectory(trajectory_id)`` flies them (cflib itself
        cannot upload: the simulated drone lists no memories)."""
        data = encode_poly4d(pieces)
        with self.lock:
            hl = self._endpoints[drone].vehicle.high_level
            if not hl.write_trajectory_memory(offset_bytes, data):
                raise InputError(
                    f"{len(data)} bytes at offset {offset_bytes} do not fit the "
                    "4096-byte trajectory memory",
                    field="pieces",
                )
            if hl.define_trajectory(trajectory_id, 1, 0, offset_bytes, len(pieces)) != 0:
                raise InputError(
                    f"trajectory id must be below 10, got {trajectory_id}", field="trajectory_id"
                )

    # -- the loop ---------------------------------------------------------------------
    def _wake(self) -> None:
        if self._wake_w is not None:
            with contextlib.suppress(OSError):  # only if the pair is already closed
                self._wake_w.send(b"\0")

    def _step(self) -> None:
        sim = self.simulator
        state = sim.state
        pwm = sim.motor_pwm
        for i, ep in enumerate(self._endpoints):
            try:
                ep.vehicle.control_step(state[i], pwm[i])
            except Exception:  # a firmware-model bug must not stop the other drones
                logger.exception("drone %d: control step failed", i)
        sim.advance(CONTROL_STEP_MS)
        for ep in self._endpoints:
            if ep.transport.client is not None:
                try:
                    ep.router.step()
                except Exception:
                    logger.exception("drone %d: periodic service output failed", ep.vehicle.index)
        self._meter.steps += 1

    def _drain(self, ep: _Endpoint) -> None:
        for incoming in ep.transport.receive_batch(self.config.max_packets_per_wakeup):
            try:
                if incoming.new_connection:
                    ep.router.new_connection()
                ep.router.dispatch(incoming.packet)
            except Exception:  # a service bug must not take every drone down
                logger.exception("drone %d: error handling %r", ep.vehicle.index, incoming.packet)

    def _drain_broadcast(self, listener: BroadcastListener) -> None:
        for packet in listener.receive_batch(self.config.max_packets_per_wakeup):
            for ep in self._endpoints:
                ep.muted = True
                try:
                    ep.router.dispatch(packet)
                except Exception:
                    logger.exception(
                        "drone %d: error handling broadcast %r", ep.vehicle.index, packet
                    )
                finally:
                    ep.muted = False

    def _serve(self) -> None:
        cfg = self.config
        sel = selectors.DefaultSelector()
        try:
            for ep in self._endpoints:
                sel.register(ep.transport.fileno(), selectors.EVENT_READ, ep)
            if self._wake_r is None:
                raise InternalError("the server loop runs without its wake-up socket")
            sel.register(self._wake_r, selectors.EVENT_READ, None)
            if self._broadcast is not None:
                sel.register(self._broadcast.fileno(), selectors.EVENT_READ, self._broadcast)
            step_s = CONTROL_STEP_MS / 1000.0
            last = woke = time.monotonic()
            while not self._stop.is_set():
                now = time.monotonic()
                running = cfg.realtime and (cfg.run_when_idle or self._link_active(now))
                if running and not self._running:
                    self._anchor_s = now - self.simulator.time_s
                with self.lock:
                    self._meter.add(
                        now,
                        wall_s=now - last if self._running else 0.0,
                        sim_s=0.0,
                        busy_s=now - woke,
                    )
                last = now
                self._running = running
                if running:
                    due = self._anchor_s + self.simulator.time_s + step_s
                    timeout = min(max(0.0, due - now), _IDLE_WAIT_S)
                else:
                    timeout = _IDLE_WAIT_S
                events = sel.select(timeout)
                woke = time.monotonic()
                with self.lock:
                    self._handle(events)
                    if running:
                        self._catch_up(step_s, sel)
        finally:
            sel.close()

    def _handle(self, events: list) -> None:
        for key, _ in events:
            if key.data is None:
                self._drain_wake()
            elif isinstance(key.data, BroadcastListener):
                self._drain_broadcast(key.data)
            else:
                self._drain(key.data)

    def _link_active(self, now_s: float) -> bool:
        timeout = self.config.idle_timeout_s
        b = self._broadcast
        if b is not None and b.seconds_since_rx(now_s) < timeout:
            return True
        return any(ep.active(now_s, timeout) for ep in self._endpoints)

    def _catch_up(self, step_s: float, sel: selectors.BaseSelector) -> None:
        for k in range(_MAX_STEPS_PER_WAKEUP):
            if time.monotonic() < self._anchor_s + self.simulator.time_s + step_s:
                break
            if k:  # behind: answer what arrived during the previous step before the next one
                self._handle(sel.select(0))
            self._step()
            self._meter.run_sim_s += step_s
        lag = time.monotonic() - (self._anchor_s + self.simulator.time_s)
        if lag > self.config.max_lag_s:
            self._anchor_s += lag
            self._meter.slips += 1

    def _drain_wake(self) -> None:
        if self._wake_r is None:
            raise InternalError("the server loop runs without its wake-up socket")
        try:
            while self._wake_r.recv(64):
                pass
        except (BlockingIOError, InterruptedError):
            pass
