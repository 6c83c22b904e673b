"""The MILP container, solver options and the one result type shared by every back-end.

    min  c' x + offset   s.t.  row_lower <= A x <= row_upper,  col_lower <= x <= col_upper,
                               x_j integer where ``integrality[j]``

The back-ends (:mod:`petriplan.solve.highs`, :mod:`petriplan.solve.scipy_backend`,
:mod:`petriplan.solve.qp`) import these types from here and never
:mod:`petriplan.solve.milp`, which dispatches to them; a failure to find a solution is a status,
never an exception.
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal, get_args

import numpy as np
import numpy.typing as npt

from petriplan.errors import InputError, InternalError

__all__ = [
    "MilpSize",
    "Backend",
    "BACKENDS",
    "Method",
    "MilpProblem",
    "SolveOptions",
    "SolveProgress",
    "MilpStatus",
    "MilpResult",
    "FloatArray",
    "BoolArray",
]

#: the solver back-ends :func:`petriplan.solve.milp.solve` can use
Backend = Literal["highs", "scipy"]
BACKENDS: tuple[Backend, ...] = get_args(Backend)
#: how a result was reached: the LP relaxation settled it, branch and bound, or a QP solve
Method = Literal["lp", "milp", "qp"]

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]


@dataclass(frozen=True)
class MilpSize:
    """The size of a MILP, as plan files report it (``stats.variables`` ...).

    Parameters
    ----------
    variables : int
        Columns.
    integer_variables : int
        Integer columns that are not binary.
    binary_variables : int
        Integer columns bounded by 0 and 1.
    equalities, inequalities : int
        Rows with equal and with different bounds.
    nonzeros : int
        Nonzero coefficients of the constraint matrix.
    """

    variables: int
    integer_variables: int
    binary_variables: int
    equalities: int
    inequalities: int
    nonzeros: int


@dataclass(frozen=True, eq=False)
class MilpProblem:
    """A sparse mixed-integer linear program, ``min c' x + offset`` over rows and bounds.

    Parameters
    ----------
    c : (n,) float array
        Objective coefficients.
    A : scipy.sparse matrix, shape (m, n)
        Row coefficients (CSR).
    row_lower, row_upper : (m,) float arrays
        Row bounds (``-inf`` / ``inf`` for none; equal for an equality).
    col_lower, col_upper : (n,) float arrays
        Variable bounds.
    integrality : (n,) bool array
        Which variables are integer.
    blocks : dict
        Named column blocks, ``name -> (start, stop)``, for statistics and extraction.
    offset : float
        A constant added to the objective.

    Raises
    ------
    InternalError
        When the arrays' shapes disagree (the builders of petriplan make these problems).
    """

    c: FloatArray
    A: Any  # scipy.sparse.csr_matrix (scipy has no type stubs)
    row_lower: FloatArray
    row_upper: FloatArray
    col_lower: FloatArray
    col_upper: FloatArray
    integrality: BoolArray
    #: named column blocks (name -> (start, stop)) for statistics and extraction
    blocks: dict[str, tuple[int, int]] = field(default_factory=dict)
    offset: float = 0.0

    def __post_init__(self) -> None:
        n = len(self.c)
        m = self.A.shape[0]
        if self.A.shape[1] != n:
            raise InternalError(f"A has {self.A.shape[1]} columns for {n} variables")
        for name, arr, size in (
            ("row_lower", self.row_lower, m),
            ("row_upper", self.row_upper, m),
            ("col_lower", self.col_lower, n),
            ("col_upper", self.col_upper, n),
            ("integrality", self.integrality, n),
        ):
            if arr.shape != (size,):
                raise InternalError(f"{name} has shape {arr.shape}, expected ({size},)")

    @property
    def n_vars(self) -> int:
        """The number of variables (columns)."""
        return len(self.c)

    @property
    def n_rows(self) -> int:
        """The number of rows."""
        return int(self.A.shape[0])

    def size(self) -> MilpSize:
        """The model's size as plans report it (integer variables exclude binary ones)."""
        binary = self.integrality & (self.col_lower == 0) & (self.col_upper == 1)
        eq = self.row_lower == self.row_upper
        return MilpSize(
            variables=self.n_vars,
            integer_variables=int(np.count_nonzero(self.integrality & ~binary)),
            binary_variables=int(np.count_nonzero(binary)),
            equalities=int(np.count_nonzero(eq)),
            inequalities=int(np.count_nonzero(~eq)),
            nonzeros=int(self.A.nnz),
        )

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
    """How to solve a :class:`MilpProblem`.

    Parameters
    ----------
    time_limit_s : float, optional
        Wall-clock limit of the solve (positive).
    mip_rel_gap : float, optional
        Relative MIP gap at which branch and bound stops, in ``[0, 1)``.
    threads : int, optional
        Solver threads (HiGHS only; ``None`` lets the solver choose).
    backend : {"highs", "scipy"}
        The solver back-end.
    verbose : bool
        Show the solver's log on stderr (never on stdout).
    lp_first : bool
        Solve the LP relaxation first (see :func:`petriplan.solve.milp.solve`).
    progress : callable, optional
        Called with a :class:`SolveProgress` during a long solve (HiGHS only).
    progress_interval_s : float
        Seconds before the first progress report.
    label : str
        What the solve is, for progress reports.

    Raises
    ------
    InputError
        For a non-positive time limit, a gap outside ``[0, 1)``, a negative or fractional
        thread count, or an unknown back-end.
    """

    time_limit_s: float | None = None
    mip_rel_gap: float | None = None
    threads: int | None = None
    backend: Backend = "highs"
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
    """How a solve ended; only :attr:`OPTIMAL` and :attr:`FEASIBLE` carry a solution."""

    OPTIMAL = "optimal"  # proven optimal (within the gap)
    FEASIBLE = "feasible"  # a solution, but a limit stopped the proof of optimality
    INFEASIBLE = "infeasible"
    UNBOUNDED = "unbounded"
    LIMIT = "limit"  # a limit was reached before any solution was found
    ERROR = "error"

    @property
    def has_solution(self) -> bool:
        """True for :attr:`OPTIMAL` and :attr:`FEASIBLE`."""
        return self in (MilpStatus.OPTIMAL, MilpStatus.FEASIBLE)


@dataclass(frozen=True, eq=False)
class MilpResult:
    """The outcome of a solve, from any back-end.

    Parameters
    ----------
    status : MilpStatus
        How the solve ended.
    x : (n,) float array or None
        The solution, when ``status.has_solution``.
    objective : float or None
        Its objective value (offset included).
    solve_seconds : float
        Wall-clock seconds of the solve (LP relaxation included).
    message : str
        The solver's own status text.
    mip_gap : float, optional
        The relative gap of a MILP solution.
    nodes : int, optional
        Branch-and-bound nodes.
    backend : {"highs", "scipy"}
        The back-end that solved it.
    method : {"lp", "milp", "qp"}
        "lp" when the LP relaxation settled it (integral or infeasible).
    lp_seconds : float, optional
        Seconds of the LP relaxation, when one was solved first.
    bound : float, optional
        A proven lower bound on the optimum (minimisation), when the solver has one.
    """

    status: MilpStatus
    x: FloatArray | None
    objective: float | None
    solve_seconds: float
    message: str = ""
    mip_gap: float | None = None
    nodes: int | None = None
    backend: Backend = "highs"
    #: "lp" when the LP relaxation settled it (integral or infeasible), else "milp"
    method: Method = "milp"
    lp_seconds: float | None = None
    #: a proven lower bound on the optimum (minimisation), when the solver has one
    bound: float | None = None
