"""Benchmark of the simulated Crazyflies through the real cflib on loopback.

Measures:

* connect time: ``open_link`` + ``wait_for_params`` (both TOCs and every parameter value),
  uncached (empty ``rw_cache``) and cached (second connect, TOCs from the cache), for 1 drone
  and for 10 drones connected in parallel (one thread per drone, as cflib's ``Swarm`` does);
* log throughput: samples per second received by cflib with 1, 4 and 16 log blocks of 6
  floats at 10 ms;
* round-trip latency of a parameter read: raw UDP request/reply (no cflib), and through
  cflib (``request_param_update`` to the update callback);
* swarms in real time (section ``crtp-swarm``): a server process with N drones and a cflib
  ``Swarm`` client process, every drone streaming two log blocks of six variables at 100 Hz:
  the server's real-time factor while they stream, log packets per block and second, lost
  or reordered packets (timestamp gaps), CPU of both processes, a parameter write round trip
  on drone 0 while the others stream, and the parallel connect time of 10 and 50 drones
  (cold and warm TOC cache); for this checkout and, side by side, an older one
  (``--baseline-root``, a ``git worktree`` of the commit before the swarm work).

Usage::

    git worktree add /tmp/link-base 81b8ec2      # the baseline, once
    git worktree add /tmp/link-head HEAD         # optional: the committed state only
    python bench/crtp.py [--repeat 3] [--no-write] [--swarm-only | --no-swarm]
                         [--sizes 10,20,30,40,50] [--seconds 5] [--root DIR]
                         [--baseline-root DIR]

Prints tables and replaces the sections ``crtp`` and ``crtp-swarm`` of ``bench/RESULTS.md``
(through ``bench/_results.py``).
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import statistics
import struct
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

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


# -- swarms in real time (server and cflib clients in separate processes) --------------------
#: The server process: ``python -c SERVER_CODE ROOT SPEC`` serves the petriplan found at ROOT
#: (this checkout or an older one, side by side) and runs the client process against it.
SERVER_CODE = r"""
import json, queue, subprocess, sys, threading, time
root, spec = sys.argv[1], json.loads(sys.argv[2])
sys.path.insert(0, root)
from petriplan.crtp import CrazyflieServer, ServerConfig
k = spec.get("clients", 1) if spec["mode"] == "stream" else 1
with CrazyflieServer(ServerConfig(n_drones=spec["n"], base_port=0)) as srv:
    assert srv.simulator.__module__.startswith("petriplan"), "wrong package"
    events, procs = queue.Queue(), []
    for j in range(k):  # client j gets drones j, j + k, ...; client 0 also times parameters
        part, own = srv.uris[j::k], dict(spec, first=j == 0)
        proc = subprocess.Popen(
            [sys.executable, "-c", spec["client_code"], json.dumps(part), json.dumps(own)],
            stdout=subprocess.PIPE, text=True,
        )
        procs.append(proc)
        def pump(proc=proc):
            for line in proc.stdout:
                now = (time.monotonic(), srv.time_s, srv.slips, time.process_time())
                events.put((line.strip(), now))
            events.put((None, None))
        threading.Thread(target=pump, daemon=True).start()
    marks, results, ended = {"streaming": [], "done": []}, [], 0
    while ended < k:
        line, now = events.get(timeout=240)
        if line is None:
            ended += 1
        elif line in marks:
            marks[line].append(now)
        elif line.startswith("{"):
            results.append(json.loads(line))
    for proc in procs:
        proc.wait(120)
results.sort(key=lambda r: r.get("rtt_ms") is None)  # client 0's (the round trips) first
result = dict(results[0]) if results else {}
if len(results) > 1:  # every client's blocks together; CPU summed over the client processes
    blocks = sum(r["blocks"] for r in results)
    result.update(
        blocks=blocks,
        gaps=sum(r["gaps"] for r in results),
        per_block_hz=sum(r["per_block_hz"] * r["blocks"] for r in results) / max(1, blocks),
        client_cpu=sum(r["client_cpu"] for r in results),
    )
