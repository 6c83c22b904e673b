"""A real ``petriplan studio`` server for the studio's tests: the command line's own process on
a free loopback port, its URL read from the first line it prints, stopped with Ctrl-C."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
#: Debian's chromium (installed by .ci/run / make test when missing)
CHROMIUM = os.environ.get("PETRIPLAN_CHROMIUM", "/usr/bin/chromium")


class StudioServer:
    """``petriplan studio --no-browser --port 0 --folder FOLDER [SCENARIO]`` while in a
    ``with`` block; ``url`` is its address, ``first_line`` what it printed first."""

    def __init__(self, folder: Path, scenario: str | None = None, *extra: str) -> None:
        self.folder = Path(folder)
        args = ["studio", "--no-browser", "--port", "0", "--folder", str(self.folder), *extra]
        if scenario is not None:
            args.append(str(self.folder / scenario))
        self.args = args
        self.process: subprocess.Popen[str] | None = None
        self.url = ""
        self.first_line = ""
        self.returncode: int | None = None
        self.stderr = ""

    def __enter__(self) -> StudioServer:
        self.process = subprocess.Popen(
            [sys.executable, "-m", "petriplan", *self.args],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            cwd=self.folder,
        )
        assert self.process.stdout is not None
        self.first_line = self.process.stdout.readline().strip()
        if " on http://" not in self.first_line:
            self.process.kill()
            _, err = self.process.communicate(timeout=10)
            raise RuntimeError(f"the studio did not start: {self.first_line!r} {err}")
        self.url = self.first_line.split(" on ", 1)[1].split(" ", 1)[0].split("?", 1)[0]
        self.url = self.url.rstrip("/")
        return self

    def stop(self, timeout_s: float = 20.0) -> int:
        """Ctrl-C, and the exit code."""
        assert self.process is not None
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGINT)
        try:
            _, self.stderr = self.process.communicate(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            self.process.kill()
            _, self.stderr = self.process.communicate(timeout=10)
        self.returncode = self.process.returncode
        return self.returncode

    def __exit__(self, *exc: object) -> None:
        self.stop()


def wait_job(client, job: str, timeout_s: float = 120.0, states=("done", "failed", "cancelled")):
    """Poll ``GET /api/jobs/{job}`` until its state is one of ``states``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        view = client.get(f"/api/jobs/{job}").json()
        if view["state"] in states:
            return view
        time.sleep(0.05)
    raise AssertionError(f"job {job} still {view['state']} after {timeout_s} s")


def cli_error(cwd: Path, *args: str) -> str:
    """What ``petriplan ARGS`` (run in ``cwd``) says after ``petriplan: error:``; it must exit
    2, the exit code of invalid input."""
    run = subprocess.run(
        [sys.executable, "-m", "petriplan", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=60,
    )
    assert run.returncode == 2, (run.returncode, run.stderr)
    return run.stderr.strip().splitlines()[-1].removeprefix("petriplan: error: ")
