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
    # 2,978 grid cells and no time limit: minutes of HiGHS without the signal
    cmd = PETRIPLAN + ["plan", str(ROOT / "examples" / "seed.yaml"), "--decomposition", "grid"]
    cmd += ["--cell-size", "0.25", "--out", str(out)]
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
