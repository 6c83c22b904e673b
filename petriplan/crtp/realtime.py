"""Real-time accounting of the CRTP server: how fast the simulation runs against the wall clock.

The server's loop runs 10 ms control steps paced by ``time.monotonic``; when the machine cannot
keep up it *slips* (the simulation runs slower than the wall clock instead of bursting, see
:mod:`petriplan.crtp.server`).  :class:`RealtimeMeter` is told, by the loop, how much wall time
passed while the simulation was meant to run, how much simulated time those steps covered and
how long the loop was busy (not waiting for packets), and keeps a short history of those
totals, so that :meth:`RealtimeMeter.stats` can report the real-time factor over the last
seconds as well as since the start.  Paused time (no client, see ``idle_timeout_s``) and
:meth:`CrazyflieServer.advance` steps count for nothing.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

__all__ = ["RealtimeStats", "RealtimeMeter"]

_SAMPLE_EVERY_S = 0.25
_HISTORY = 256  # samples: a minute at 4 per second


@dataclass(frozen=True)
class RealtimeStats:
    """The server's pacing (see :meth:`CrazyflieServer.realtime_stats`).

    ``factor``: simulated seconds per wall second over the last ``window_s`` of running time
    (1.0 = real time; NaN before the simulation has run).  ``overall_factor``: the same since
    the server started.  ``slips``: how often the loop fell more than ``max_lag_s`` behind and
    let the simulation slip.  ``lag_s``: how far the simulation trails the wall clock now.
    ``load``: the fraction of the window's wall time the server thread spent working (the
    rest it waited for packets or for the next step).  ``running``: the simulation is being
    driven by the clock now.
    """

    running: bool
    factor: float
    overall_factor: float
    window_s: float
    slips: int
    steps: int
    lag_s: float
    load: float


class RealtimeMeter:
    """Totals of running wall time, simulated time and busy time, with a short history.

    Not thread-safe: the server updates and reads it under its lock.
    """

    def __init__(self) -> None:
        self.run_wall_s = 0.0
        self.run_sim_s = 0.0
        self.busy_s = 0.0
        self.slips = 0
        self.steps = 0
        self._history: deque[tuple[float, float, float, float]] = deque(maxlen=_HISTORY)
        self._last_sample_s = -math.inf

    def add(self, now_s: float, *, wall_s: float, sim_s: float, busy_s: float) -> None:
        """Account one loop iteration ending at ``now_s`` (``time.monotonic``)."""
        self.run_wall_s += wall_s
        self.run_sim_s += sim_s
        self.busy_s += busy_s
        if now_s - self._last_sample_s >= _SAMPLE_EVERY_S:
            self._history.append((now_s, self.run_wall_s, self.run_sim_s, self.busy_s))
            self._last_sample_s = now_s

    def stats(self, now_s: float, *, running: bool, lag_s: float, window_s: float) -> RealtimeStats:
        """The factors over the last ``window_s`` seconds of wall time and since the start."""
        latest = (now_s, self.run_wall_s, self.run_sim_s, self.busy_s)
        start = latest
        for sample in reversed(self._history):
            start = sample
            if now_s - sample[0] >= window_s:
                break
        d_mono, d_wall = latest[0] - start[0], latest[1] - start[1]
        d_sim, d_busy = latest[2] - start[2], latest[3] - start[3]
        nan = math.nan
        return RealtimeStats(
            running=running,
            factor=d_sim / d_wall if d_wall > 0 else nan,
            overall_factor=self.run_sim_s / self.run_wall_s if self.run_wall_s > 0 else nan,
            window_s=d_mono,
            slips=self.slips,
            steps=self.steps,
            lag_s=lag_s,
            load=d_busy / d_mono if d_mono > 0 else nan,
        )
