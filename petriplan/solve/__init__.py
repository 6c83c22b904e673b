"""Sparse MILP container and solver back-ends (HiGHS via highspy; scipy.optimize.milp).

:mod:`~petriplan.solve.problem` holds the problem, option and result types,
:mod:`~petriplan.solve.milp` the :func:`solve` that dispatches to a back-end,
:mod:`~petriplan.solve.qp` convex QPs on HiGHS and :mod:`~petriplan.solve.mincost` min-cost flow.
"""

from petriplan.solve.milp import integral_solution, solve
from petriplan.solve.problem import (
    BACKENDS,
    Backend,
    MilpProblem,
    MilpResult,
    MilpSize,
    MilpStatus,
    SolveOptions,
    SolveProgress,
)

__all__ = [
    "BACKENDS",
    "Backend",
    "MilpProblem",
    "MilpResult",
    "MilpSize",
    "MilpStatus",
    "SolveOptions",
    "SolveProgress",
    "integral_solution",
    "solve",
]
