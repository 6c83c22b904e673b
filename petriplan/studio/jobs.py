"""Jobs: plans, flights and animations, each run in a worker process of its own.

A job never runs in the server's process: the server stays responsive whatever the solver
does, and Cancel kills the job's process, which really stops HiGHS (there is nothing to ask
it).  Worker processes are spawned ahead of time (``spares`` of them wait, warm, for a job),
since importing the planners takes longer than planning a small mission.  A job's id is
random and unguessable: the tab that made it is the only one that knows it.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import secrets
import threading
import time
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Any

from petriplan.studio import worker

__all__ = ["Job", "Jobs"]

#: job states; the last three are final
STATES = ("queued", "running", "done", "failed", "cancelled")
#: jobs remembered (the oldest finished ones are forgotten first)
MAX_JOBS = 64
#: a worker retires after this many jobs (a fresh process takes its place)
JOBS_PER_WORKER = 50
#: seconds a new worker may take to import the planners
WARM_TIMEOUT_S = 120.0


@dataclass
class Job:
    """One job and what its worker has said so far."""

    id: str
    kind: str
    spec: dict[str, Any]
    state: str = "queued"
    stage: str | None = None
    stages: list[tuple[str, float]] = field(default_factory=list)
    stage_started: float = 0.0
    solver: dict[str, Any] | None = None
    progress: dict[str, Any] | None = None
    error: dict[str, Any] | None = None
    result: Any = None
    files: dict[str, bytes] = field(default_factory=dict)
    created: float = field(default_factory=time.monotonic)
    finished: float | None = None
    ended: bool = False  # the worker said its last word (or died)
    cancel_requested: bool = False
    process: Any = None

    def view(self) -> dict[str, Any]:
        """The job as ``GET /api/jobs/{id}`` shows it."""
        end = self.finished if self.finished is not None else time.monotonic()
        return {
            "job": self.id,
            "kind": self.kind,
            "state": self.state,
            "stage": self.stage,
            "stages": [{"name": n, "seconds": round(s, 4)} for n, s in self.stages],
            "solver": self.solver,
            "progress": self.progress,
            "elapsed": round(end - self.created, 4),
            "error": self.error,
            "result": self.result if self.state == "done" else None,
            "files": sorted(self.files),
            "worker": None if self.process is None else self.process.pid,
        }


def _ready(conn: Any) -> bool:
    """Whether a new worker said it is ready within :data:`WARM_TIMEOUT_S`."""
    try:
        return bool(conn.poll(WARM_TIMEOUT_S)) and conn.recv() == ("ready", None)
    except (EOFError, OSError):
        return False


class _Spares:
    """Worker processes started ahead of time, each waiting for one job."""

    def __init__(self, count: int) -> None:
        self.ctx = multiprocessing.get_context("spawn")
        self.count = count
        self.lock = threading.Lock()
        self.ready: list[tuple[Any, Any]] = []
        self.warming = count
        self.uses: dict[int, int] = {}  # worker pid -> jobs it ran
        self.closed = False
        for _ in range(count):
            self._start_one()

    def _start_one(self) -> None:
        threading.Thread(target=self._warm_one, daemon=True).start()

    def _spawn(self) -> tuple[Any, Any]:
        parent, child = self.ctx.Pipe()
        process = self.ctx.Process(target=worker.main, args=(child,), daemon=True)
        process.start()
        child.close()
        return process, parent

    def _warm_one(self) -> None:
        try:
            process, conn = self._spawn()
        except OSError:
            with self.lock:
                self.warming -= 1
            return
        ok = _ready(conn)
        with self.lock:
            self.warming -= 1
            if self.closed or not ok:
                process.kill()
                return
            self.ready.append((process, conn))

    def take(self) -> tuple[Any, Any]:
        """A warm worker (a new one if none is ready); a replacement starts warming when no
        other one waits."""
        with self.lock:
            process = conn = None
            while self.ready:
                process, conn = self.ready.pop(0)
                if process.is_alive():
                    break
                process = conn = None
            low = len(self.ready) + self.warming < self.count
            if low:
                self.warming += 1
        if low:
            self._start_one()
        if process is None:
            process, conn = self._spawn()
            if not _ready(conn):
                process.kill()
                raise RuntimeError("a worker process did not start")
        return process, conn

    def give_back(self, process: Any, conn: Any) -> None:
        """A worker done with its job waits for the next one (or, when enough do, exits)."""
        with self.lock:
            uses = self.uses[process.pid] = self.uses.get(process.pid, 0) + 1
            fresh = uses < JOBS_PER_WORKER and process.is_alive()
            if not self.closed and fresh and len(self.ready) <= self.count:
                self.ready.append((process, conn))
                return
            self.uses.pop(process.pid, None)
        with contextlib.suppress(OSError, ValueError):
            conn.send(None)  # the worker exits
        process.join(5)
        if process.is_alive():
            process.kill()

    def close(self) -> None:
        with self.lock:
            self.closed = True
            for process, _ in self.ready:
                process.kill()
            self.ready.clear()


class Jobs:
    """The studio's jobs: at most ``parallel`` run at once, the others queue."""

    def __init__(self, parallel: int = 2, spares: int = 1) -> None:
        self.jobs: OrderedDict[str, Job] = OrderedDict()
        self.lock = threading.Lock()
        self.changed = threading.Condition(self.lock)
        self.slots = threading.Semaphore(parallel)
        self.spares = _Spares(spares)

    def submit(self, kind: str, spec: dict[str, Any]) -> Job:
        job = Job(secrets.token_urlsafe(16), kind, {**spec, "kind": kind})
        with self.lock:
            self.jobs[job.id] = job
            self._forget_old()
        threading.Thread(target=self._run, args=(job,), daemon=True).start()
        return job

    def _forget_old(self) -> None:
        """Forget the oldest ended jobs beyond :data:`MAX_JOBS` (never one still running)."""
        excess = len(self.jobs) - MAX_JOBS
        if excess <= 0:
            return
        for jid in [j for j, job in self.jobs.items() if job.ended][:excess]:
            del self.jobs[jid]

    def get(self, job_id: str) -> Job | None:
        with self.lock:
            return self.jobs.get(job_id)

    def view(self, job: Job) -> dict[str, Any]:
        with self.lock:
            return job.view()

    def cancel(self, job: Job) -> str:
        """Stop ``job``: its process is killed (a queued job never starts)."""
        with self.lock:
            if job.state in ("queued", "running"):
                job.cancel_requested = True
                job.state = "cancelled"
                job.finished = time.monotonic()
                if job.process is not None:
                    job.process.kill()
                self.changed.notify_all()
            return job.state

    def wait_file(self, job: Job, name: str, timeout_s: float) -> bytes | None:
        """The file ``name`` of ``job`` once its worker sent it (None: never will, or not
        within ``timeout_s``)."""
        deadline = time.monotonic() + timeout_s
        with self.lock:
            while name not in job.files and not job.ended:
                left = deadline - time.monotonic()
                if left <= 0:
                    return None
                self.changed.wait(left)
            return job.files.get(name)

    def wait_done(self, job: Job, timeout_s: float) -> bool:
        """Wait until the worker of ``job`` ended; whether it did within ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        with self.lock:
            while not job.ended:
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                self.changed.wait(left)
            return True

    def _run(self, job: Job) -> None:
        with self.slots:
            with self.lock:
                if job.cancel_requested:
                    job.ended = True
                    self.changed.notify_all()
                    return
            try:
                process, conn = self.spares.take()
            except (RuntimeError, OSError) as exc:
                self._fail(job, f"the studio could not start a worker process: {exc}")
                return
            with self.lock:
                job.process = process
                if job.cancel_requested:
                    process.kill()
                else:
                    job.state = "running"
                    job.stage_started = time.monotonic()
            with contextlib.suppress(OSError, ValueError):
                conn.send(job.spec)
            self._listen(job, process, conn)

    def _listen(self, job: Job, process: Any, conn: Any) -> None:
        """Take the worker's messages until it ends its job (it then waits for another) or
        dies (killed by Cancel, or a crash)."""
        while True:
            try:
                if conn.poll(0.05):
                    kind, value = conn.recv()
                    if kind == "end":
                        self._ended(job, None)
                        if job.cancel_requested:
                            process.kill()
                        else:
                            self.spares.give_back(process, conn)
                        return
                    self._take(job, kind, value)
                    continue
            except (EOFError, OSError):
                break
            if not process.is_alive() and not conn.poll(0):
                break
        process.join(5)
        if process.is_alive():
            process.kill()
        self._ended(job, process.exitcode)
        with contextlib.suppress(OSError):
            conn.close()

    def _ended(self, job: Job, exitcode: int | None) -> None:
        """The worker said its last word on ``job`` (or died with ``exitcode``)."""
        with self.lock:
            if job.state == "running":
                job.state = "failed"
                job.error = {
                    "error": f"the worker process stopped (exit code {exitcode})",
                    "field": None,
                    "line": None,
                    "column": None,
                }
                job.finished = time.monotonic()
            job.ended = True
            self.changed.notify_all()

    def _take(self, job: Job, kind: str, value: Any) -> None:
        now = time.monotonic()
        with self.lock:
            if job.state == "cancelled":
                return
            if kind == "stage":
                if job.stage is not None:
                    job.stages.append((job.stage, now - job.stage_started))
                job.stage, job.stage_started = value, now
            elif kind == "solver":
                job.solver = value
            elif kind == "progress":
                job.progress = value
            elif kind == "file":
                name, data = value
                job.files[name] = data
            elif kind in ("result", "error"):
                if job.stage is not None:
                    job.stages.append((job.stage, now - job.stage_started))
                    job.stage = None
                job.state = "done" if kind == "result" else "failed"
                job.result = value if kind == "result" else None
                job.error = value if kind == "error" else None
                job.finished = now
            self.changed.notify_all()

    def _fail(self, job: Job, message: str) -> None:
        with self.lock:
            job.state = "failed"
            job.error = {"error": message, "field": None, "line": None, "column": None}
            job.finished = time.monotonic()
            job.ended = True
            self.changed.notify_all()

    def close(self) -> None:
        """Kill every worker (the server stops)."""
        self.spares.close()
        with self.lock:
            for job in self.jobs.values():
                if job.process is not None and job.process.is_alive():
                    job.process.kill()
