"""Convex quadratic programs on HiGHS (highspy): a :class:`~petriplan.solve.problem.MilpProblem`
with a quadratic term.

    min  c' x + 1/2 x' H x + offset   s.t.  row_lower <= A x <= row_upper,
                                            col_lower <= x <= col_upper

``H`` is symmetric positive semidefinite; the variables are continuous (HiGHS has no MIQP).  The
result is the shared :class:`~petriplan.solve.problem.MilpResult`: a failure is a status.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InternalError
from petriplan.solve.problem import MilpProblem, MilpResult, MilpStatus, SolveOptions

__all__ = ["solve_qp"]


def solve_qp(problem: MilpProblem, hessian: Any, options: SolveOptions | None = None) -> MilpResult:
    """Solve the QP ``problem`` + ``1/2 x' hessian x`` with HiGHS.

    Parameters
    ----------
    problem : MilpProblem
        Costs, rows and bounds; every variable continuous.
    hessian : scipy.sparse matrix or array, shape (n, n)
        Symmetric positive semidefinite.
    options : SolveOptions, optional
        ``time_limit_s`` and ``threads`` are honoured.

    Returns
    -------
    MilpResult
        With ``method="qp"``; a failure is a status.

    Raises
    ------
    InternalError
        For a Hessian of the wrong shape or integer variables (petriplan builds these QPs).
    """
    import highspy

    from petriplan.solve.highs import HIGHS_STATUS, highs_lp, new_highs, run_interruptible

    options = options or SolveOptions()
    n = problem.n_vars
    H = sp.csc_matrix(hessian)
    if H.shape != (n, n):
        raise InternalError(f"the Hessian has shape {H.shape}, expected ({n}, {n})")
    if np.any(problem.integrality):
        raise InternalError("HiGHS solves QPs with continuous variables only")
    h = new_highs()
    if options.time_limit_s is not None:
        h.setOptionValue("time_limit", float(options.time_limit_s))
    if options.threads is not None:
        h.setOptionValue("threads", int(options.threads))
    lp = highs_lp(problem)
    # HiGHS takes the lower triangle, column-wise
    lower = sp.tril(H, format="csc")
    lower.sum_duplicates()
    lower.sort_indices()
    hess = highspy.HighsHessian()
    hess.dim_ = n
    hess.format_ = highspy.HessianFormat.kTriangular
    hess.start_ = lower.indptr.astype(np.int32)
    hess.index_ = lower.indices.astype(np.int32)
    hess.value_ = lower.data.astype(np.float64)
    model = highspy.HighsModel()
    model.lp_ = lp
    model.hessian_ = hess
    t0 = time.perf_counter()
    h.passModel(model)
    run_interruptible(h)
    seconds = time.perf_counter() - t0
    model_status = h.getModelStatus()
    status = HIGHS_STATUS.get(str(model_status).split(".")[-1], MilpStatus.ERROR)
    info = h.getInfo()
    x = objective = None
    if int(info.primal_solution_status) == 2:
        x = np.asarray(h.getSolution().col_value, dtype=float)
        objective = float(info.objective_function_value)
        if status == MilpStatus.LIMIT:
            status = MilpStatus.FEASIBLE
    elif status == MilpStatus.OPTIMAL:  # pragma: no cover - optimal always has a primal
        status = MilpStatus.ERROR
    return MilpResult(
        status=status,
        x=x,
        objective=objective,
        solve_seconds=seconds,
        message=h.modelStatusToString(model_status),
        backend="highs",
        method="qp",
        bound=objective if status == MilpStatus.OPTIMAL else None,
    )
