"""Benchmark of the Crazyflie simulator: simulated seconds per wall-clock second.

Workload ("hover and step"): N drones on a 0.5 m grid take off to 1 m with position
setpoints and, 1.5 s in, step 1 m in x; 1 kHz RK4 physics, 500 Hz attitude/rate and 100 Hz
position/velocity control, first-order motors, ground contact.  Each backend is warmed up
(numba compiles or loads its cache) before timing; the best of ``--repeat`` runs is kept.

Usage::

    python bench/drone.py [--duration 3] [--drones 1,10,100] [--repeat 3] [--no-write]

Prints a table and replaces the section between ``<!-- BEGIN drone -->`` and
``<!-- END drone -->`` of ``bench/RESULTS.md`` (through the shared ``bench/_results.py``: created
if missing, the rest preserved, written atomically).
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np
from _results import RESULTS, machine, table, update_section

from petriplan.drone import HAVE_NUMBA, PositionSetpoint, Simulator


def _grid(n: int) -> np.ndarray:
    side = int(np.ceil(np.sqrt(n)))
    idx = np.arange(n)
    return np.stack([0.5 * (idx % side), 0.5 * (idx // side), np.zeros(n)], axis=1)


def run_once(n: int, duration_s: float, backend: str) -> float:
    """Wall seconds for ``duration_s`` of the hover-and-step workload with ``n`` drones."""
    start = _grid(n)
    sim = Simulator(n, initial_positions=start, backend=backend)
    t0 = time.perf_counter()
    for i in range(n):
        sim.set_setpoint(i, PositionSetpoint(start[i, 0], start[i, 1], 1.0))
    first = min(1.5, duration_s)
    sim.step(first)
    for i in range(n):
        sim.set_setpoint(i, PositionSetpoint(start[i, 0] + 1.0, start[i, 1], 1.0))
    sim.step(duration_s - first)
    return time.perf_counter() - t0


def machine_info() -> str:
    """The shared machine line plus the numba version."""
    if HAVE_NUMBA:
        import numba

        return f"{machine()}, numba {numba.__version__}"
    return f"{machine()}, numba not installed"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--duration", type=float, default=3.0, help="simulated seconds per run")
    ap.add_argument("--drones", default="1,10,100", help="comma-separated team sizes")
    ap.add_argument("--repeat", type=int, default=3, help="runs per cell (best kept)")
    ap.add_argument("--no-write", action="store_true", help="do not update bench/RESULTS.md")
    args = ap.parse_args(argv)
    sizes = [int(s) for s in args.drones.split(",")]
    backends = (["numba"] if HAVE_NUMBA else []) + ["numpy"]

    for b in backends:  # warm-up: compile / load the numba cache, touch numpy code paths
        run_once(2, 0.05, b)

    rows = []
    for n in sizes:
        rtf = {}
        for b in backends:
            reps = args.repeat if (b == "numba" or n <= 10) else 1
            wall = min(run_once(n, args.duration, b) for _ in range(reps))
            rtf[b] = args.duration / wall
        rows.append((n, rtf))

    header = (
        f"Crazyflie simulator, hover-and-step workload, {args.duration:g} s simulated "
        f"per run; {machine_info()}"
    )
    cols = ["drones"] + [f"{b} real-time factor" for b in backends]
    body = []
    for n, rtf in rows:
        cells = [str(n)] + [f"{rtf[b]:,.1f}x" for b in backends]
        if len(backends) == 2:
            cells.append(f"{rtf['numba'] / rtf['numpy']:,.0f}")
        body.append(cells)
    if len(backends) == 2:
        cols.append("numba / numpy")
    text = table(cols, body)
    print(header)
    print(
        "(real-time factor = simulated seconds per wall-clock second; "
        "1 kHz RK4 physics, 500/100 Hz control)"
    )
    print(text)

    if not args.no_write:
        update_section(
            "drone",
            (
                "## Drone simulator (`python bench/drone.py`)\n\n"
                f"{header}.\n"
                "Real-time factor = simulated seconds per wall-clock second (1 kHz RK4 physics, "
                "500 Hz attitude/rate and 100 Hz position control; numba timed after its cache is "
                "loaded, best of the repeats).\n\n"
                f"{text}\n"
            ),
        )
        print(f"updated {RESULTS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