if len(marks["streaming"]) == k and len(marks["done"]) == k:  # while every client streams
    (w0, s0, k0, c0), (w1, s1, k1, c1) = max(marks["streaming"]), min(marks["done"])
    result.update(factor=(s1 - s0) / (w1 - w0), slips=k1 - k0, server_cpu=(c1 - c0) / (w1 - w0))
result["params"] = len(srv.vehicle(0).param_specs)
result["clients"] = k
print(json.dumps(result))
"""

#: The cflib client process: a ``Swarm`` of every URI (mode "stream": two log blocks of six
#: variables at 100 Hz on every drone, then parameter round trips on drone 0 while they
#: stream; mode "connect": parallel connect with a cold, then a warm TOC cache).
CLIENT_CODE = r"""
import json, statistics, sys, tempfile, threading, time
import cflib.crtp
from cflib.crazyflie.log import LogConfig
from cflib.crazyflie.swarm import CachedCfFactory, Swarm
uris, spec = json.loads(sys.argv[1]), json.loads(sys.argv[2])
cflib.crtp.init_drivers()
BLOCKS = [["stateEstimate.x", "stateEstimate.y", "stateEstimate.z",
           "stateEstimate.vx", "stateEstimate.vy", "stateEstimate.vz"],
          ["stabilizer.roll", "stabilizer.pitch", "stabilizer.yaw",
           "stabilizer.thrust", "pm.vbat", "controller.cmd_thrust"]]
cache = tempfile.mkdtemp()

def connect():
    t0 = time.perf_counter()
    swarm = Swarm(uris, factory=CachedCfFactory(rw_cache=cache))
    swarm.open_links()
    swarm.parallel_safe(lambda scf: scf.wait_for_params())
    return swarm, time.perf_counter() - t0

if spec["mode"] == "connect":
    swarm, cold = connect(); swarm.close_links()
    swarm, warm = connect(); swarm.close_links()
    print(json.dumps({"cold_s": cold, "warm_s": warm}))
    sys.exit()
stamps, lock, scfs = {}, threading.Lock(), {}
def start(scf):
    scfs[scf.cf.link_uri] = scf
    for b, names in enumerate(BLOCKS):
        lc = LogConfig(name=f"b{b}", period_in_ms=10)
        for name in names:
            lc.add_variable(name)
        scf.cf.log.add_config(lc)
        key = f"{scf.cf.link_uri} {b}"
        stamps[key] = []
        def cb(ts, data, conf, key=key):
            with lock:
                stamps[key].append(ts)
        lc.data_received_cb.add_callback(cb)
        lc.start()
swarm, _ = connect()
swarm.parallel_safe(start)
time.sleep(1.0)  # let every block start
with lock:
    n0 = {k: len(v) for k, v in stamps.items()}
t0, cpu0 = time.perf_counter(), time.process_time()
print("streaming", flush=True)
time.sleep(spec["seconds"])
with lock:
    n1 = {k: len(v) for k, v in stamps.items()}
t1, cpu = time.perf_counter(), time.process_time() - cpu0
print("done", flush=True)
if not spec.get("first", True):
    spec["round_trips"] = 0
cf = scfs[uris[0]].cf
got = threading.Event()
cf.param.add_update_callback(group="pid_attitude", name="roll_kp", cb=lambda n, v: got.set())
rtts = []
for k in range(spec["round_trips"]):
    got.clear()
    ts = time.perf_counter()
    cf.param.set_value("pid_attitude.roll_kp", 6.0 + (k % 2))
    if got.wait(2.0):
        rtts.append((time.perf_counter() - ts) * 1000.0)
swarm.close_links()
gaps = sum(1 for v in stamps.values() for a, b in zip(v, v[1:]) if b - a != 10)
rate = sum(n1[k] - n0[k] for k in stamps) / (t1 - t0) / max(1, len(stamps))
print(json.dumps({"per_block_hz": rate, "gaps": gaps, "blocks": len(stamps),
                  "rtt_ms": statistics.median(rtts) if rtts else None,
                  "rtt_p90_ms": sorted(rtts)[int(0.9 * len(rtts))] if rtts else None,
                  "client_cpu": cpu / (t1 - t0 + 1e-9)}))
