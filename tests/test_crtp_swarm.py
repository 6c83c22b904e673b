"""A swarm through the real cflib: ten drones, ten cflib ``Swarm`` links in another process,
each streaming two log blocks at 100 Hz; every block's packets arrive, in order, none lost.

The clients run in a child process (as a user's script would, with its own interpreter lock);
they stop once every block covers 2 s of *simulated* time (the log timestamps), bounded by a
generous wall-clock limit that only guards against a hang. Nothing is timed.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

from petriplan.crtp import CrazyflieServer, ServerConfig  # noqa: E402

pytestmark = [pytest.mark.timeout(180), pytest.mark.slow]

N_DRONES = 10
SPAN_MS = 2000

_CLIENT = """
import json, sys, threading, time
import cflib.crtp
from cflib.crazyflie.log import LogConfig
from cflib.crazyflie.swarm import CachedCfFactory, Swarm

uris, span_ms, cache = json.loads(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
cflib.crtp.init_drivers()
BLOCKS = {
    "pos": ["stateEstimate.x", "stateEstimate.y", "stateEstimate.z",
            "stateEstimate.vx", "stateEstimate.vy", "stateEstimate.vz"],
    "att": ["stabilizer.roll", "stabilizer.pitch", "stabilizer.yaw",
            "stabilizer.thrust", "pm.vbat", "motor.m1"],
}
stamps = {}
lock = threading.Lock()

def start(scf):
    for name, variables in BLOCKS.items():
        lc = LogConfig(name=name, period_in_ms=10)
        for v in variables:
            lc.add_variable(v)
        scf.cf.log.add_config(lc)
        key = scf.cf.link_uri + " " + name
        stamps[key] = []
        def cb(ts, data, conf, key=key):
            with lock:
                stamps[key].append(ts)
        lc.data_received_cb.add_callback(cb)
        lc.start()

with Swarm(uris, factory=CachedCfFactory(rw_cache=cache)) as swarm:
    swarm.parallel_safe(start)
    deadline = time.monotonic() + 120.0  # a hang guard only
    while time.monotonic() < deadline:
        with lock:
            if len(stamps) == 2 * len(uris) and all(
                    s and s[-1] - s[0] >= span_ms for s in stamps.values()):
                break
        time.sleep(0.05)
    with lock:
        result = {k: list(v) for k, v in stamps.items()}
print(json.dumps(result))
"""


def test_ten_cflib_links_stream_two_blocks_each_without_loss(tmp_path):
    with CrazyflieServer(ServerConfig(n_drones=N_DRONES, base_port=0)) as srv:
        out = subprocess.run(
            [sys.executable, "-c", _CLIENT, json.dumps(srv.uris), str(SPAN_MS), str(tmp_path)],
            capture_output=True,
            text=True,
            timeout=170,
        )
        stats = srv.link_stats()
    assert out.returncode == 0, out.stderr[-3000:]
    stamps: dict[str, list[int]] = json.loads(out.stdout.strip().splitlines()[-1])
    assert len(stamps) == 2 * N_DRONES
    for key, ts in stamps.items():
        assert ts[-1] - ts[0] >= SPAN_MS, f"{key}: {ts[-1] - ts[0]} ms of data"
        steps = {b - a for a, b in zip(ts, ts[1:], strict=False)}
        assert steps == {10}, f"{key}: timestamp steps {sorted(steps)[:5]} (lost or reordered)"
    assert all(s.dropped == 0 and s.send_errors == 0 for s in stats)
