"""The horizon-free relaxation solved level by level of congestion, from a known plan.

The relaxation's objective ``lam * w' sigma + mu * b`` has a min-max term: ``b`` is the largest
number of entries into one cell.  Its LP relaxation spreads fractions of robots over the map to
lower ``b`` and is weak and degenerate; on a coloured net of a thousand cells and a dozen token
classes HiGHS can spend minutes at the root.  With ``b`` *fixed* at a whole number B the problem
is a capacitated flow problem (every cell entered at most B times) whose LP is nearly integral,
solved in seconds.  Since ``b`` is integral in every plan, the relaxation's optimum is

    min over B = 0, 1, 2, ... of  mu * B + D(B),

with D(B) the least ``lam``-weighted distance of the plans whose cells are entered at most B
times; D never grows with B and feasibility is monotone in B.  From a plan of congestion B0
(walks built on the place graph, :mod:`petriplan.planners.boolean.greedy`):

1. **down**: solve at B0 - 1, B0 - 2, ... until a level is infeasible (proven) or 0 is reached;
   the last feasible level B* is the least congestion of any plan;
2. **up**: levels above B* can only win when ``mu * B`` is below the best objective so far (D is
   at least 0): solve them while it is.

When every solve ends optimal or infeasible the best level's optimum is the relaxation's
optimum, a lower bound for every horizon, and its walks (realised as in
:func:`petriplan.planners.boolean.relax.solve_relaxation`) are then the optimal plan.  A limit
leaves no proof: the best solution found is returned as a feasible one.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np

from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.milp import BooleanLayout
from petriplan.planners.boolean.relax import Walks, solve_relaxation
from petriplan.solve import MilpProblem, MilpResult, MilpStatus, SolveOptions
from petriplan.spec.boolean import Formula

__all__ = ["Level", "LevelsOutcome", "solve_by_levels", "with_congestion"]


def with_congestion(problem: MilpProblem, column: int, b: int) -> MilpProblem:
    """``problem`` with its congestion column fixed at ``b``."""
    lower, upper = problem.col_lower.copy(), problem.col_upper.copy()
    lower[column] = upper[column] = float(b)
    return replace(problem, col_lower=lower, col_upper=upper)


@dataclass(frozen=True, eq=False)
class Level:
    """One level solved: its congestion, the solve and its walks (when realised)."""

    b: int
    result: MilpResult
    walks: Walks | None


@dataclass(frozen=True, eq=False)
class LevelsOutcome:
    """The levels solved, in order, and what they prove.

    ``best`` is the level of least objective with a solution; ``proven`` says every level that
    could beat it was solved to optimality or proven infeasible (then ``best``'s optimum is the
    relaxation's); ``problem`` is the relaxation as last extended (reachability flows).
    """

    levels: tuple[Level, ...]
    best: Level | None
    proven: bool
    problem: MilpProblem
    seconds: float
    #: the congestion's weight (for the bound)
    mu: float

    @property
    def lower_bound(self) -> float | None:
        """A lower bound on the relaxation's optimum from the levels solved: a level proven
        infeasible proves every level below it infeasible; a level solved gives its bound (at
        least ``mu`` times its congestion); the first level above those solved costs at least
        ``mu`` times its congestion.  ``None`` when no level was solved."""
        if not self.levels:
            return None
        infeasible = [lv.b for lv in self.levels if lv.result.status == MilpStatus.INFEASIBLE]
        floor = max(infeasible, default=-1)
        above = [lv for lv in self.levels if lv.b > floor]
        solved = {lv.b for lv in above}
        first_unsolved = floor + 1
        while first_unsolved in solved:
            first_unsolved += 1
        bounds = [self.mu * first_unsolved]
        for lv in above:
            res = lv.result
            if res.status == MilpStatus.OPTIMAL and res.objective is not None:
                bounds.append(res.objective)
            elif res.bound is not None:
                bounds.append(max(res.bound, self.mu * lv.b))
            else:
                bounds.append(self.mu * lv.b)
        return min(bounds)

    @property
    def result(self) -> MilpResult:
        """The outcome as one relaxation solve: the best level's solution, optimal when
        proven (with its objective as the bound), infeasible when every level was."""
        if self.best is None:
            infeasible = self.proven and all(
                lv.result.status == MilpStatus.INFEASIBLE for lv in self.levels
            )
            status = MilpStatus.INFEASIBLE if infeasible else MilpStatus.LIMIT
            return MilpResult(status, None, None, self.seconds, "congestion levels")
        res = self.best.result
        status = MilpStatus.OPTIMAL if self.proven else MilpStatus.FEASIBLE
        bound = res.objective if self.proven else None
        return replace(res, status=status, bound=bound, solve_seconds=self.seconds)


class _Solver:
    """Solves one level at a time within a deadline, keeping the relaxation's extensions."""

    def __init__(
        self,
        model: TeamModel,
        spec: Formula,
        problem: MilpProblem,
        layout: BooleanLayout,
        opts: SolveOptions,
        k_fixed: int | None,
        forbidden: np.ndarray | None,
        deadline: float | None,
    ):
        self.model, self.spec, self.problem, self.layout = model, spec, problem, layout
        self.opts, self.k_fixed, self.forbidden, self.deadline = opts, k_fixed, forbidden, deadline
        self.levels: list[Level] = []

    def left(self) -> float | None:
        return None if self.deadline is None else self.deadline - time.perf_counter()

    def solve(self, b: int) -> Level | None:
        """The level ``b`` solved (``None`` when no time is left)."""
        left = self.left()
        if left is not None and left <= 0.05:
            return None
        opts = replace(
            self.opts, label=f"relaxation at congestion {b}", time_limit_s=left, lp_first=True
        )
        fixed = with_congestion(self.problem, self.layout.b, b)
        res, extended, walks = solve_relaxation(
            self.model, self.spec, fixed, self.layout, opts, True, self.k_fixed, self.forbidden
        )
        if extended is not fixed:  # reachability flows were added: keep them for every level
            lower, upper = extended.col_lower.copy(), extended.col_upper.copy()
            lower[self.layout.b], upper[self.layout.b] = 0.0, np.inf
            self.problem = replace(extended, col_lower=lower, col_upper=upper)
        level = Level(b, res, walks)
        self.levels.append(level)
        return level


def solve_by_levels(
    model: TeamModel,
    spec: Formula,
    problem: MilpProblem,
    layout: BooleanLayout,
    opts: SolveOptions,
    *,
    start: int,
    mu: float,
    k_fixed: int | None = None,
    forbidden: np.ndarray | None = None,
) -> LevelsOutcome:
    """Solve the horizon-free relaxation ``problem`` level by level of congestion (see the
    module), from a plan whose congestion is ``start``.

    Parameters
    ----------
    model, spec : TeamModel, Formula
        The net and the mission on it.
    problem, layout : MilpProblem, BooleanLayout
        The relaxation (``build_boolean_milp(..., aggregate=True)``) and its columns.
    opts : SolveOptions
        Its time limit bounds all levels together.
    start : int
        The congestion of a known plan (the levels start below it).
    mu : float
        The congestion's weight in the objective.
    k_fixed, forbidden
        As for :func:`~petriplan.planners.boolean.relax.solve_relaxation`.
    """
    t0 = time.perf_counter()
    deadline = None if opts.time_limit_s is None else t0 + opts.time_limit_s
    run = _Solver(model, spec, problem, layout, opts, k_fixed, forbidden, deadline)
    solved: dict[int, Level] = {}
    proven = True
    least = start  # the least level known feasible (the start plan's)
    while least >= 1:  # down, while feasible
        level = run.solve(least - 1)
        if level is None or not _settled(level):
            proven = False
            break
        if level.result.status == MilpStatus.INFEASIBLE:
            break
        solved[least - 1] = level
        least -= 1
    best = _best(solved)
    b = least
    # up from the least feasible level: a level above can win only while mu * b is below the
    # best objective (its distance is at least 0)
    while proven and (best is None or mu * b < (best.result.objective or 0.0) - 1e-9):
        if b not in solved:
            level = run.solve(b)
            if level is None or not _settled(level):
                proven = False
                break
            if level.result.status == MilpStatus.INFEASIBLE and b >= start:
                proven = False  # the start plan's own level: only a limit can get here
                break
            solved[b] = level
            best = _best(solved)
        b += 1
    seconds = time.perf_counter() - t0
    return LevelsOutcome(
        tuple(run.levels), best, proven and best is not None, run.problem, seconds, mu
    )


def _settled(level: Level) -> bool:
    """Whether the level's solve is a proof: optimal or infeasible."""
    return level.result.status in (MilpStatus.OPTIMAL, MilpStatus.INFEASIBLE)


def _best(solved: dict[int, Level]) -> Level | None:
    """The solved level of least objective."""
    have = [lv for lv in solved.values() if lv.result.objective is not None]
    return min(have, key=lambda lv: lv.result.objective or 0.0, default=None)
