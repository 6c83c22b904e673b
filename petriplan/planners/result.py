"""The result of a planner: a status and, when there is a plan, markings, firings and runs."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, Literal, get_args

import numpy as np

from petriplan.solve.problem import MilpSize, MilpStatus

__all__ = [
    "COLLISIONS",
    "Attempt",
    "AttemptKind",
    "AttemptStatus",
    "Collisions",
    "NetSize",
    "Plan",
    "PlanMetrics",
    "PlanStats",
    "PlanStatus",
    "flat",
    "renamed",
]

#: how robots may share cells, for every planner: "soft" (the seed's congestion term mu b
#: discourages it) or "hard" (at most one robot a cell at every step, no swaps)
Collisions = Literal["soft", "hard"]
COLLISIONS: tuple[Collisions, ...] = get_args(Collisions)


class PlanStatus(enum.Enum):
    """How a planner ended.

    Infeasible missions and solver limits are statuses, never exceptions: ``OPTIMAL`` (optimal
    for its horizon k, within the MIP gap), ``FEASIBLE`` (a plan, but a limit stopped the proof
    of optimality), ``INFEASIBLE`` (no plan satisfies the mission, within the stated horizon) and
    ``LIMIT`` (a time or size limit was reached before any plan was found).
    """

    OPTIMAL = "optimal"
    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    LIMIT = "limit"

    @property
    def has_plan(self) -> bool:
        """Whether a planner with this status returns a plan."""
        return self in (PlanStatus.OPTIMAL, PlanStatus.FEASIBLE)


class AttemptKind(enum.Enum):
    """What one solve of a planner's search was.

    ``HORIZON`` is a k-step MILP (an s-stage one for the hard planners); the others are the
    horizon-free relaxation (bounded by the walks' lengths or not), the LTL planner's quotient
    (one token) product, the stage search over automaton paths, walks built on the cell
    graph without a solver, the relaxation restricted to those walks' corridor, and the
    relaxation at one fixed congestion.
    """

    HORIZON = "horizon"
    RELAXATION = "relaxation"
    RELAXATION_UNBOUNDED = "relaxation-unbounded"
    QUOTIENT = "quotient"
    STAGES = "stages"
    GREEDY = "greedy"
    #: the horizon-free relaxation restricted to the corridor of built walks
    CORRIDOR = "corridor"
    #: the horizon-free relaxation with its congestion fixed at one level
    LEVEL = "level"


class AttemptStatus(enum.Enum):
    """How one solve of a search ended: a solver's ending (the values of
    :class:`~petriplan.solve.MilpStatus`) or the outcome of a step without a solver."""

    OPTIMAL = "optimal"
    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    UNBOUNDED = "unbounded"
    LIMIT = "limit"
    ERROR = "error"
    #: the stage search found a plan / found none
    FOUND = "found"
    NONE = "none"
    #: walks were built (greedy) / the relaxation's walks need more steps than ``k_max``
    WALKS = "walks"
    WALKS_EXCEED_K_MAX = "walks-exceed-k-max"

    @classmethod
    def of(cls, status: MilpStatus | PlanStatus) -> AttemptStatus:
        """The attempt status of a solver's (or a nested planner's) ending."""
        return cls(status.value)


@dataclass(frozen=True)
class Attempt:
    """One solve of a planner's search (plan files list them under ``stats.search``).

    Parameters
    ----------
    k : int
        The horizon (or the number of stages) solved; 0 for a horizon-free solve or a
        constructed plan.
    status : AttemptStatus
        How the solve ended.
    seconds : float
        Its wall-clock time.
    objective : float, optional
        Its objective, when it found a solution.
    kind : AttemptKind
        What was solved (default: a k-step MILP).
    """

    k: int
    status: AttemptStatus
    seconds: float
    objective: float | None = None
    kind: AttemptKind = AttemptKind.HORIZON

    @property
    def label(self) -> str:
        """How plan files write the attempt's ``status``: ``"optimal"`` for a k-step MILP,
        ``"relaxation-optimal"``, ``"greedy-walks"``, ``"stages-found"``, ..."""
        if self.kind is AttemptKind.HORIZON:
            return self.status.value
        return f"{self.kind.value}-{self.status.value}"


# --------------------------------------------------------------------------------------------
# Statistics.  Plan files write them as one flat object (``stats``): a field whose value is
# None is left out, a block marked with :func:`flat` has its fields written in its parent's
# place, and :func:`renamed` gives a field's key when it is not a Python name
# (:func:`petriplan.io.plan_json.stats_document` is the writer).

#: field metadata: the block's fields are written in its parent's place
FLATTEN = "petriplan.flatten"
#: field metadata: the key plan files write instead of the field's name
KEY = "petriplan.key"


def flat() -> Any:
    """A block (a dataclass, or None) whose fields plan files write in its parent's place."""
    return field(default=None, metadata={FLATTEN: True})


