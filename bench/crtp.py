"""Benchmark of the simulated Crazyflies through the real cflib on loopback.

Measures:

* connect time: ``open_link`` + ``wait_for_params`` (both TOCs and every parameter value),
  uncached (empty ``rw_cache``) and cached (second connect, TOCs from the cache), for 1 drone
  and for 10 drones connected in parallel (one thread per drone, as cflib's ``Swarm`` does);
* log throughput: samples per second received by cflib with 1, 4 and 16 log blocks of 6
  floats at 10 ms;
* round-trip latency of a parameter read: raw UDP request/reply (no cflib), and through
  cflib (``request_param_update`` to the update callback).

Usage::

    python bench/crtp.py [--repeat 3] [--no-write]

Prints a table and replaces the section between ``<!-- BEGIN crtp -->`` and
``<!-- END crtp -->`` of ``bench/RESULTS.md`` (through ``bench/_results.py``).
"""

from __future__ import annotations

import argparse
import socket
import statistics
import struct
import sys
import tempfile
import threading
import time

from _results import RESULTS, machine, table, update_section

from petriplan.crtp import CrazyflieServer, ServerConfig
from petriplan.crtp.client import sync_crazyflie


def _connect_all(uris: list[str], cache_dir: str | None) -> tuple[float, list]:
    """Open every link in parallel; wall seconds until all have their parameter values."""
    scfs = [
        sync_crazyflie(u, cache_dir=cache_dir, connect_timeout_s=30.0, params_timeout_s=30.0)
        for u in uris
    ]
    errors: list[BaseException] = []

    def one(scf):
        try:
            scf.open_link()
            scf.wait_for_params()
        except BaseException as exc:  # reported below
            errors.append(exc)

    threads = [threading.Thread(target=one, args=(s,)) for s in scfs]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join(60.0)
    elapsed = time.perf_counter() - t0
    if errors or any(t.is_alive() for t in threads):
        raise RuntimeError(f"connect failed: {errors[:1]}")
    return elapsed, scfs


def _close_all(scfs) -> None:
    threads = [threading.Thread(target=s.close_link) for s in scfs]
    for t in threads:
        t.start()
    for t in threads:
        t.join(15.0)


def bench_connect(n: int, repeat: int) -> tuple[float, float]:
    """Median uncached and cached connect seconds for ``n`` drones."""
    uncached, cached = [], []
    for _ in range(repeat):
        with (
            CrazyflieServer(ServerConfig(n_drones=n, base_port=0)) as srv,
            tempfile.TemporaryDirectory() as cache,
        ):
            t, scfs = _connect_all(srv.uris, cache)
            uncached.append(t)
            _close_all(scfs)
            t, scfs = _connect_all(srv.uris, cache)
            cached.append(t)
            _close_all(scfs)
    return statistics.median(uncached), statistics.median(cached)


def bench_log(n_blocks: int, seconds: float = 2.0) -> float:
    """Log samples per second received by cflib with ``n_blocks`` blocks at 10 ms."""
    from cflib.crazyflie.log import LogConfig

    names = [
        "stateEstimate.x",
        "stateEstimate.y",
        "stateEstimate.z",
        "stateEstimate.vx",
        "stateEstimate.vy",
        "stateEstimate.vz",
    ]
    with CrazyflieServer(ServerConfig(base_port=0)) as srv:
        (_, scfs) = _connect_all(srv.uris, None)
        cf = scfs[0].cf
        count = [0]
        lock = threading.Lock()

        def cb(_ts, _data, _block):
            with lock:
                count[0] += 1

        configs = []
        for b in range(n_blocks):
            lc = LogConfig(name=f"b{b}", period_in_ms=10)
            for name in names:
                lc.add_variable(name, "float")
            cf.log.add_config(lc)
            lc.data_received_cb.add_callback(cb)
            lc.start()
            configs.append(lc)
        time.sleep(0.5)
        with lock:
            c0 = count[0]
        t0 = time.perf_counter()
        time.sleep(seconds)
        with lock:
            c1 = count[0]
        rate = (c1 - c0) / (time.perf_counter() - t0)
        for lc in configs:
            lc.stop()
        _close_all(scfs)
    return rate


