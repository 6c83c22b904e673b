"""HiGHS backend (highspy): the model is passed in one go as column-wise sparse arrays.

The first ``highspy.Highs()`` of a process prints a banner on the C-level stdout before any option
can silence it; it is swallowed here so that JSON written to stdout stays clean.  With
``verbose`` the solver log goes to stderr.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np

from petriplan.solve.problem import (
    MilpProblem,
    MilpResult,
    MilpStatus,
    SolveOptions,
    SolveProgress,
)

__all__ = ["solve_highs", "new_highs", "run_interruptible"]

#: how long a cancelled solve may take to stop before the interrupt is raised anyway
CANCEL_WAIT_S = 0.5
#: a solve still running this long after its time limit (seconds, plus 2 % of the limit) is
#: cancelled: HiGHS checks its limit only between phases, and a large MILP can run over by
#: seconds
OVERRUN_S = 0.2

_banner_lock = threading.Lock()
_banner_done = False


@contextlib.contextmanager
def _stdout_to_devnull() -> Iterator[None]:
    """Redirect file descriptor 1 (C-level stdout) to /dev/null for the duration."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):  # no real stdout (captured): nothing to guard
        yield
        return
    sys.stdout.flush()
    saved = os.dup(fd)
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), fd)
            try:
                yield
            finally:
                os.dup2(saved, fd)
    finally:
        os.close(saved)


def new_highs() -> Any:
    """A silent ``highspy.Highs`` instance."""
    import highspy

    global _banner_done
    highs_class: Any = highspy.Highs  # the class is untyped in highspy
    with _banner_lock:
        if not _banner_done:
            with _stdout_to_devnull():
                h = highs_class()
            _banner_done = True
        else:
            h = highs_class()
    h.setOptionValue("output_flag", False)
    return h


def _finite(value: Any) -> float | None:
    v = float(value)
    return v if np.isfinite(v) and abs(v) < 1e300 else None


def run_interruptible(
    h: Any,
    progress: Callable[[SolveProgress], None] | None = None,
    interval_s: float = 2.0,
    label: str = "",
    time_limit_s: float | None = None,
) -> None:
    """``h.run()``, interruptible: HiGHS solves in its own thread while the main thread waits
    in short slices, so Ctrl-C (or SIGTERM, which the command line turns into a
    KeyboardInterrupt) cancels the solve through HiGHS's interrupt callbacks within a fraction
    of a second and is then raised.  ``progress`` is called with a
    :class:`~petriplan.solve.problem.SolveProgress` after ``interval_s`` of a solve, then at
    intervals growing by half each time (30 s at most): branch and bound reports its incumbent,
    bound and gap, an LP its time.  A solve that runs ``OVERRUN_S`` (and 2 % of
    ``time_limit_s``) past ``time_limit_s`` is cancelled the same way; HiGHS then reports an
    interrupt, which is a limit.
    Outside the main thread (no signals arrive there) the solve simply runs."""
    if threading.current_thread() is not threading.main_thread():
        h.run()
        return
    h.HandleUserInterrupt = True
    start = time.perf_counter()  # HiGHS's running_time is not set in every callback
    last = [0.0]
    gaps = [interval_s]  # the wait between reports grows by half each time, to 30 s at most

    def due(t: float) -> bool:
        if t - last[0] < gaps[0]:
            return False
        last[0] = t
        gaps[0] = min(1.5 * gaps[0], max(30.0, interval_s))
        return True

    def report(event: Any) -> None:  # branch and bound: incumbent, bound and gap
        d = event.data_out
        t = time.perf_counter() - start
        if progress is None or not due(t):
            return
        gap = _finite(d.mip_gap)
        progress(
            SolveProgress(t, _finite(d.mip_primal_bound), _finite(d.mip_dual_bound), gap, label)
        )

    def report_lp(event: Any) -> None:  # an LP (alone, or a MILP's root): no incumbent yet
        t = time.perf_counter() - start
        if progress is None or not due(t):
            return
        progress(SolveProgress(t, None, None, None, f"{label} (LP)" if label else "LP"))

    lp_events = (h.cbSimplexInterrupt, h.cbIpmInterrupt)
    if progress is not None:
        h.cbMipInterrupt += report
        h.cbMipLogging += report
        for cb in lp_events:
            cb += report_lp
    try:
        h.startSolve()
        overrun = None if time_limit_s is None else start + 1.02 * time_limit_s + OVERRUN_S
        try:
            while not h.wait(0.05)[0]:
                if overrun is not None and time.perf_counter() > overrun:
                    h.cancelSolve()
                    overrun = None
        except BaseException:  # Ctrl-C, SIGTERM, or anything raised while waiting (a test's
            # timeout): never leave HiGHS solving in the background
            h.cancelSolve()
            stop = time.perf_counter() + CANCEL_WAIT_S
            while time.perf_counter() < stop and not h.wait(0.05)[0]:
                pass
            raise
    finally:
        if progress is not None:
            h.cbMipInterrupt -= report
            h.cbMipLogging -= report
            for cb in lp_events:
                cb -= report_lp
        h.HandleUserInterrupt = False