def renamed(key: str) -> Any:
    """A field (default None) that plan files write under ``key``."""
    return field(default=None, metadata={KEY: key})


@dataclass(frozen=True)
class NetSize:
    """The team net a plan was made on: places (cells), transitions (moves), robots (tokens)
    and, for missions over regions, the regions; for a coloured net (robots told apart) also
    the cells its places copy and its token classes."""

    places: int
    transitions: int
    robots: int
    regions: int | None = None
    cells: int | None = None
    token_classes: tuple[str, ...] | None = None


@dataclass(frozen=True)
class PlanMetrics:
    """What the plan costs: its objective, the distance (sum of the fired transitions'
    weights), the moves (firings), and where it applies the congestion (most robots through
    one cell) and the makespan (unit steps)."""

    objective: float | None = None
    distance: float | None = None
    moves: int | None = None
    congestion: int | None = None
    makespan: int | None = None


@dataclass(frozen=True, kw_only=True)
class PlanStats:
    """Statistics every planner fills in as far as they apply; each planner family extends it
    (:class:`~petriplan.planners.boolean.BooleanStats`, ...).

    Parameters
    ----------
    net : NetSize, optional
        The model's size.
    milp : MilpSize, optional
        The size of the MILP that gave the plan (or the last one solved).
    k : int, optional
        The plan's horizon (steps).
    solve_seconds : float, optional
        Time in the solver for the plan's MILP (or the planner's solves).
    metrics : PlanMetrics, optional
        The plan's cost.
    solved_by : str, optional
        How the plan was obtained ("MILP", "LP relaxation (integral)", ...).
    seconds : float, optional
        The planner's whole time.
    peak_memory_mb : float, optional
        The process's peak resident memory when the planner ended.
    """

    net: NetSize | None = flat()
    milp: MilpSize | None = flat()
    k: int | None = None
    solve_seconds: float | None = None
    metrics: PlanMetrics | None = flat()
    solved_by: str | None = None
    seconds: float | None = None
    peak_memory_mb: float | None = None


@dataclass(frozen=True, eq=False)
class Plan:
    """What every planner returns.

    Parameters
    ----------
    status : PlanStatus
        How the planner ended; ``has_plan`` tells whether the arrays below are set.
    message : str
        One line for the user (options named in backquotes, see :mod:`petriplan.cli.flags`).
    method : str
        The planner that made it (``"boolean-milp"``, ``"boolean-hard-stages"``, ...).
    k : int, optional
        The number of steps of the plan.
    markings : (k+1, P) int array, optional
        Token counts ``m_0 .. m_k``.
    firings : (k, T) int array, optional
        Firing counts ``sigma_1 .. sigma_k``.
    runs : (N, k+1) int array, optional
        The cell of every robot at every marking.
    objective : float, optional
        The objective of the plan.
    stats : PlanStats
        Model sizes, solve times and the search (a planner family's subclass), as written to
        plan files.
    attempts : tuple of Attempt
        Every solve of the search, in order.
    """

    status: PlanStatus
    message: str
    method: str
    k: int | None = None
    markings: np.ndarray | None = None
    firings: np.ndarray | None = None
    runs: np.ndarray | None = None
    objective: float | None = None
    stats: PlanStats = field(default_factory=PlanStats)
    attempts: tuple[Attempt, ...] = ()

    @property
    def has_plan(self) -> bool:
        """Whether there is a plan (a status with a plan, and runs)."""
        return self.status.has_plan and self.runs is not None