"""


def run_swarm(root: str, spec: dict, timeout_s: float = 300.0) -> dict:
    """One measurement in a fresh server process (petriplan from ``root``) and client process."""
    spec = dict(spec, client_code=CLIENT_CODE)
    try:
        out = subprocess.run(
            [sys.executable, "-c", SERVER_CODE, root, json.dumps(spec)],
            capture_output=True,
            text=True,
            timeout=timeout_s,
            cwd=root,
        )
    except subprocess.TimeoutExpired:
        return {"error": "timeout"}
    lines = [ln for ln in out.stdout.splitlines() if ln.startswith("{")]
    if out.returncode != 0 or not lines:
        return {"error": (out.stderr.strip().splitlines() or ["?"])[-1][:120]}
    return json.loads(lines[-1])


def holds_realtime(r: dict) -> bool:
    """Real time within 2 % and every log packet delivered at 100 Hz (98 % of it or more)."""
    return (
        "factor" in r
        and abs(r["factor"] - 1.0) <= 0.02
        and r["gaps"] == 0
        and r["per_block_hz"] >= 98.0
    )


def _fmt(r: dict, key: str, pattern: str) -> str:
    v = r.get(key)
    return "-" if v is None else pattern.format(v)


def bench_swarm(
    roots: dict[str, str], sizes: list[int], seconds: float, clients: int = 1
) -> tuple[str, dict]:
    """Real-time factor, log delivery and CPU per swarm size, and the connect times, for each
    server version; returns the markdown body and the raw results."""
    results: dict = {}
    # size by size, every version in turn: the versions of one size see the same machine load
    for n in sizes:
        for label, root in roots.items():
            spec = {"mode": "stream", "n": n, "seconds": seconds, "round_trips": 50}
            r = run_swarm(root, dict(spec, clients=clients))
            results[(label, "stream", n)] = r
            print(f"{label} {n} drones: {r}", file=sys.stderr)
    for n in (10, 50):
        for label, root in roots.items():
            r = run_swarm(root, {"mode": "connect", "n": n})
            results[(label, "connect", n)] = r
            print(f"{label} connect {n}: {r}", file=sys.stderr)
    labels = list(roots)
    rows = []
    for n in sizes:
        for label in labels:
            r = results[(label, "stream", n)]
            if "error" in r:
                rows.append([str(n), label, r["error"], "-", "-", "-", "-"])
                continue
            need = r["server_cpu"] / r["factor"] if r["factor"] > 0 else float("nan")
            rows.append(
                [
                    str(n),
                    label,
                    f"x{r['factor']:.3f}" + (" (holds)" if holds_realtime(r) else ""),
                    f"{need:.2f}",
                    f"{r['client_cpu']:.2f}",
                    f"{r['per_block_hz']:.1f} Hz, {r['gaps']} gaps",
                    _fmt(r, "rtt_ms", "{:.2f}") + " / " + _fmt(r, "rtt_p90_ms", "{:.2f}"),
                ]
            )
    headers = [
        "drones",
        "server",
        "real-time factor",
        "server CPU per simulated s [core-s]",
        "cflib CPU [cores]",
        "log per block",
        "param round trip median / p90 [ms]",
    ]
    largest = {
        label: max(
            (n for n in sizes if holds_realtime(results[(label, "stream", n)])), default=None
        )
        for label in labels
    }
    conn_rows = []
    for n in (10, 50):
        row = [f"{n} drones"]
        for label in labels:
            r = results[(label, "connect", n)]
            row.append(
                r.get("error")
                or f"{r['cold_s']:.2f} s cold / {r['warm_s']:.2f} s warm TOC cache "
                f"({r['params']} parameters)"
            )
        conn_rows.append(row)
    body = [
        table(headers, rows),
        "",
        "Largest swarm that held real time (factor 1.00 +- 0.02, every log packet at 100 Hz): "
        + ", ".join(f"{label} **{largest[label] or 'none'}**" for label in labels)
        + ".",
        "",
        table(
            ["parallel connect (cflib `Swarm.open_links` + `wait_for_params`)", *labels], conn_rows
        ),
    ]
    return "\n".join(body), results


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3, help="connect repetitions (median)")
    ap.add_argument("--no-write", action="store_true", help=f"do not update {RESULTS.name}")
    ap.add_argument("--swarm-only", action="store_true", help="only the crtp-swarm section")
    ap.add_argument("--no-swarm", action="store_true", help="no crtp-swarm section")
    ap.add_argument("--sizes", default="10,20,30,40,50", help="swarm sizes (10,20,30,40,50)")
    ap.add_argument("--seconds", type=float, default=5.0, help="streaming seconds per size (5)")
    ap.add_argument(
        "--clients",
        type=int,
        default=1,
        help="cflib client processes sharing the swarm (1; cflib's Swarm is one GIL-bound "
        "process: past ~40 drones it needs more than one core)",
    )
    ap.add_argument(
        "--root",
        default=None,
        help="checkout of the server to measure (default: this script's; a worktree of HEAD "
        "keeps others' uncommitted edits out of the run)",
    )
    ap.add_argument(
        "--baseline-root",
        default="/tmp/link-base",
        help="checkout of the server to compare with (/tmp/link-base; skipped if absent)",
    )
    ap.add_argument(
        "--also",
        action="append",
        default=[],
        metavar="LABEL=DIR",
        help="another checkout to measure side by side (repeat)",
    )
    args = ap.parse_args(argv)
    if not args.no_swarm:
        main_swarm(args)
    if args.swarm_only:
        return 0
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


def main_swarm(args) -> None:
    """The ``crtp-swarm`` section."""
    from importlib.metadata import version

    here = args.root or str(Path(__file__).resolve().parent.parent)
    rev_here = subprocess.run(
        ["git", "-C", here, "log", "-1", "--format=%h"], capture_output=True, text=True
    ).stdout.strip()
    roots = {f"this work {rev_here}" if args.root else "this checkout": here}
    base = args.baseline_root
    if base and Path(base, "petriplan").is_dir():
        rev = subprocess.run(
            ["git", "-C", base, "log", "-1", "--format=%h"], capture_output=True, text=True
        ).stdout.strip()
        roots = {f"baseline {rev or base}": base, **roots}
    for item in args.also:
        label, _, path = item.partition("=")
        roots = {
            **{k: v for k, v in roots.items() if k.startswith("baseline")},
            label: path,
            **{k: v for k, v in roots.items() if not k.startswith("baseline")},
        }
    sizes = [int(v) for v in args.sizes.split(",")]
    load = os.getloadavg()[0]
    table_md, _ = bench_swarm(roots, sizes, args.seconds, args.clients)
    body = "\n".join(
        [
            "## Swarms in real time over CRTP/UDP (`python bench/crtp.py --swarm-only`)",
            "",
            f"{machine()}, cflib {version('cflib')}; load average {load:.1f} at the start (the "
            "machine is shared). Each size: a fresh server process (`CrazyflieServer`, paced, "
            f"real time) and {args.clients} cflib `Swarm` client process(es) on loopback "
            "(the drones dealt out among them); every drone streams "
            "two log blocks of six variables at 100 Hz for "
            f"{args.seconds:g} s. Real-time factor = simulated / wall seconds while they stream; "
            "log per block = packets received per block and second, gaps = timestamp steps other "
            "than 10 ms (lost or reordered packets); CPU in cores of each process; the "
            "parameter round trip is cflib's `param.set_value` to its update callback on drone 0 "
            "while the others stream. *Server CPU per simulated s* = the server process's CPU "
            "seconds per simulated second: the cost of the swarm whatever the machine's load "
            "(the factor depends on the load); one server thread can keep real time only while "
            "it is below 1.0, and only if it gets that core.",
            "",
            table_md,
        ]
    )
    print(body)
    if not args.no_write:
        update_section(
            "crtp-swarm" if args.clients == 1 else f"crtp-swarm-{args.clients}clients", body
        )


if __name__ == "__main__":
    sys.exit(main())
