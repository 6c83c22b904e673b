"""Guards against hostile input and long commands (issue 10).

Output paths tried before the work, write errors reported (not raised as tracebacks), bounded and
interruptible simulations with progress, CRTP link failures as environment errors (exit 5), and
SIGINT / SIGTERM honoured by the long commands (exit 130 / 143, nothing half-written).  Commands
run through ``petriplan.cli.main`` in-process; signals are sent to ``petriplan`` run in a
subprocess (loopback only, every wait bounded).
"""

from __future__ import annotations

import contextlib
import os
import re
import resource
import signal
import socket
import stat
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from petriplan.cli import main

ROOT = Path(__file__).resolve().parent.parent
SEED = str(ROOT / "examples" / "seed.yaml")
SMALL3D = str(ROOT / "examples" / "small3d.yaml")
_SCRIPT = Path(sys.executable).with_name("petriplan")
PETRIPLAN = [str(_SCRIPT)] if _SCRIPT.exists() else [sys.executable, "-m", "petriplan"]

#: Hang guard for a signalled command: "within a second" plus the interpreter's own exit
#: (about half a second with numba loaded) and a margin for a loaded machine.
STOP_GUARD_S = 3.0


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


def _one_error_line(err: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err and "internal error" not in err
    return lines[0]


# -- subprocess helpers ---------------------------------------------------------------------
def _default_sigint() -> None:
    # a shell's background job inherits SIGINT ignored; Python then never raises
    # KeyboardInterrupt.  Give the child the default disposition, as a terminal would.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


class _Command:
    """``petriplan ARGV`` in a subprocess, its output in files (so nothing blocks on a pipe)."""

    def __init__(self, argv: list[str], folder: Path, env: dict | None = None) -> None:
        self.out_path = folder / "stdout.txt"
        self.err_path = folder / "stderr.txt"
        with open(self.out_path, "wb") as out, open(self.err_path, "wb") as err:
            self.proc = subprocess.Popen(
                [*PETRIPLAN, *argv],
                stdout=out,
                stderr=err,
                stdin=subprocess.DEVNULL,
                env=env,
                preexec_fn=_default_sigint,
            )

    @property
    def stdout(self) -> str:
        return self.out_path.read_text()

    @property
    def stderr(self) -> str:
        return self.err_path.read_text()

    def wait_for(self, predicate, timeout_s: float, what: str) -> None:
        end = time.monotonic() + timeout_s
        while time.monotonic() < end:
            if predicate():
                return
            if self.proc.poll() is not None:
                pytest.fail(f"ended (rc {self.proc.returncode}) before {what}:\n{self.stderr}")
            time.sleep(0.05)
        self.kill()
        pytest.fail(f"no {what} within {timeout_s:g} s:\n{self.stderr}")

    def signal_and_wait(self, sig: int, guard_s: float = STOP_GUARD_S) -> int:
        self.proc.send_signal(sig)
        try:
            return self.proc.wait(guard_s)
        except subprocess.TimeoutExpired:
            self.kill()
            pytest.fail(f"still running {guard_s:g} s after signal {sig}:\n{self.stderr}")

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(10)


@pytest.fixture
def command(tmp_path):
    started: list[_Command] = []

    def start(argv, env=None):
        folder = tmp_path / f"run{len(started)}"
        folder.mkdir()
        c = _Command(argv, folder, env)
        started.append(c)
        return c

    yield start
    for c in started:
        c.kill()


def _free_udp_ports(n: int) -> list[int]:
    """Ports nobody listens on (bound, read, closed again): sending there is refused."""
    socks = [socket.socket(socket.AF_INET, socket.SOCK_DGRAM) for _ in range(n)]
    try:
        for s in socks:
            s.bind(("127.0.0.1", 0))
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


@contextlib.contextmanager
def _silent_udp_sockets(n: int):
    """Bound sockets that never answer (a link nobody serves, but no 'refused' either)."""
    socks = [socket.socket(socket.AF_INET, socket.SOCK_DGRAM) for _ in range(n)]
    try:
        for s in socks:
            s.bind(("127.0.0.1", 0))
        yield socks
    finally:
        for s in socks:
            s.close()


# -- 1. output paths and atomic writes ------------------------------------------------------
@pytest.mark.parametrize("target", ["/proc/p.json", "/sys/p.json"])
def test_an_output_folder_that_takes_no_file_is_refused_before_the_work(target, capsys):
    if not Path(target).parent.is_dir():
        pytest.skip(f"no {Path(target).parent} here")
    code = main(["plan", SEED, "--out", target])
    err = capsys.readouterr().err
    assert code == 2
    line = _one_error_line(err)
    assert f"cannot write {target}" in line and "--out" in line


def test_drone_hover_checks_its_csv_path_before_simulating(capsys):
    code = main(["drone", "hover", "--duration", "1", "--out", "/proc/hover.csv"])
    captured = capsys.readouterr()
    assert code == 2
    assert "cannot write /proc/hover.csv" in _one_error_line(captured.err)
    assert "rise time" not in captured.out  # refused before the climb was flown


def test_a_fifo_is_not_replaced_by_an_atomic_rename(tmp_path, capsys):
    fifo = tmp_path / "hover.csv"
    os.mkfifo(fifo)
    code = main(["drone", "hover", "--duration", "1", "--out", str(fifo)])
    err = capsys.readouterr().err
    assert code == 2
    assert "not a regular file" in _one_error_line(err)
    assert stat.S_ISFIFO(fifo.stat().st_mode)
    assert _leftovers(tmp_path) == []


@contextlib.contextmanager
def _file_size_limit(n_bytes: int):
    """RLIMIT_FSIZE for this process: a real write error (EFBIG) beyond ``n_bytes``."""
    soft, hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    old_xfsz = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # EFBIG instead of a signal
    resource.setrlimit(resource.RLIMIT_FSIZE, (n_bytes, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, (soft, hard))
        signal.signal(signal.SIGXFSZ, old_xfsz)


def test_a_write_error_is_one_line_naming_the_file_and_leaves_no_temporary(tmp_path, capsys):
    out = tmp_path / "hover.csv"
    out.write_text("old\n")
    assert main(["drone", "hover", "--duration", "1"]) == 0  # compiled and cached first
    capsys.readouterr()
    with _file_size_limit(64 * 1024):  # the 60 s CSV is about 450 kB
        code = main(["drone", "hover", "--duration", "60", "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    line = _one_error_line(err)
    assert f"cannot write {out}" in line and "File too large" in line
    assert out.read_text() == "old\n"  # the old file is intact
    assert _leftovers(tmp_path) == []


def test_atomic_writers_raise_input_errors_for_os_errors(tmp_path):
    from petriplan.errors import InputError
    from petriplan.files.atomic import write_text, write_with

    target = tmp_path / "big.txt"
    with _file_size_limit(1024), pytest.raises(InputError, match="cannot write .*big.txt"):
        write_text(target, "x" * 10_000)
    with _file_size_limit(1024), pytest.raises(InputError, match="File too large"):
        write_with(target, lambda fh: fh.write("y" * 10_000))
    with pytest.raises(InputError, match="cannot write /proc/x.txt"):
        write_text("/proc/x.txt", "x")
    assert not target.exists() and _leftovers(tmp_path) == []


# -- 2. bounded, interruptible simulations with progress ------------------------------------
def test_hover_duration_beyond_the_bound_exits_2_at_once(tmp_path):
    # a subprocess with a timeout: before the bound, this command ran for days
    r = subprocess.run(
        [*PETRIPLAN, "drone", "hover", "--duration", "1e7"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert r.returncode == 2
    line = _one_error_line(r.stderr)
    assert "--duration" in line and "--max-duration" in line and "3600" in line


def test_max_duration_moves_the_bound(capsys):
    assert main(["drone", "hover", "--duration", "3", "--max-duration", "2"]) == 2
    assert "limit of 2 s" in _one_error_line(capsys.readouterr().err)
    assert main(["drone", "hover", "--duration", "3", "--max-duration", "4", "-q"]) == 0
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err == ""  # -q: no summary, no progress


def test_fly_bounds_the_simulated_hover(tmp_path):
    r = subprocess.run(
        [*PETRIPLAN, "fly", SMALL3D, "--settle", "1e7"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert r.returncode == 2
    assert "--settle" in _one_error_line(r.stderr)


def test_progress_lines_go_to_stderr_unless_quiet(capsys):
    from petriplan.cli.common import Printer

    loud = Printer().progress("simulated", after_s=0.0, every_s=0.0)
    loud(30.0, 120.0)
    quiet = Printer(quiet=True).progress("simulated", after_s=0.0, every_s=0.0)
    quiet(60.0, 120.0)
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("petriplan: simulated 30 of 120 s (25 %)")
    assert captured.err.count("\n") == 1


def test_climb_reports_its_simulated_seconds():
    from petriplan.drone.experiments import climb

    calls: list[tuple[float, float]] = []
    climb(1.0, 3.0, progress=lambda done, total: calls.append((done, total)))
    assert [round(d, 6) for d, _ in calls] == [1.0, 2.0, 3.0]
    assert {t for _, t in calls} == {3.0}


def test_a_long_advance_returns_to_python_for_signals():
    from petriplan.drone import Simulator

    sim = Simulator(1)
    sim.warm_up()
    n = 5_000_000  # 83 simulated minutes: minutes of computing in one compiled call before
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sim.advance(n)
            time.sleep(5)  # reached only if the signal came late: still raise inside the block
    finally:
        timer.cancel()
    assert 0 < sim.tick < n


@pytest.mark.parametrize(
    ("sig", "code", "word"),
    [
        (signal.SIGINT, 130, "interrupted"),
        (signal.SIGTERM, 143, "terminated"),
    ],
)
def test_long_hover_shows_progress_and_stops_on_a_signal(command, tmp_path, sig, code, word):
    out = tmp_path / "hover.csv"
    c = command(["drone", "hover", "--duration", "3000", "--out", str(out)])
    c.wait_for(lambda: "petriplan: simulated" in c.stderr, 120, "progress line")
    assert c.signal_and_wait(sig) == code
    err = c.stderr
    assert "Traceback" not in err and err.strip().splitlines()[-1] == f"petriplan: {word}"
    assert " of 3,000 s (" in err
    assert not out.exists() and _leftovers(tmp_path) == []


# -- 3. CRTP link errors are environment faults ---------------------------------------------
def test_mission_with_uris_nobody_serves_is_one_line_exit_5(capsys):
    ports = _free_udp_ports(3)
    argv = ["mission", SMALL3D]
    for p in ports:
        argv += ["--uri", f"udp://127.0.0.1:{p}"]
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 5
    line = _one_error_line(err)
    assert "Connection refused" in line and "udp://127.0.0.1:" in line


@pytest.mark.parametrize("uri", ["foo://x", "udp://127.0.0.1:99999", "udp://:19850", "19850"])
def test_mission_refuses_a_malformed_uri_before_planning(uri, capsys):
    code = main(
        [
            "mission",
            SMALL3D,
            "--uri",
            uri,
            "--uri",
            "udp://127.0.0.1:1",
            "--uri",
            "udp://127.0.0.1:2",
        ]
    )
    captured = capsys.readouterr()
    assert code == 2
    assert "--uri" in _one_error_line(captured.err)


def test_mission_on_a_port_in_use_is_exit_5(capsys):
    with _silent_udp_sockets(1) as (taken,):
        port = taken.getsockname()[1]
        code = main(["mission", SMALL3D, "--port", str(port)])
    err = capsys.readouterr().err
    assert code == 5
    assert f"cannot bind UDP 127.0.0.1:{port}" in _one_error_line(err)


def test_serve_on_a_port_in_use_is_exit_5(capsys):
    with _silent_udp_sockets(1) as (taken,):
        port = taken.getsockname()[1]
        code = main(["crazyflie", "serve", "--port", str(port), "--duration", "0.2"])
    err = capsys.readouterr().err
    assert code == 5
    line = _one_error_line(err)
    assert f"--port {port}" in line and "Address already in use" in line


@pytest.mark.slow
def test_mission_with_a_silent_link_times_out_with_exit_5(capsys):
    with _silent_udp_sockets(3) as socks:
        argv = ["mission", SMALL3D]
        for s in socks:
            argv += ["--uri", f"udp://127.0.0.1:{s.getsockname()[1]}"]
        code = main(argv)
    err = capsys.readouterr().err
    assert code == 5
    assert "no connection within" in _one_error_line(err)


# -- 4. servers and missions stop on SIGINT / SIGTERM ---------------------------------------
@pytest.mark.parametrize(("sig", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_serve_stops_on_a_signal_and_frees_its_ports(command, sig, code):
    c = command(["crazyflie", "serve", "--port", "0", "--drones", "2", "--quiet"])
    c.wait_for(lambda: "serving 2 simulated" in c.stdout, 60, "serving line")
    c.wait_for(lambda: "broadcast to every drone" in c.stdout, 60, "broadcast line")
    serving, broadcast = c.stdout.splitlines()[:2]
    ports = [int(p) for p in re.findall(r"udp://127\.0\.0\.1:(\d+)", serving)]
    assert len(ports) == 2
    ports += [int(p) for p in re.findall(r"udp://127\.0\.0\.1:(\d+)", broadcast)]
    assert len(ports) == 3
    assert c.signal_and_wait(sig) == code
    assert "Traceback" not in c.stderr and c.stdout.rstrip().endswith("stopping")
    for port in ports:  # closed: the port can be bound again
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.bind(("127.0.0.1", port))


def test_mission_stops_on_ctrl_c_while_connecting(command):
    with _silent_udp_sockets(3) as socks:
        argv = ["mission", SMALL3D]
        for s in socks:
            argv += ["--uri", f"udp://127.0.0.1:{s.getsockname()[1]}"]
            s.setblocking(False)
        c = command(argv)

        def knocked() -> bool:  # cflib sent its first packet: planning is over, connecting
            for s in socks:
                with contextlib.suppress(BlockingIOError):
                    if s.recv(64):
                        return True
            return False

        c.wait_for(knocked, 120, "connection attempt")
        # the connect timeout is 10 s: a run that waits for its connecting threads fails here
        assert c.signal_and_wait(signal.SIGINT) == 130
    assert "Traceback" not in c.stderr
    assert c.stderr.strip().splitlines()[-1] == "petriplan: interrupted"


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_mission_stops_in_flight_and_leaves_nothing(command, tmp_path, sig, code):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    out = tmp_path / "mission.json"
    env = dict(os.environ, TMPDIR=str(scratch))  # where the mission keeps cflib's TOC cache
    c = command(["mission", SMALL3D, "--out", str(out)], env=env)
    # the TOC cache is written once cflib has downloaded a drone's tables: it is flying next
    c.wait_for(lambda: any(scratch.glob("petriplan-toc-*/*")), 120, "TOC cache")
    time.sleep(1.0)
    assert c.signal_and_wait(sig) == code
    assert "Traceback" not in c.stderr
    assert not out.exists() and _leftovers(tmp_path) == []
    assert list(scratch.iterdir()) == []  # the TOC cache is removed


# -- 5. fly: a bounded flight, with progress, that stops on a signal -------------------------
LAB3D = str(ROOT / "examples" / "lab3d.yaml")


def test_fly_at_a_crawl_exits_2_before_allocating(tmp_path):
    # 1e-9 m/s: about 1e10 s of flight, a (drones x 1e12 x 3) array before the bound
    r = subprocess.run(
        [*PETRIPLAN, "fly", LAB3D, "--speed", "1e-9"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert r.returncode == 2, r.stderr
    line = _one_error_line(r.stderr)
    assert "of simulated time; the limit is 3600 s" in line and "--max-duration" in line
    assert r.stdout == ""


def test_fly_max_duration_moves_the_bound(capsys):
    # small3d flies 30.5 s + 3 s of settling
    assert main(["fly", SMALL3D, "--max-duration", "5", "-q"]) == 2
    line = _one_error_line(capsys.readouterr().err)
    assert "the flight lasts 34 s of simulated time; the limit is 5 s" in line
    assert "--max-duration" in line
    assert main(["fly", SMALL3D, "-q"]) == 0
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err == ""


def test_fly_settle_beyond_a_lowered_bound_is_refused_before_planning(capsys):
    assert main(["fly", SMALL3D, "--settle", "10", "--max-duration", "5"]) == 2
    line = _one_error_line(capsys.readouterr().err)
    assert "--settle" in line and "5 s simulation bound" in line and "--max-duration" in line


def test_flight_options_bound_is_a_positive_number():
    from petriplan.errors import InputError
    from petriplan.pipeline.flight import FlightOptions

    for bad in (0.0, -1.0, float("inf"), float("nan")):
        with pytest.raises(InputError, match="max_duration_s"):
            FlightOptions(max_duration_s=bad)
    assert FlightOptions(progress=print) == FlightOptions()  # the callback is not compared


def test_fly_mission_reports_every_simulated_second():
    from petriplan.pipeline.flight import FlightOptions, FlightResult, fly_mission
    from petriplan.scenario import load_scenario

    calls: list[tuple[float, float]] = []
    options = FlightOptions(settle_s=1.0, progress=lambda d, t: calls.append((d, t)))
    result = fly_mission(load_scenario(SMALL3D), options=options)
    assert isinstance(result, FlightResult)
    total = result.stats.duration + 1.0
    assert {t for _, t in calls} == {total}
    done = [d for d, _ in calls]
    assert done[0] == 0.0 and done[-1] == total
    steps = [round(b - a, 9) for a, b in zip(done, done[1:-1], strict=False)]
    assert set(steps) == {1.0}  # a call every simulated second, then the end
    assert len(calls) == int(total) + 2


@pytest.mark.slow
@pytest.mark.parametrize(
    ("sig", "code", "word"),
    [(signal.SIGINT, 130, "interrupted"), (signal.SIGTERM, 143, "terminated")],
)
def test_long_fly_shows_progress_and_stops_on_a_signal(command, tmp_path, sig, code, word):
    out = tmp_path / "flight.json"
    c = command(["fly", SMALL3D, "--settle", "3000", "--out", str(out)])
    c.wait_for(lambda: "petriplan: simulated" in c.stderr, 120, "progress line")
    assert c.signal_and_wait(sig) == code
    err = c.stderr
    assert "Traceback" not in err and err.strip().splitlines()[-1] == f"petriplan: {word}"
    assert re.search(r"petriplan: simulated [\d,]+ of 3,03\d s \(\d+ %\), \d+ s elapsed", err)
    assert not out.exists() and _leftovers(tmp_path) == []


@pytest.mark.slow
def test_quiet_fly_prints_no_progress(tmp_path):
    # about 230 s of simulated flight: several seconds of simulating, progress due without -q
    r = subprocess.run(
        [*PETRIPLAN, "fly", SMALL3D, "--settle", "200", "-q"],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout == "" and r.stderr == ""
