"""The result of a planner: a status and, when there is a plan, markings, firings and runs."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, Literal, get_args

import numpy as np

__all__ = ["Plan", "PlanStatus", "Attempt", "Collisions", "COLLISIONS"]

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


@dataclass(frozen=True)
class Attempt:
    """One solve of a planner's search (plan files list them under ``stats.search``).

    Parameters
    ----------
    k : int
        The horizon (or the number of stages) solved; 0 for a horizon-free solve or a
        constructed plan.
    status : str
        How the solve ended (a :class:`~petriplan.solve.milp.MilpStatus` value, or a label such
        as ``"relaxation-optimal"`` or ``"greedy-walks"``).
    seconds : float
        Its wall-clock time.
    objective : float, optional
        Its objective, when it found a solution.
    """

    k: int
    status: str
    seconds: float
    objective: float | None = None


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
    stats : dict
        Model sizes, solve times and the search, as written to plan files.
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
    stats: dict[str, Any] = field(default_factory=dict)
    attempts: tuple[Attempt, ...] = ()

    @property
    def has_plan(self) -> bool:
        """Whether there is a plan (a status with a plan, and runs)."""
        return self.status.has_plan and self.runs is not None
