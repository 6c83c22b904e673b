"""``petriplan crazyflie ...``: simulated Crazyflies for the unmodified cflib.

Sub-commands:

``petriplan crazyflie serve [--drones N] [--port 19850] [--host 127.0.0.1]
[--scenario FILE | --start X,Y,Z ...] [--deck NAME ...] [--broadcast-port P | --no-broadcast]
[--status-period S] [--duration S] [--quiet]``
    Serve N simulated Crazyflie 2.0s over CRTP/UDP, drone i on ``--port + i`` (cflib URI
    ``udp://HOST:PORT``; ``cflib.crtp.scan_interfaces()`` finds ports 19850-19859;
    ``--port 0`` lets the system pick free ports, printed at start).  The
    drones start at the scenario's robot positions (2-D starts get z = 0) or at the
    ``--start`` points (one option per drone), else on a 0.5 m line along x.  The simulation
    runs in real time while a client is connected.  For ``--duration`` seconds (exit 0), or
    until Ctrl-C (exit 130) or SIGTERM (exit 143), which close every socket at once, status
    lines are printed to **stdout** every ``--status-period`` seconds (default 1): the
    server's real-time factor over the last period (and since the start), its slips, lag and
    load, then one line per drone, for example (two lines, the second wrapped)::

        [  12.3 s] real time x1.000 (x0.999 overall) slips 0 lag 0.002 s load 41 %
        [  12.3 s] cf0 udp://127.0.0.1:19850 client 127.0.0.1:53211 FLYING
        x=+0.00 y=+0.00 z=+1.00 m pwm 38754

    The server also listens on a broadcast port (``--broadcast-port``, default ``--port`` - 1,
    printed at start; :mod:`petriplan.crtp.broadcast`): one datagram there reaches every drone.

Bad option values raise :class:`~petriplan.errors.InputError` naming the option (exit code 2
and one line from the top-level ``main``); a port already in use (or an address that cannot be
bound) is an :class:`~petriplan.errors.EnvironmentFault` naming ``--port`` (or
``--broadcast-port``; exit code 5).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from typing import TYPE_CHECKING

from petriplan.errors import EnvironmentFault, InputError

if TYPE_CHECKING:
    import numpy as np

__all__ = ["add_parser", "run_serve", "parse_point"]


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``crazyflie`` and its sub-commands on the top-level sub-parser set."""
    parser = subparsers.add_parser(
        "crazyflie",
        help="simulated Crazyflies speaking CRTP for cflib",
        description="Simulated Crazyflie 2.0s that the unmodified cflib connects to over UDP.",
    )
    sub = parser.add_subparsers(dest="crazyflie_command", metavar="SUBCOMMAND")
    sub.required = True
    serve = sub.add_parser(
        "serve",
        help="serve simulated drones on udp://HOST:PORT+i until Ctrl-C",
        description="Serve simulated Crazyflies over CRTP/UDP (drone i on PORT+i); a status "
        "line per drone goes to stdout every --status-period seconds.",
    )
    serve.add_argument(
        "--drones",
        type=int,
        default=None,
        help="number of drones (default: the scenario's robots, the number of "
        "--start points, or 1)",
    )
    serve.add_argument(
        "--port",
        type=int,
        default=19850,
        help="UDP port of drone 0; drone i listens on PORT+i; 0 lets the "
        "system pick free ports (19850)",
    )
    serve.add_argument("--host", default="127.0.0.1", help="IPv4 address to bind (127.0.0.1)")
    serve.add_argument(
        "--scenario", metavar="FILE", help="start the drones at this scenario's robot positions"
    )
    serve.add_argument(
        "--start",
        metavar="X,Y,Z",
        action="append",
        default=None,
        help="start position of the next drone [m] (repeat once per drone)",
    )
    serve.add_argument(
        "--status-period",
        type=float,
        default=1.0,
        metavar="S",
        help="seconds between status lines (1)",
    )
    serve.add_argument(
        "--duration",
        type=float,
        default=None,
        metavar="S",
        help="stop after S seconds (default: run until Ctrl-C)",
    )
    serve.add_argument(
        "--deck",
        action="append",
        default=None,
        metavar="NAME",
        help="a deck every drone carries, as its deck.NAME parameter names it (repeat; "
        "e.g. bcFlow2, bcLighthouse4; default none)",
    )
    serve.add_argument(
        "--broadcast-port",
        type=int,
        default=None,
        metavar="P",
        help="UDP port whose packets every drone receives (default PORT-1, or system-picked "
        "if that is taken; 0: system-picked)",
    )
    serve.add_argument(
        "--no-broadcast", action="store_true", help="do not listen on a broadcast port"
    )
    serve.add_argument("--quiet", action="store_true", help="no status lines")
    serve.set_defaults(func=run_serve)
    return parser


def parse_point(text: str, option: str) -> tuple[float, float, float]:
    """``"x,y,z"`` (or ``"x,y"``, z = 0) as three finite floats."""
    parts = [p.strip() for p in text.split(",")]
    if len(parts) not in (2, 3):
        raise InputError(f"expected X,Y,Z, found {text!r}", field=option)
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise InputError(f"expected numbers X,Y,Z, found {text!r}", field=option) from None
    if not all(math.isfinite(v) for v in values):
        raise InputError(f"coordinates must be finite, found {text!r}", field=option)
    if len(values) == 2:
        values.append(0.0)
    if values[2] < 0:
        raise InputError(f"z must be >= 0 (the floor is z = 0), found {text!r}", field=option)
    return values[0], values[1], values[2]


