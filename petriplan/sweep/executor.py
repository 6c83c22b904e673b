"""Running a sweep's runs: each in its own process with a wall-clock and a memory limit, on a
local process pool or a Dask cluster.

:func:`execute_run` is the work of one run, wherever it runs: it starts
``python -m petriplan.sweep.child`` (:mod:`~petriplan.sweep.child`), gives it the run, waits at
most ``limit_time + limit_grace`` seconds (then kills it: status ``timeout``), and returns the
run's full row (the run's results, or the status ``timeout`` / ``memory`` / ``error``, and the
machine it ran on).  :func:`run_tasks` hands the runs to a
:class:`concurrent.futures.ProcessPoolExecutor` (spawn) or to ``dask.distributed.Client``
and calls back with every row as it arrives.
"""

from __future__ import annotations

import functools
import json
import multiprocessing
import os
import platform
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable, Iterable
from typing import Any

from petriplan.errors import InputError, OptionalDependencyError
from petriplan.sweep.config import RunTask

__all__ = [
    "MACHINE_COLUMNS",
    "RUN_COLUMNS",
    "base_row",
    "execute_run",
    "machine",
    "run_tasks",
]

#: the machine a run ran on
MACHINE_COLUMNS = ("hostname", "cores", "python", "petriplan_version", "highspy_version")
#: the columns that tell the run apart from any other run of the same point (process, start)
RUN_COLUMNS = ("pid", "started")
#: the environment of a run: numerical libraries on one thread
SINGLE_THREADED = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "NUMEXPR_NUM_THREADS": "1",
    "VECLIB_MAXIMUM_THREADS": "1",
}
#: how the last lines of a dead run's stderr tell that it ran out of memory
OUT_OF_MEMORY = ("memoryerror", "bad_alloc", "cannot allocate memory", "out of memory")


@functools.cache
def machine() -> dict[str, Any]:
    """The machine's columns: host name, cores, Python, petriplan and highspy versions."""
    from importlib.metadata import PackageNotFoundError, version

    from petriplan import __version__

    try:
        highs = version("highspy")
    except PackageNotFoundError:
        highs = None
    return {
        "hostname": socket.gethostname(),
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "petriplan_version": __version__,
        "highspy_version": highs,
    }


def base_row(task: RunTask) -> dict[str, Any]:
    """The columns that name a run: key, point, repetition, seed and every parameter."""
    return {"key": task.key, "point": task.point, "rep": task.rep, "seed": task.seed, **task.params}


def _died(returncode: int, stderr: str) -> dict[str, Any]:
    """The status of a run that ended without writing its results."""
    tail = "\n".join(stderr.strip().splitlines()[-5:])
    if returncode < 0:
        try:
            how = f"killed by {signal.Signals(-returncode).name}"
        except ValueError:
            how = f"killed by signal {-returncode}"
    else:
        how = f"exit code {returncode}"
    status = "memory" if any(word in tail.lower() for word in OUT_OF_MEMORY) else "error"
    return {"status": status, "error": f"the run's process died ({how}): {tail}".strip()}


