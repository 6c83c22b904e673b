"""The MITL planner's options, statistics and result (the planner is
:func:`petriplan.planners.timed.planner.plan_timed`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from petriplan.errors import InputError
from petriplan.planners.result import COLLISIONS, Collisions, Plan, PlanStats
from petriplan.solve import SolveOptions

__all__ = [
    "DEFAULT_MAX_STEPS",
    "DEFAULT_MAX_VARIABLES",
    "TimedMove",
    "TimedOptions",
    "TimedPlan",
    "TimedStats",
    "nice_step",
]

#: the default `dt` keeps the grid at most this many steps long (when the formula's intervals
#: allow it: `dt` is also at most half the shortest interval)
DEFAULT_MAX_STEPS = 100
#: the default cap on the MILP's variables
DEFAULT_MAX_VARIABLES = 2_000_000


def nice_step(x: float) -> float:
    """The largest of 1, 2, 2.5 and 5 times a power of ten that is at most ``x`` (> 0)."""
    if not (math.isfinite(x) and x > 0):
        raise InputError(f"a time step must be a positive number, not {x}", field="dt")
    e = math.floor(math.log10(x))
    for m in (5.0, 2.5, 2.0, 1.0):
        v = m * 10.0**e
        if v <= x * (1 + 1e-12):
            return v
    return 10.0 ** (e - 1) * 5.0


@dataclass(frozen=True)
class TimedOptions:
    """Options of :func:`~petriplan.planners.timed.planner.plan_timed`.

    Parameters
    ----------
    dt_s : float, optional
        The grid's time step in seconds (default: at most half the shortest interval of the
        formula and at most the horizon / :data:`DEFAULT_MAX_STEPS`, rounded down to 1, 2,
        2.5 or 5 times a power of ten).
    horizon_s : float, optional
        The grid's length in seconds, after which every robot waits forever (default: the
        formula's horizon, unbounded intervals counted from their start, plus the longest time
        any robot needs on the grid to reach a cell it may enter).
    lam : float
        Weight of the travelled distance (a small weight on the arrival times breaks ties).
    collisions : {"soft", "hard"}
        Hard: at most one robot per closed cell in every unit interval of the grid, and no
        two robots cross one edge in opposite directions at the same instant.
    time_limit_s : float, optional
        Wall-clock limit of the solve.
    max_variables : int
        Never build a MILP of more variables (a larger one is a limit).
    solver : SolveOptions, optional
        The solver's options (its time limit is replaced by ``time_limit_s`` when given).

    Raises
    ------
    InputError
        For a value out of range.
    """

    dt_s: float | None = None
    horizon_s: float | None = None
    lam: float = 1.0
    collisions: Collisions = "soft"
    time_limit_s: float | None = None
    max_variables: int = DEFAULT_MAX_VARIABLES
    solver: SolveOptions | None = None

    def __post_init__(self) -> None:
        for name, v in (("dt", self.dt_s), ("horizon", self.horizon_s)):
            if v is not None and not (math.isfinite(v) and v > 0):
                raise InputError(f"`{name}` must be a positive number of seconds, not {v}")
        if not (math.isfinite(self.lam) and self.lam >= 0):
            raise InputError(f"`lam` must be a number >= 0, not {self.lam}", field="lam")
        if self.collisions not in COLLISIONS:
            raise InputError(
                f"unknown collision mode '{self.collisions}' (choose soft or hard)",
                field="collisions",
            )
        if self.time_limit_s is not None and not self.time_limit_s > 0:
            raise InputError(
                f"`time_limit` must be positive, not {self.time_limit_s}", field="time_limit"
            )
        mv = self.max_variables
        if isinstance(mv, bool) or not isinstance(mv, int) or mv < 1:
            raise InputError(
                f"`max_variables` must be a whole number >= 1, not {mv!r}", field="max_variables"
            )


@dataclass(frozen=True, kw_only=True)
class TimedStats(PlanStats):
    """The MITL planner's statistics (plan files write them under ``stats``).

    Parameters
    ----------
    dt_s : float, optional
        The grid's step (seconds).
    horizon_s : float, optional
        The grid's length (seconds); ``steps`` = horizon / dt.
    steps : int, optional
        The grid's number of steps.
    robot_classes : int, optional
        Robots told apart by the model (speed, allowed cells, named in the formula).
    arcs : int, optional
        Moves and waits of the network, per step (all classes).
    subformulas : int, optional
        Distinct subformulas of the formula's negation normal form.
    """

    dt_s: float | None = None
    horizon_s: float | None = None
    steps: int | None = None
    robot_classes: int | None = None
    arcs: int | None = None
    subformulas: int | None = None


@dataclass(frozen=True)
class TimedMove:
    """One move of a robot on the grid: from ``src`` to ``dst`` (cells) through the midpoint
    of their shared edge (face), starting at step ``start``, at the midpoint after ``n1``
    steps, at the next centroid after ``n1 + n2``."""

    start: int
    src: int
    dst: int
    n1: int
    n2: int

    @property
    def end(self) -> int:
        return self.start + self.n1 + self.n2


@dataclass(frozen=True, eq=False)
class TimedPlan(Plan):
    """A MITL plan (:class:`~petriplan.planners.result.Plan` plus the timed motion).

    ``runs`` is (N, steps + 1): the cell every robot is in during every unit interval of the
    grid (the last: from the end on).  ``k`` is the number of steps.

    Attributes
    ----------
    dt_s, horizon_s : float
        The grid.
    moves : tuple of tuple of TimedMove
        Per robot, its moves in order.
    start_steps : tuple of int
        Per robot, the steps of its start leg (start point to its cell's centroid).
    timed : tuple of arrays
        Per robot, rows ``[t, x, y(, z)]`` (seconds; the robot stays at its last point).
    waypoints : tuple of arrays
        Per robot, the points of ``timed`` without the repeated ones (waits).
    waypoint_steps : tuple of arrays
        The grid step of every waypoint.
    fastest : dict
        Atom -> its fastest arrival (seconds) for the top-level deadlines checked.
    """

    dt_s: float = 0.0
    horizon_s: float = 0.0
    moves: tuple[tuple[TimedMove, ...], ...] = ()
    start_steps: tuple[int, ...] = ()
    timed: tuple[np.ndarray, ...] = ()
    waypoints: tuple[np.ndarray, ...] = ()
    waypoint_steps: tuple[np.ndarray, ...] = ()
    fastest: dict[str, float] = field(default_factory=dict)
