"""The process of one run: ``python -m petriplan.sweep.child`` reads the run (JSON) on stdin,
limits its own address space (``RLIMIT_AS``), plans the run (:func:`~petriplan.sweep.runs.
plan_run`) and writes its results (JSON, one object) on stdout.

Anything else written to stdout while planning (a solver's log) goes to stderr instead, so the
results stay readable.  Exceptions become a status: ``memory`` for a :class:`MemoryError`,
``error`` with the message for anything else.  On Linux the process dies with the one that
started it (``PR_SET_PDEATHSIG``), so that killing a worker leaves no run behind.
"""

from __future__ import annotations

import json
import os
import resource
import signal
import sys
from typing import Any

__all__ = ["main", "limit_memory", "die_with_parent", "task_from_document", "task_document"]


def limit_memory(megabytes: float | None) -> None:
    """Cap this process's address space at ``megabytes`` MiB (``None``: no cap)."""
    if megabytes is None:
        return
    limit = int(megabytes * 1024 * 1024)
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))


def die_with_parent() -> None:
    """Linux: receive SIGKILL when the parent thread ends (elsewhere: nothing)."""
    if not sys.platform.startswith("linux"):
        return
    import ctypes

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        return


def task_document(task: Any) -> dict[str, Any]:
    """A :class:`~petriplan.sweep.config.RunTask` as JSON data."""
    from dataclasses import asdict

    doc = asdict(task)
    doc["axes"] = list(task.axes)
    return doc


def task_from_document(doc: dict[str, Any]) -> Any:
    """The :class:`~petriplan.sweep.config.RunTask` of :func:`task_document`'s data."""
    from petriplan.sweep.config import RunTask

    return RunTask(**{**doc, "axes": tuple(doc["axes"])})


def _run(doc: dict[str, Any]) -> dict[str, Any]:
    try:
        from petriplan.errors import InputError
        from petriplan.sweep.runs import plan_run, preload

        preload(doc["kind"], doc["params"].get("method"))
        return plan_run(task_from_document(doc))
    except MemoryError as exc:
        return {"status": "memory", "error": f"MemoryError: {exc}".rstrip(": ")}
    except InputError as exc:
        return {"status": "error", "error": str(exc)}
    except Exception as exc:  # the run fails, the sweep goes on: the row says why
        return {"status": "error", "error": f"{type(exc).__name__}: {exc}"}


def main() -> int:
    """Run the task on stdin; write its results on stdout; exit 0 when they were written."""
    results = os.fdopen(os.dup(1), "w", encoding="utf-8")
    os.dup2(2, 1)  # whatever else goes to stdout (C libraries too) lands on stderr
    sys.stdout = sys.stderr
    doc = json.load(sys.stdin)
    die_with_parent()
    limit_memory(doc["params"].get("limit_memory_mb"))
    row = _run(doc)
    try:
        text = json.dumps(row, allow_nan=False)
    except ValueError:  # a NaN or an infinity: written as null
        text = json.dumps({k: _finite(v) for k, v in row.items()})
    results.write(text)
    results.close()
    return 0


def _finite(v: Any) -> Any:
    import math

    return None if isinstance(v, float) and not math.isfinite(v) else v


if __name__ == "__main__":
    sys.exit(main())
