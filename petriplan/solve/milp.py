"""Solve a :class:`~petriplan.solve.problem.MilpProblem` with one of the back-ends.

The problem, option and result types live in :mod:`petriplan.solve.problem` (the back-ends import
them from there); :mod:`petriplan.solve` is the public face of both.  A failure to find a
solution is a status of the result, never an exception.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from petriplan.errors import InternalError
from petriplan.solve.problem import FloatArray, MilpProblem, MilpResult, MilpStatus, SolveOptions

__all__ = ["integral_solution", "solve"]

#: a back-end: solve a problem with options (see :mod:`petriplan.solve.highs`)
Runner = Callable[[MilpProblem, SolveOptions], MilpResult]
#: turns an LP optimum into an integral point, or ``None``
Completion = Callable[[FloatArray], "FloatArray | None"]


#: a MILP after its LP relaxation is started only with at least this much of its time left
MIN_MILP_S = 0.05


def _backend(options: SolveOptions) -> Runner:
    if options.backend == "highs":
        from petriplan.solve.highs import solve_highs

        return solve_highs
    if options.backend == "scipy":
        from petriplan.solve.scipy_backend import solve_scipy

        return solve_scipy
    raise InternalError(f"no runner for the back-end '{options.backend}'")  # options checked it


def integral_solution(problem: MilpProblem, x: FloatArray, tol: float = 1e-7) -> FloatArray | None:
    """``x`` with its integer columns rounded, if they are integral and feasible.

    Parameters
    ----------
    problem : MilpProblem
        The problem whose rows, bounds and integrality ``x`` must satisfy.
    x : (n,) float array
        A point, typically an LP optimum.
    tol : float
        How far an integer column may be from its rounded value.

    Returns
    -------
    (n,) float array or None
        The rounded point if it is feasible (rows and bounds within ``1e-6``), else ``None``.
    """
    xi: FloatArray = x.copy()
    cols = problem.integrality
    r = np.rint(xi[cols])
    if np.abs(xi[cols] - r).max(initial=0.0) > tol:
        return None
    xi[cols] = r
    if (xi < problem.col_lower - 1e-9).any() or (xi > problem.col_upper + 1e-9).any():
        return None
    ax = np.asarray(problem.A @ xi, dtype=np.float64)
    if (ax < problem.row_lower - 1e-6).any() or (ax > problem.row_upper + 1e-6).any():
        return None
    return xi


def _lp_settles(
    problem: MilpProblem, lp: MilpResult, completion: Completion | None
) -> MilpResult | None:
    """The MILP result the LP relaxation ``lp`` proves, or ``None`` when branch and bound must
    run: an infeasible relaxation, or an integral (possibly completed) point no costlier than
    the relaxation's optimum."""
    if lp.status == MilpStatus.INFEASIBLE:
        return replace(lp, method="lp", lp_seconds=lp.solve_seconds, mip_gap=None, nodes=0)
    if lp.status != MilpStatus.OPTIMAL or lp.x is None:
        return None
    if lp.objective is None:
        raise InternalError("an optimal LP result without an objective")
    candidates = [lp.x]
    if completion is not None:
        completed = completion(lp.x)
        if completed is not None:
            candidates.append(completed)
    for cand in candidates:
        xi = integral_solution(problem, cand)
        if xi is None:
            continue
        obj = float(problem.c @ xi) + problem.offset
        if obj <= lp.objective + 1e-9 * max(1.0, abs(lp.objective)):
            return replace(
                lp,
                x=xi,
                objective=obj,
                method="lp",
                lp_seconds=lp.solve_seconds,
                mip_gap=0.0,
                nodes=0,
            )
    return None


def solve(
    problem: MilpProblem,
    options: SolveOptions | None = None,
    completion: Completion | None = None,
) -> MilpResult:
    """Solve ``problem`` with the back-end named in ``options`` (HiGHS by default).

    With ``options.lp_first`` the LP relaxation is solved first: an infeasible relaxation proves
    the MILP infeasible, and an integral optimum of the relaxation is a MILP optimum.

    Parameters
    ----------
    problem : MilpProblem
        The problem.
    options : SolveOptions, optional
        Back-end, limits and progress reports (the defaults when ``None``).
    completion : callable, optional
        May turn an LP optimum into an integral point (say, by deriving indicator variables
        from integral flows); the point is used only if it is feasible, integral and no
        costlier than the relaxation's optimum, which makes it optimal.

    Returns
    -------
    MilpResult
        The result; infeasibility and limits are statuses, not exceptions.

    Raises
    ------
    InputError
        When the back-end cannot honour an option (``threads`` with scipy).
    """
    options = options or SolveOptions()
    run = _backend(options)
    if not (options.lp_first and problem.integrality.any()):
        return run(problem, options)
    lp = run(problem.relaxed(), options)
    settled = _lp_settles(problem, lp, completion)
    if settled is not None:
        return settled
    remaining = options
    if options.time_limit_s is not None:
        left = options.time_limit_s - lp.solve_seconds
        if lp.status == MilpStatus.LIMIT or left <= MIN_MILP_S:
            # the LP used the time: a MILP started now would only overrun it (HiGHS presolves
            # for seconds before it looks at its limit)
            return replace(
                lp, x=None, objective=None, status=MilpStatus.LIMIT, lp_seconds=lp.solve_seconds
            )
        remaining = replace(options, time_limit_s=left)
    res = run(problem, remaining)
    return replace(
        res, solve_seconds=res.solve_seconds + lp.solve_seconds, lp_seconds=lp.solve_seconds
    )
