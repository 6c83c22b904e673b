"""A Kinect as the position source of a simulated Crazyflie, through the unmodified cflib.

The seed's set-up: a Kinect sees the drone at 30 Hz and its position reaches the drone
about 0.15 s late (image processing and the radio), sent with cflib's ``send_extpos``; the
firmware's estimator fuses it.  The finding was that this is too slow for tight control.
This script reproduces it on a simulated drone (``petriplan.crtp.CrazyflieServer``, in this
process): the "Kinect" samples the simulated body's true position at ``--rate`` Hz and sends
each sample ``--delay`` seconds later; the drone takes off to 0.5 m with the high-level
commander, hovers, steps 0.5 m sideways and back, and lands.  The same flight runs once with
an ideal source (100 Hz, no delay) for comparison, and the script prints, for both, the
hover error and the step's overshoot and settling time measured on the true position::

    python examples/crazyflie/kinect_extpos.py                 # 30 Hz, 0.15 s (the Kinect)
    python examples/crazyflie/kinect_extpos.py --delay 0.05    # what a faster pipeline gives
"""

from __future__ import annotations

import argparse
import collections
import math
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402

from petriplan.crtp import CrazyflieServer, ServerConfig  # noqa: E402

HEIGHT_M, STEP_M = 0.5, 0.5


class Kinect(threading.Thread):
    """Samples the true position at ``rate_hz`` and sends each sample ``delay_s`` later."""

    def __init__(self, server: CrazyflieServer, cf: Crazyflie, rate_hz: float, delay_s: float):
        super().__init__(daemon=True)
        self.server, self.cf = server, cf
        self.period_s, self.delay_s = 1.0 / rate_hz, delay_s
        self.stop_event = threading.Event()
        self.sent = 0

    def run(self) -> None:
        pending: collections.deque = collections.deque()
        next_sample = time.monotonic()
        while not self.stop_event.is_set():
            now = time.monotonic()
            if now >= next_sample:
                pending.append((now + self.delay_s, self.server.status()[0].position_m))
                next_sample += self.period_s
            while pending and pending[0][0] <= now:
                _, (x, y, z) = pending.popleft()
                self.cf.extpos.send_extpos(x, y, z)
                self.sent += 1
            time.sleep(0.002)


def record(server: CrazyflieServer, seconds: float) -> list[tuple[float, float, float]]:
    """True positions every 20 ms for ``seconds``."""
    rows = []
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        rows.append(server.status()[0].position_m)
        time.sleep(0.02)
    return rows


def fly(rate_hz: float, delay_s: float) -> dict[str, float]:
    """One flight with the given position source; errors measured on the true position."""
    with CrazyflieServer(ServerConfig(base_port=0)) as server:
        cf = Crazyflie(rw_cache=None)
        with SyncCrazyflie(server.uris[0], cf=cf) as scf:
            kinect = Kinect(server, scf.cf, rate_hz, delay_s)
            kinect.start()
            time.sleep(1.0)  # the estimator locks on to the external positions
            hl = scf.cf.high_level_commander
            scf.cf.commander.send_notify_setpoint_stop()
            hl.takeoff(HEIGHT_M, 2.0)
            time.sleep(3.0)
            hover = record(server, 3.0)
            hl.go_to(STEP_M, 0.0, HEIGHT_M, 0.0, 1.0)
            step = record(server, 4.0)
            hl.go_to(0.0, 0.0, HEIGHT_M, 0.0, 1.0)
            time.sleep(3.0)
            hl.land(0.0, 2.0)
            time.sleep(2.5)
            kinect.stop_event.set()
            kinect.join(2.0)
    hover_err = [math.dist(p, (0.0, 0.0, HEIGHT_M)) for p in hover]
    xs = [p[0] for p in step]
    settled = [i for i, x in enumerate(xs) if abs(x - STEP_M) > 0.05]
    return {
        "hover_rms_cm": 100 * math.sqrt(sum(e * e for e in hover_err) / len(hover_err)),
        "hover_max_cm": 100 * max(hover_err),
        "overshoot_cm": 100 * max(0.0, max(xs) - STEP_M),
        "settle_s": 0.02 * (settled[-1] + 1) if settled else 0.0,
        "packets": float(kinect.sent),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rate", type=float, default=30.0, help="Kinect frame rate [Hz]")
    ap.add_argument("--delay", type=float, default=0.15, help="Kinect latency [s]")
    args = ap.parse_args(argv)
    if not (args.rate > 0 and args.delay >= 0):
        ap.error("--rate must be > 0 and --delay >= 0")
    cflib.crtp.init_drivers()
    runs = [
        ("ideal (100 Hz, 0 s)", 100.0, 0.0),
        (f"Kinect ({args.rate:g} Hz, {args.delay:g} s)", args.rate, args.delay),
    ]
    print(f"{'source':28s} {'hover rms':>10s} {'hover max':>10s} {'overshoot':>10s} {'settle':>8s}")
    for label, rate, delay in runs:
        r = fly(rate, delay)
        print(
            f"{label:28s} {r['hover_rms_cm']:8.1f}cm {r['hover_max_cm']:8.1f}cm "
            f"{r['overshoot_cm']:8.1f}cm {r['settle_s']:7.2f}s"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
