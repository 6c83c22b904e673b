"""A whole sweep: the runs not done yet handed to the workers, each finished run kept in its part
file at once, the table made from the parts at the end (and on Ctrl-C)."""

from __future__ import annotations

import os
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from petriplan.sweep.config import Sweep
from petriplan.sweep.executor import MACHINE_COLUMNS, RUN_COLUMNS, run_tasks
from petriplan.sweep.results import (
    parts_dir,
    read_parts,
    require_parquet,
    write_part,
    write_table,
)
from petriplan.sweep.runs import RESULT_COLUMNS

__all__ = ["SweepOutcome", "TIMING_COLUMNS", "run_sweep", "sweep_columns", "finish_table"]

#: the columns that differ between two runs of the same point (times, memory, process)
TIMING_COLUMNS = (
    *(c for c in RESULT_COLUMNS if c.endswith("_seconds")),
    "peak_memory_mb",
    *RUN_COLUMNS,
)


@dataclass(frozen=True)
class SweepOutcome:
    """What a sweep did.

    Parameters
    ----------
    total : int
        Runs of the sweep.
    reused : int
        Runs found finished in the parts (not run again).
    ran : int
        Runs finished by this call.
    statuses : dict
        Status -> runs, over the whole table.
    table : Path
        The table written.
    """

    total: int
    reused: int
    ran: int
    statuses: dict[str, int]
    table: Path


def sweep_columns(sweep: Sweep) -> list[str]:
    """The table's columns, in order: the run's name, parameters, results, machine, process."""
    return [
        "key",
        "point",
        "rep",
        "seed",
        *sweep.values,
        *RESULT_COLUMNS,
        *MACHINE_COLUMNS,
        *RUN_COLUMNS,
    ]


def finish_table(sweep: Sweep, out: str | os.PathLike[str], *, as_csv: bool = False) -> Counter:
    """Write the table ``out`` from the sweep's part files (its runs only, in run order);
    return the count of every status."""
    done = read_parts(parts_dir(out))
    rows = [done[t.key] for t in sweep.runs() if t.key in done]
    write_table(out, rows, sweep_columns(sweep), as_csv=as_csv)
    return Counter(str(r.get("status")) for r in rows)


def run_sweep(
    sweep: Sweep,
    out: str | os.PathLike[str],
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    as_csv: bool = False,
    on_start: Callable[[int, int], None] | None = None,
    on_row: Callable[[dict[str, Any]], None] | None = None,
) -> SweepOutcome:
    """Run the sweep's runs that ``out``'s parts do not have, then write the table ``out``.

    Parameters
    ----------
    sweep : Sweep
        The sweep.
    out : path
        The table (Parquet, or CSV with ``as_csv``); the parts go to ``OUT.parts/``.
    workers, scheduler
        Where to run (:func:`~petriplan.sweep.executor.run_tasks`).
    as_csv : bool
        Write CSV.
    on_start : callable, optional
        Called with (runs in all, runs already finished) before any run starts.
    on_row : callable, optional
        Called with every row once its part is written.

    Returns
    -------
    SweepOutcome

    Raises
    ------
    KeyboardInterrupt
        After the table is written from the parts finished so far.
    OptionalDependencyError
        Parquet without pyarrow, a scheduler without dask.distributed.
    """
    if not as_csv:
        require_parquet()
    parts = parts_dir(out)
    tasks = sweep.runs()
    done = read_parts(parts)
    todo = [t for t in tasks if t.key not in done]
    reused = len(tasks) - len(todo)
    if on_start is not None:
        on_start(len(tasks), reused)
    ran = 0

    def finished(row: dict[str, Any]) -> None:
        nonlocal ran
        write_part(parts, row)
        ran += 1
        if on_row is not None:
            on_row(row)

    try:
        run_tasks(todo, finished, workers=workers, scheduler=scheduler)
    except KeyboardInterrupt:
        finish_table(sweep, out, as_csv=as_csv)
        raise
    statuses = finish_table(sweep, out, as_csv=as_csv)
    return SweepOutcome(len(tasks), reused, ran, dict(statuses), Path(out))
