"""The result of a planner: a status and, when there is a plan, markings, firings and runs."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["Plan", "PlanStatus", "Attempt"]


class PlanStatus(enum.Enum):
    OPTIMAL = "optimal"  # optimal for its horizon k (within the MIP gap)
    FEASIBLE = "feasible"  # a plan, but a limit stopped the proof of optimality
    INFEASIBLE = "infeasible"  # no plan satisfies the mission (within the stated horizon)
    LIMIT = "limit"  # a time or size limit was reached before any plan was found

    @property
    def has_plan(self) -> bool:
        return self in (PlanStatus.OPTIMAL, PlanStatus.FEASIBLE)


@dataclass(frozen=True)
class Attempt:
    """One solve of the automatic horizon search."""

    k: int
    status: str
    seconds: float
    objective: float | None = None


@dataclass(frozen=True, eq=False)
class Plan:
    status: PlanStatus
    message: str
    method: str
    k: int | None = None
    #: (k+1, P) token counts m_0 .. m_k
    markings: np.ndarray | None = None
    #: (k, T) firing counts sigma_1 .. sigma_k
    firings: np.ndarray | None = None
    #: (N, k+1) the cell of every robot at every marking
    runs: np.ndarray | None = None
    objective: float | None = None
    stats: dict[str, Any] = field(default_factory=dict)
    attempts: tuple[Attempt, ...] = ()

    @property
    def has_plan(self) -> bool:
        return self.status.has_plan and self.runs is not None