HIGHS_STATUS = {
    "kOptimal": MilpStatus.OPTIMAL,
    "kInfeasible": MilpStatus.INFEASIBLE,
    "kUnbounded": MilpStatus.UNBOUNDED,
    "kUnboundedOrInfeasible": MilpStatus.INFEASIBLE,
    "kTimeLimit": MilpStatus.LIMIT,
    "kIterationLimit": MilpStatus.LIMIT,
    "kSolutionLimit": MilpStatus.LIMIT,
    "kInterrupt": MilpStatus.LIMIT,
    "kMemoryLimit": MilpStatus.LIMIT,
    "kObjectiveBound": MilpStatus.LIMIT,
    "kObjectiveTarget": MilpStatus.LIMIT,
}


def highs_lp(problem: MilpProblem) -> Any:
    """The ``highspy.HighsLp`` of ``problem``'s costs, bounds and rows (CSC; infinities as
    HiGHS's), without integrality."""
    import highspy

    A = problem.A.tocsc()
    A.sort_indices()
    lp = highspy.HighsLp()
    lp.num_col_ = problem.n_vars
    lp.num_row_ = problem.n_rows
    inf = highspy.kHighsInf
    lp.col_cost_ = np.asarray(problem.c, dtype=np.float64)
    lp.offset_ = float(problem.offset)
    lp.col_lower_ = np.where(np.isfinite(problem.col_lower), problem.col_lower, -inf)
    lp.col_upper_ = np.where(np.isfinite(problem.col_upper), problem.col_upper, inf)
    lp.row_lower_ = np.where(np.isfinite(problem.row_lower), problem.row_lower, -inf)
    lp.row_upper_ = np.where(np.isfinite(problem.row_upper), problem.row_upper, inf)
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_ = A.indptr.astype(np.int32)
    lp.a_matrix_.index_ = A.indices.astype(np.int32)
    lp.a_matrix_.value_ = A.data.astype(np.float64)
    lp.a_matrix_.num_col_ = problem.n_vars
    lp.a_matrix_.num_row_ = problem.n_rows
    return lp


def solve_highs(problem: MilpProblem, options: SolveOptions) -> MilpResult:
    """Solve ``problem`` with HiGHS (highspy), honouring every field of ``options``."""
    import highspy

    h = new_highs()
    if options.verbose:
        h.setOptionValue("output_flag", True)
        h.setOptionValue("log_to_console", False)
        # HiGHS has no stderr switch: write its log through a callback-free file on stderr
        h.setOptionValue("log_file", "/dev/stderr")
    if options.time_limit_s is not None:
        h.setOptionValue("time_limit", float(options.time_limit_s))
    if options.mip_rel_gap is not None:
        h.setOptionValue("mip_rel_gap", float(options.mip_rel_gap))
    if options.threads is not None:
        h.setOptionValue("threads", int(options.threads))

    lp = highs_lp(problem)
    is_mip = bool(np.any(problem.integrality))
    if is_mip:
        lp.integrality_ = [
            highspy.HighsVarType.kInteger if v else highspy.HighsVarType.kContinuous
            for v in problem.integrality
        ]
    t0 = time.perf_counter()
    h.passModel(lp)
    run_interruptible(
        h, options.progress, options.progress_interval_s, options.label, options.time_limit_s
    )
    seconds = time.perf_counter() - t0

    model_status = h.getModelStatus()
    name = str(model_status).split(".")[-1]
    status = HIGHS_STATUS.get(name, MilpStatus.ERROR)
    info = h.getInfo()
    has_primal = int(info.primal_solution_status) == 2  # kSolutionStatusFeasible
    x = None
    objective = None
    if has_primal:
        x = np.asarray(h.getSolution().col_value, dtype=float)
        objective = float(info.objective_function_value)
        if status == MilpStatus.LIMIT:
            status = MilpStatus.FEASIBLE
    elif status == MilpStatus.OPTIMAL:  # pragma: no cover - optimal always has a primal
        status = MilpStatus.ERROR
    mip_gap = float(info.mip_gap) if is_mip and has_primal else None
    nodes = int(info.mip_node_count) if is_mip else None
    bound = None
    if is_mip:
        db = float(info.mip_dual_bound)
        bound = db if np.isfinite(db) else None
    elif status == MilpStatus.OPTIMAL:
        bound = objective
    return MilpResult(
        status=status,
        x=x,
        objective=objective,
        solve_seconds=seconds,
        message=h.modelStatusToString(model_status),
        mip_gap=mip_gap,
        nodes=nodes,
        backend="highs",
        bound=bound,
    )
