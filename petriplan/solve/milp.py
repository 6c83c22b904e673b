"""A small sparse MILP container, solver options and one result type shared by every backend.

    min  c' x   s.t.  row_lower <= A x <= row_upper,  col_lower <= x <= col_upper,
                      x_j integer where ``integrality[j]``

Backends (:mod:`petriplan.solve.highs`, :mod:`petriplan.solve.scipy_backend`) take a
:class:`MilpProblem` and :class:`SolveOptions` and return a :class:`MilpResult`; a failure to find
a solution is a status, never an exception.
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InputError

__all__ = [
    "MilpProblem",
    "SolveOptions",
    "MilpResult",
    "MilpStatus",
    "SolveProgress",
    "solve",
    "integral_solution",
    "BACKENDS",
]

BACKENDS = ("highs", "scipy")


@dataclass(frozen=True, eq=False)
class MilpProblem:
    c: np.ndarray
    A: sp.csr_matrix
    row_lower: np.ndarray
    row_upper: np.ndarray
    col_lower: np.ndarray
    col_upper: np.ndarray
    integrality: np.ndarray  # bool (n,)
    #: named column blocks (name -> (start, stop)) for statistics and extraction
    blocks: dict[str, tuple[int, int]] = field(default_factory=dict)
    offset: float = 0.0

    def __post_init__(self) -> None:
        n = len(self.c)
        m = self.A.shape[0]
        if self.A.shape[1] != n:
            raise ValueError(f"A has {self.A.shape[1]} columns for {n} variables")
        for name, arr, size in (
            ("row_lower", self.row_lower, m),
            ("row_upper", self.row_upper, m),
            ("col_lower", self.col_lower, n),
            ("col_upper", self.col_upper, n),
            ("integrality", self.integrality, n),
        ):
            if arr.shape != (size,):
                raise ValueError(f"{name} has shape {arr.shape}, expected ({size},)")

    @property
    def n_vars(self) -> int:
        return len(self.c)

    @property
    def n_rows(self) -> int:
        return int(self.A.shape[0])

    def statistics(self) -> dict[str, int]:
        """Model size as reported in plans (integer excludes binary variables)."""
        binary = self.integrality & (self.col_lower == 0) & (self.col_upper == 1)
        eq = self.row_lower == self.row_upper
        return {
            "variables": self.n_vars,
            "integer_variables": int(np.count_nonzero(self.integrality & ~binary)),
            "binary_variables": int(np.count_nonzero(binary)),
            "equalities": int(np.count_nonzero(eq)),
            "inequalities": int(np.count_nonzero(~eq)),
            "nonzeros": int(self.A.nnz),
        }

    def relaxed(self) -> MilpProblem:
        """The LP relaxation (same rows and bounds, no integrality)."""
        return MilpProblem(
            self.c,
            self.A,
            self.row_lower,
            self.row_upper,
            self.col_lower,
            self.col_upper,
            np.zeros(self.n_vars, dtype=bool),
            dict(self.blocks),
            self.offset,
        )


@dataclass(frozen=True)
class SolveProgress:
    """Where a running MILP solve stands: seconds so far, the best objective found (``None``
    before the first), the proven bound and the relative gap."""

    seconds: float
    incumbent: float | None
    bound: float | None
    gap: float | None
    #: what is being solved, as the planner named it (``SolveOptions.label``)
    label: str = ""


@dataclass(frozen=True)
class SolveOptions:
    time_limit_s: float | None = None
    mip_rel_gap: float | None = None
    threads: int | None = None
    backend: str = "highs"
    #: show the solver's log on stderr (never on stdout)
    verbose: bool = False
    #: solve the LP relaxation first; when its optimum is integral it is the MILP optimum,
    #: and when it is infeasible so is the MILP (both are common for these Petri-net models)
    lp_first: bool = True
    #: called with a :class:`SolveProgress` every ``progress_interval_s`` of a long MILP solve
    #: (HiGHS only; from HiGHS's thread: keep it short).  The command line prints it on stderr.
    progress: Callable[[SolveProgress], None] | None = field(default=None, compare=False)
    progress_interval_s: float = 2.0
    #: what the solve is, for progress reports ("k = 12", "horizon-free relaxation", ...)
    label: str = ""

    def __post_init__(self) -> None:
        if self.time_limit_s is not None and not self.time_limit_s > 0:
            raise InputError(
                f"the time limit must be positive, not {self.time_limit_s}", field="time_limit"
            )
        if self.mip_rel_gap is not None and not 0 <= self.mip_rel_gap < 1:
            raise InputError(
                f"the relative MIP gap must be in [0, 1), not {self.mip_rel_gap}", field="mip_gap"
            )
        if self.threads is not None and (int(self.threads) != self.threads or self.threads < 0):
            raise InputError(
                f"threads must be a whole number >= 0, not {self.threads}", field="threads"
            )
        if self.backend not in BACKENDS:
            raise InputError(
                f"unknown solver backend '{self.backend}' (choose one of {', '.join(BACKENDS)})",
                field="solver",
            )


class MilpStatus(enum.Enum):
    OPTIMAL = "optimal"  # proven optimal (within the gap)
    FEASIBLE = "feasible"  # a solution, but a limit stopped the proof of optimality
    INFEASIBLE = "infeasible"
    UNBOUNDED = "unbounded"
    LIMIT = "limit"  # a limit was reached before any solution was found
    ERROR = "error"

    @property
    def has_solution(self) -> bool:
        return self in (MilpStatus.OPTIMAL, MilpStatus.FEASIBLE)


@dataclass(frozen=True, eq=False)
class MilpResult:
    status: MilpStatus
    x: np.ndarray | None
    objective: float | None
    solve_seconds: float
    message: str = ""
    mip_gap: float | None = None
    nodes: int | None = None
    backend: str = "highs"
    #: "lp" when the LP relaxation settled it (integral or infeasible), else "milp"
    method: str = "milp"
    lp_seconds: float | None = None
    #: a proven lower bound on the optimum (minimisation), when the solver has one
    bound: float | None = None


def _backend(options: SolveOptions):
    if options.backend == "highs":
        from petriplan.solve.highs import solve_highs

        return solve_highs
    from petriplan.solve.scipy_backend import solve_scipy

    return solve_scipy


def integral_solution(problem: MilpProblem, x: np.ndarray, tol: float = 1e-7) -> np.ndarray | None:
    """``x`` with its integer columns rounded, if they are integral and the rounded point is
    feasible (rows and bounds within ``1e-6``); otherwise ``None``."""
    xi = x.copy()
    cols = problem.integrality
    r = np.rint(xi[cols])
    if np.abs(xi[cols] - r).max(initial=0.0) > tol:
        return None
    xi[cols] = r
    if (xi < problem.col_lower - 1e-9).any() or (xi > problem.col_upper + 1e-9).any():
        return None
    ax = problem.A @ xi
    if (ax < problem.row_lower - 1e-6).any() or (ax > problem.row_upper + 1e-6).any():
        return None
    return xi


def solve(
    problem: MilpProblem,
    options: SolveOptions | None = None,
    completion: Callable[[np.ndarray], np.ndarray | None] | None = None,
) -> MilpResult:
    """Solve ``problem`` with the backend named in ``options`` (HiGHS by default).

    With ``options.lp_first`` the LP relaxation is solved first: an infeasible relaxation proves
    the MILP infeasible, and an integral optimum of the relaxation is a MILP optimum.
    ``completion`` may turn an LP optimum into an integral point (say, by deriving indicator
    variables from integral flows); the point is used only if it is feasible, integral and no
    costlier than the relaxation's optimum, which makes it optimal.
    """
    options = options or SolveOptions()
    run = _backend(options)
    if not (options.lp_first and problem.integrality.any()):
        return run(problem, options)
    lp = run(problem.relaxed(), options)
    if lp.status == MilpStatus.INFEASIBLE:
        return replace(lp, method="lp", lp_seconds=lp.solve_seconds, mip_gap=None, nodes=0)
    if lp.status == MilpStatus.OPTIMAL and lp.x is not None:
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
    remaining = options
    if options.time_limit_s is not None:
        left = max(options.time_limit_s - lp.solve_seconds, 1e-3)
        remaining = replace(options, time_limit_s=left)
    res = run(problem, remaining)
    return replace(
        res, solve_seconds=res.solve_seconds + lp.solve_seconds, lp_seconds=lp.solve_seconds
    )
