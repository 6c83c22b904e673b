"""Ctrl-C and SIGTERM during a HiGHS solve stop ``petriplan plan`` at once (issue 10).

HiGHS runs in its own thread (:func:`petriplan.solve.highs.run_interruptible`); the main thread
waits in short slices, so the signal's KeyboardInterrupt cancels the solve through HiGHS's
interrupt callback.  The test waits until the command reports that a MILP solve is under way
(the progress line on stderr), then signals it.  The bounds are hang guards, not timings."""

from __future__ import annotations

import os
import selectors
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PETRIPLAN = [sys.executable, "-m", "petriplan"]


def _start_long_solve(out: Path) -> subprocess.Popen:
    # 8,593 grid cells and no time limit: the horizon-free relaxation's LP alone reports
    # progress (it runs longer than 2 s), then minutes of HiGHS.  With 0.25 (2,978 cells) the
    # relaxation sometimes finished within its 3 s budget with a plan, and no solve was left to
    # stop.
    cmd = PETRIPLAN + ["plan", str(ROOT / "examples" / "seed.yaml"), "--decomposition", "grid"]
    cmd += ["--cell-size", "0.15", "--out", str(out)]
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=ROOT
    )


def _wait_for_progress(proc: subprocess.Popen, bound_s: float = 240.0) -> str:
    """stderr up to the first progress line of a solve (fails after ``bound_s``)."""
    sel = selectors.DefaultSelector()
    sel.register(proc.stderr, selectors.EVENT_READ)
    seen = ""
    stop = time.monotonic() + bound_s
    while time.monotonic() < stop:
        if sel.select(timeout=1.0):
            line = proc.stderr.readline()
            if not line:
                break
            seen += line
            if line.startswith("solving"):
                return seen
    proc.kill()
    pytest.fail(f"no progress line from the solve: {seen!r}")


@pytest.mark.slow
@pytest.mark.parametrize(
    ("sig", "code", "word"),
    [(signal.SIGINT, 130, "interrupted"), (signal.SIGTERM, 143, "terminated")],
)
def test_signal_stops_a_highs_solve(tmp_path, sig, code, word):
    out = tmp_path / "plan.json"
    proc = _start_long_solve(out)
    _wait_for_progress(proc)
    proc.send_signal(sig)
    try:
        _, err = proc.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail("the solve did not stop within 10 s of the signal")
    assert proc.returncode == code, err
    assert f"petriplan: {word}" in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []  # no plan, no temporary file


class _Alarm(Exception):
    pass


def test_any_exception_while_waiting_cancels_the_solve():
    """Not only Ctrl-C: whatever is raised in the main thread while HiGHS solves (here a signal
    handler's exception, as a test runner's timeout raises) cancels the solve, so HiGHS is not
    left solving in the background."""
    import numpy as np

    from petriplan.solve.highs import new_highs, run_interruptible

    # a market-split instance (Cornuejols & Dawande): 4 equalities over 30 binaries, hours of
    # branch and bound
    rng = np.random.default_rng(3)
    a = rng.integers(0, 100, size=(4, 30))
    b = a.sum(axis=1) // 2
    h = new_highs()
    for _ in range(30):
        h.addVar(0.0, 1.0)
    h.changeColsIntegrality(30, np.arange(30, dtype=np.int32), np.ones(30, dtype=np.uint8))
    for i in range(4):
        idx = np.arange(30, dtype=np.int32)
        h.addRow(float(b[i]), float(b[i]), 30, idx, a[i].astype(float))
    h.changeColsCost(30, np.arange(30, dtype=np.int32), np.zeros(30))

    def alarm(signum, frame):
        raise _Alarm

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, 0.5)
    try:
        with pytest.raises(_Alarm):
            run_interruptible(h)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    # the cancelled solve has stopped (a running one would not finish for a long time)
    assert h.wait(5.0)[0]
    assert str(h.getModelStatus()).endswith("kInterrupt")
