"""scipy.optimize.milp backend (it bundles its own HiGHS): a cross-check with no extra package."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from petriplan.errors import InputError
from petriplan.solve.problem import MilpProblem, MilpResult, MilpStatus, SolveOptions

__all__ = ["solve_scipy"]

# scipy.optimize.milp status codes
_STATUS = {
    0: MilpStatus.OPTIMAL,
    1: MilpStatus.LIMIT,
    2: MilpStatus.INFEASIBLE,
    3: MilpStatus.UNBOUNDED,
    4: MilpStatus.ERROR,
}


def solve_scipy(problem: MilpProblem, options: SolveOptions) -> MilpResult:
    """Solve ``problem`` with ``scipy.optimize.milp``.

    Raises
    ------
    InputError
        For ``threads``, which scipy's HiGHS does not take (rather than ignoring it silently).
    """
    from scipy.optimize import Bounds, LinearConstraint, milp

    if options.threads is not None:
        raise InputError(
            f"the scipy back-end takes no `threads` (asked for {options.threads}): "
            'leave it unset or choose `solver` "highs"',
            field="threads",
        )
    opts: dict[str, Any] = {"disp": bool(options.verbose)}
    if options.time_limit_s is not None:
        opts["time_limit"] = float(options.time_limit_s)
    if options.mip_rel_gap is not None:
        opts["mip_rel_gap"] = float(options.mip_rel_gap)
    constraints = []
    if problem.n_rows:
        constraints.append(LinearConstraint(problem.A, problem.row_lower, problem.row_upper))
    t0 = time.perf_counter()
    res = milp(
        c=problem.c,
        integrality=problem.integrality.astype(np.int8),
        bounds=Bounds(problem.col_lower, problem.col_upper),
        constraints=constraints,
        options=opts,
    )
    seconds = time.perf_counter() - t0
    status = _STATUS.get(res.status, MilpStatus.ERROR)
    x = None if res.x is None else np.asarray(res.x, dtype=float)
    if x is not None and status == MilpStatus.LIMIT:
        status = MilpStatus.FEASIBLE
    objective = None if x is None else float(res.fun) + problem.offset
    dual = getattr(res, "mip_dual_bound", None)
    bound: float | None = None
    if dual is not None and np.isfinite(dual):
        bound = float(dual) + problem.offset  # the same offset as the objective
    elif status == MilpStatus.OPTIMAL and objective is not None:
        bound = objective  # an LP, or a MILP that reports no bound: the optimum is its own bound
    return MilpResult(
        status=status,
        x=x,
        objective=objective,
        solve_seconds=seconds,
        message=str(res.message),
        mip_gap=getattr(res, "mip_gap", None),
        nodes=getattr(res, "mip_node_count", None),
        backend="scipy",
        bound=bound,
    )