def bench_param_rtt(n_raw: int = 2000, n_cflib: int = 200) -> tuple[float, float, float]:
    """Median and 99th-percentile raw round trip [ms], and the cflib median [ms]."""
    with CrazyflieServer(ServerConfig(base_port=0)) as srv:
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sock.connect(("127.0.0.1", srv.ports[0]))
        sock.settimeout(1.0)
        request = struct.pack("<BH", 0x2D, 0)  # port 2, channel 1 (read), id 0
        times = []
        for _ in range(n_raw):
            t0 = time.perf_counter()
            sock.send(request)
            sock.recv(64)
            times.append((time.perf_counter() - t0) * 1000.0)
        sock.close()
        times.sort()
        raw_med, raw_p99 = statistics.median(times), times[int(0.99 * len(times)) - 1]

        (_, scfs) = _connect_all(srv.uris, None)
        param = scfs[0].cf.param
        done = threading.Event()
        param.add_update_callback(
            group="pid_attitude", name="roll_kp", cb=lambda _n, _v: done.set()
        )
        cf_times = []
        for _ in range(n_cflib):
            done.clear()
            t0 = time.perf_counter()
            param.request_param_update("pid_attitude.roll_kp")
            if not done.wait(2.0):
                raise RuntimeError("no parameter reply")
            cf_times.append((time.perf_counter() - t0) * 1000.0)
        _close_all(scfs)
    return raw_med, raw_p99, statistics.median(cf_times)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3, help="connect repetitions (median)")
    ap.add_argument("--no-write", action="store_true", help=f"do not update {RESULTS.name}")
    args = ap.parse_args(argv)
    import logging
    from importlib.metadata import version

    import cflib.crtp

    logging.getLogger("cflib.crazyflie.toccache").setLevel(logging.ERROR)  # no-cache runs
    cflib.crtp.init_drivers()
    rows = []
    for n in (1, 10):
        unc, cac = bench_connect(n, args.repeat)
        what = "1 drone" if n == 1 else f"{n} drones in parallel"
        rows.append([f"connect {what}, uncached", f"{unc:.3f} s"])
        rows.append([f"connect {what}, cached TOCs", f"{cac:.3f} s"])
        print(f"connect {n}: uncached {unc:.3f} s, cached {cac:.3f} s", file=sys.stderr)
    for blocks in (1, 4, 16):
        rate = bench_log(blocks)
        rows.append(
            [
                f"log throughput, {blocks} block(s) x 6 floats at 10 ms",
                f"{rate:,.0f} samples/s ({rate / blocks:.0f} per block)",
            ]
        )
        print(f"log {blocks}: {rate:.0f}/s", file=sys.stderr)
    with CrazyflieServer(ServerConfig(base_port=0, realtime=False)) as probe:
        n_params = len(probe.vehicle(0).param_specs)
        n_logs = len(probe.vehicle(0).log_entries)
    med, p99, cf_med = bench_param_rtt()
    rows.append(["param read round trip, raw UDP (median / p99)", f"{med:.3f} / {p99:.3f} ms"])
    rows.append(["param read round trip, cflib request to callback (median)", f"{cf_med:.2f} ms"])
    body = "\n".join(
        [
            "## Simulated Crazyflies over CRTP/UDP (`python bench/crtp.py`)",
            "",
            f"{machine()}, cflib {version('cflib')}; loopback, server and cflib clients in one "
            f"process; connect times are medians of {args.repeat} runs.",
            "A connect is `open_link` + `wait_for_params`: log TOC, parameter TOC "
            f"({n_params} parameters, {n_logs} log variables) and every parameter value.",
            "",
            table(["measurement", "result"], rows),
            "",
            "For comparison, a real Crazyflie over the radio takes seconds per drone to fetch its "
            "TOCs (about 5 s per drone reported in crazyflie-lib-python #466; crazyswarm2 #560: "
            "150 s for a swarm, 52 s with the TOC cache, parameter values are never cached).",
        ]
    )
    print(body)
    if not args.no_write:
        update_section("crtp", body)
    return 0


if __name__ == "__main__":
    sys.exit(main())