def _child(task: RunTask) -> tuple[dict[str, Any], int, float]:
    """Run the task's process: (its results, its pid, its start time)."""
    from petriplan.sweep.child import task_document

    p = task.params
    env = {**os.environ, **SINGLE_THREADED}
    started = time.time()
    proc = subprocess.Popen(
        [sys.executable, "-m", "petriplan.sweep.child"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=env,
        text=True,
    )
    try:
        out, err = proc.communicate(
            json.dumps(task_document(task)), timeout=p["limit_time"] + p["limit_grace"]
        )
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        limit = p["limit_time"] + p["limit_grace"]
        return {"status": "timeout", "error": f"killed after {limit:g} s"}, proc.pid, started
    except BaseException:
        proc.kill()
        proc.wait()
        raise
    if proc.returncode != 0 or not out.strip():
        return _died(proc.returncode, err), proc.pid, started
    try:
        return json.loads(out), proc.pid, started
    except ValueError:
        return _died(proc.returncode, f"unreadable results: {out[:200]!r}"), proc.pid, started


def execute_run(task: RunTask) -> dict[str, Any]:
    """Run ``task`` in a process of its own and return its row.

    Parameters
    ----------
    task : RunTask
        The run.

    Returns
    -------
    dict
        :func:`base_row`, the run's results (:data:`~petriplan.sweep.runs.RESULT_COLUMNS`;
        status ``timeout`` when it was killed past its time, ``memory`` when it ran out of its
        address space, ``error`` with the error text otherwise), ``wall_seconds`` (the
        process's life), :data:`MACHINE_COLUMNS` and :data:`RUN_COLUMNS`.
    """
    from petriplan.sweep.runs import RESULT_COLUMNS

    t0 = time.perf_counter()
    try:
        results, pid, started = _child(task)
    except OSError as exc:  # the process could not start
        results, pid, started = {"status": "error", "error": f"cannot run: {exc}"}, None, None
    wall = time.perf_counter() - t0
    row = base_row(task)
    row.update({name: results.get(name) for name in RESULT_COLUMNS})
    row["wall_seconds"] = wall
    row.update(machine())
    row.update({"pid": pid, "started": started})
    return row


def _ignore_sigint() -> None:
    """Pool workers leave Ctrl-C to the sweep's process, which stops them."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _run_pool(tasks: list[RunTask], workers: int, on_row: Callable[[dict[str, Any]], None]) -> None:
    from concurrent.futures import ProcessPoolExecutor, as_completed

    before = set(multiprocessing.active_children())
    ctx = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_ignore_sigint)
    futures: list[Any] = []
    try:
        futures = [pool.submit(execute_run, t) for t in tasks]
        for fut in as_completed(futures):
            on_row(fut.result())
    except BaseException:
        for f in futures:
            f.cancel()
        for proc in set(multiprocessing.active_children()) - before:
            proc.terminate()  # its run's process dies with it (die_with_parent)
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown(wait=True)


def _run_dask(
    tasks: list[RunTask], scheduler: str, on_row: Callable[[dict[str, Any]], None]
) -> None:
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise OptionalDependencyError("distributed", "--scheduler", extra="cluster") from None
    from petriplan.errors import EnvironmentFault

    try:
        client = Client(scheduler, timeout=10)
    except (OSError, TimeoutError) as exc:
        raise EnvironmentFault(f"cannot reach the Dask scheduler {scheduler}: {exc}") from None
    except ValueError as exc:
        raise InputError(f"not a scheduler address: {exc}", field="--scheduler") from None
    futures: list[Any] = []
    try:
        futures = [client.submit(execute_run, t, pure=False, retries=0) for t in tasks]
        for fut in as_completed(futures):
            on_row(fut.result())
    except BaseException:
        client.cancel(futures)
        raise
    finally:
        client.close()


def run_tasks(
    tasks: Iterable[RunTask],
    on_row: Callable[[dict[str, Any]], None],
    *,
    workers: int | None = None,
    scheduler: str | None = None,
) -> None:
    """Run every task (:func:`execute_run`) and call ``on_row`` with each row as it arrives.

    Parameters
    ----------
    tasks : iterable of RunTask
        The runs.
    on_row : callable
        Called in this process, in the order the runs finish.
    workers : int, optional
        Local worker processes (default: the cores).
    scheduler : str, optional
        A Dask scheduler's address (``tcp://HOST:PORT``): run there instead.

    Raises
    ------
    OptionalDependencyError
        ``scheduler`` without ``dask.distributed`` installed.
    EnvironmentFault
        When the scheduler cannot be reached.
    KeyboardInterrupt
        Ctrl-C: the local workers are stopped (their runs with them), a cluster's runs
        cancelled; the rows already passed to ``on_row`` are all there is.
    """
    todo = list(tasks)
    if not todo:
        return
    if scheduler is not None:
        _run_dask(todo, scheduler, on_row)
    else:
        _run_pool(todo, workers or os.cpu_count() or 1, on_row)