def _start_positions(args) -> tuple[np.ndarray | None, tuple[tuple[str, ...], ...] | None]:
    """The drones' start positions, and the decks each carries (its robot type's ``decks``)
    when they come from a scenario."""
    import numpy as np

    if args.scenario and args.start:
        raise InputError("give either --scenario or --start, not both", field="--start")
    if args.scenario:
        from petriplan.scenario import load_scenario

        scenario = load_scenario(args.scenario)
        robots = np.asarray(scenario.robots, dtype=float)
        if robots.ndim != 2 or robots.shape[1] not in (2, 3) or len(robots) == 0:
            raise InputError(
                f"robot starts of shape {robots.shape} are not (N, 2) or (N, 3)", field="--scenario"
            )
        if robots.shape[1] == 2:
            robots = np.column_stack([robots, np.zeros(len(robots))])
        decks = tuple(scenario.robot_type(i).decks for i in range(len(robots)))
        return robots, decks
    if args.start:
        return np.array([parse_point(s, "--start") for s in args.start]), None
    return None, None


def _status_line(t_s: float, st) -> str:
    x, y, z = st.position_m
    who = f"client {st.client}" if st.connected else "no client"
    return (
        f"[{t_s:7.1f} s] cf{st.index} {st.uri} {who} {st.supervisor_state} "
        f"x={x:+.2f} y={y:+.2f} z={z:+.2f} m pwm {max(st.motor_pwm)}"
    )


def _realtime_line(t_s: float, rt) -> str:
    if not rt.running:
        return f"[{t_s:7.1f} s] paused (no client) slips {rt.slips}"
    return (
        f"[{t_s:7.1f} s] real time x{rt.factor:.3f} (x{rt.overall_factor:.3f} overall) "
        f"slips {rt.slips} lag {rt.lag_s:.3f} s load {100 * rt.load:.0f} %"
    )


def run_serve(args) -> int:
    from petriplan.crtp import CrazyflieServer, ServerConfig, TransportError

    starts, drone_decks = _start_positions(args)
    n = args.drones
    if n is None:
        n = 1 if starts is None else len(starts)
    if n < 1:
        raise InputError(f"must be at least 1, got {n}", field="--drones")
    if starts is not None and len(starts) != n:
        what = "--scenario robots" if args.scenario else "--start points"
        raise InputError(f"{len(starts)} {what} for {n} drones", field="--drones")
    if args.port != 0 and not 1 <= args.port <= 65536 - n:
        raise InputError(
            f"must be 0 (system-picked ports) or leave room for {n} ports in "
            f"1..65535, got {args.port}",
            field="--port",
        )
    for option, value in (("--status-period", args.status_period), ("--duration", args.duration)):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise InputError(f"must be a positive number of seconds, got {value:g}", field=option)
    try:
        config = ServerConfig(
            n_drones=n,
            host=args.host,
            base_port=args.port,
            initial_positions_m=None if starts is None else starts,
            decks=tuple(args.deck or ()),
            drone_decks=drone_decks if drone_decks is not None and any(drone_decks) else None,
            broadcast=not args.no_broadcast,
            broadcast_port=args.broadcast_port,
        )
    except InputError as exc:
        field = {
            "host": "--host",
            "n_drones": "--drones",
            "decks": "--deck",
            "drone_decks": "--scenario",
            "broadcast_port": "--broadcast-port",
        }.get(exc.field or "", exc.field)
        raise InputError(exc.message, field=field) from None

    server = CrazyflieServer(config)
    try:
        server.start()
    except TransportError as exc:
        option = "--port"
        if args.broadcast_port is not None and f":{args.broadcast_port}:" in str(exc):
            option = "--broadcast-port"
        value = args.port if option == "--port" else args.broadcast_port
        raise EnvironmentFault(f"{option} {value}: {exc} (is another server running?)") from None
    out = sys.stdout
    try:
        print(
            f"serving {n} simulated Crazyflie(s): {', '.join(server.uris)}"
            + ("" if args.duration else "  (Ctrl-C to stop)"),
            file=out,
            flush=True,
        )
        if server.broadcast_uri is not None:
            print(f"broadcast to every drone: {server.broadcast_uri}", file=out, flush=True)
        t0 = time.monotonic()
        while True:
            left = None if args.duration is None else args.duration - (time.monotonic() - t0)
            if left is not None and left <= 0:
                break
            time.sleep(args.status_period if left is None else min(args.status_period, left))
            if not args.quiet:
                rt = server.realtime_stats(window_s=args.status_period)
                print(_realtime_line(server.time_s, rt), file=out)
                for st in server.status():
                    print(_status_line(server.time_s, st), file=out)
                out.flush()
    except KeyboardInterrupt:  # Ctrl-C or SIGTERM: close the sockets, then exit 130 / 143
        print("stopping", file=out, flush=True)
        raise
    finally:
        server.stop()
    return 0
