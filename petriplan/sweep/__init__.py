"""Sweeps: run a planner over the cartesian product of a sweep file's axes, one process a run,
and collect one results-table row per run (``petriplan sweep``, ``petriplan sweep-plot``;
docs/sweep.md).

* :func:`load_sweep` (:mod:`~petriplan.sweep.config`): a sweep file, checked; its runs;
* :func:`run_sweep` (:mod:`~petriplan.sweep.driver`): the runs not done yet, then the table;
* :func:`execute_run` (:mod:`~petriplan.sweep.executor`): one run in its own process, its row;
* :func:`plan_run` (:mod:`~petriplan.sweep.runs`): one run planned in this process;
* :func:`read_table` (:mod:`~petriplan.sweep.results`), :func:`plot_results`
  (:mod:`~petriplan.sweep.plots`): a results table and its plots.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

#: public name -> the module that defines it (loaded on first use)
_EXPORTS = {
    "RunTask": "petriplan.sweep.config",
    "Sweep": "petriplan.sweep.config",
    "SweepOutcome": "petriplan.sweep.driver",
    "execute_run": "petriplan.sweep.executor",
    "expand_mission": "petriplan.sweep.missions",
    "load_sweep": "petriplan.sweep.config",
    "plan_run": "petriplan.sweep.runs",
    "plot_results": "petriplan.sweep.plots",
    "read_table": "petriplan.sweep.results",
    "run_sweep": "petriplan.sweep.driver",
}

__all__ = [
    "RunTask",
    "Sweep",
    "SweepOutcome",
    "execute_run",
    "expand_mission",
    "load_sweep",
    "plan_run",
    "plot_results",
    "read_table",
    "run_sweep",
]

if TYPE_CHECKING:
    from petriplan.sweep.config import RunTask, Sweep, load_sweep
    from petriplan.sweep.driver import SweepOutcome, run_sweep
    from petriplan.sweep.executor import execute_run
    from petriplan.sweep.missions import expand_mission
    from petriplan.sweep.plots import plot_results
    from petriplan.sweep.results import read_table
    from petriplan.sweep.runs import plan_run


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'petriplan.sweep' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])
