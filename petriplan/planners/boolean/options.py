"""The options of the soft-collision Boolean planner, and the formulations of its MILP.

:class:`BooleanOptions` holds every default of :func:`~petriplan.planners.boolean.plan_boolean`
(the weights ``lam`` and ``mu`` among them: the MILP builders of
:mod:`~petriplan.planners.boolean.milp` and :mod:`~petriplan.planners.boolean.hard` read theirs
from here).  :data:`Formulation` names the ways :func:`~petriplan.planners.boolean.milp.
build_boolean_milp` writes the upper trajectory rows; it lives here, below the builder, so that
both the options and the builder can name it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal, get_args

from petriplan.errors import InputError
from petriplan.solve import SolveOptions

__all__ = [
    "AGGREGATE_BUDGET_S",
    "FORMULATIONS",
    "MAX_VARIABLES",
    "BooleanOptions",
    "Formulation",
    "check_formulation",
]

#: how the upper trajectory rows of the k-step MILP are written (see build_boolean_milp)
Formulation = Literal["crossings", "entries", "seed"]
FORMULATIONS: tuple[Formulation, ...] = get_args(Formulation)

#: time for the horizon-free relaxation (a lower bound and a fast infeasibility proof)
AGGREGATE_BUDGET_S = 3.0
#: the largest MILP an automatic search builds (a memory guard, for both Boolean planners)
MAX_VARIABLES = 3_000_000


def check_formulation(formulation: str) -> Formulation:
    """``formulation`` as a :data:`Formulation`.

    Raises
    ------
    InputError
        When it is not one of :data:`FORMULATIONS`.
    """
    for known in FORMULATIONS:
        if formulation == known:
            return known
    raise InputError(
        f"unknown formulation '{formulation}' (choose one of {', '.join(FORMULATIONS)})",
        field="formulation",
    )


@dataclass(frozen=True)
class BooleanOptions:
    """Options of :func:`~petriplan.planners.boolean.plan_boolean`.

    Parameters
    ----------
    k : int, optional
        Fixed horizon; ``None`` chooses it automatically (see
        :mod:`~petriplan.planners.boolean.planner`).
    k_max : int, optional
        Cap on the automatic horizon (default: the proven bound K*).
    lam, mu : float
        Weights of the travelled distance and of the congestion in the objective.
    solver : SolveOptions
        How every MILP is solved; its time limit bounds the whole search.
    refine : bool
        With automatic k, keep growing k while the optimum improves.
    formulation : {"crossings", "entries", "seed"}
        The upper trajectory rows (see
        :func:`~petriplan.planners.boolean.milp.build_boolean_milp`).
    refine_budget_s : float, optional
        Time for each refinement solve (default: the first plan's solve time, 0.25 .. 10 s).
    max_variables : int
        The automatic search never builds a MILP larger than this (memory guard).
    flow_first : bool
        First try to realise the horizon-free relaxation's optimum as robot walks; ``False``
        always solves the k-step MILP.
    walk_bound : bool
        Bound the relaxation's firing counts by the team size (valid for symmetric costs);
        ``False`` leaves them unbounded (for comparison, ``bench/relaxation.py``).
    relaxation_budget_s : float
        Time for each solve of the horizon-free relaxation, seconds.
    build_first : bool
        On large or coloured nets, build walks on the place graph (and improve them in their
        corridor) before any MILP on the whole net, and solve the relaxation by congestion
        levels (:mod:`~petriplan.planners.boolean.levels`); ``False`` goes straight to the
        relaxation (the planner before walks were built first; ``bench/hetero.py``).

    Raises
    ------
    InputError
        When a number is out of range or the formulation is unknown.
    """

    k: int | None = None
    k_max: int | None = None
    lam: float = 1.0
    mu: float = 1000.0
    solver: SolveOptions = field(default_factory=SolveOptions)
    refine: bool = True
    formulation: Formulation = "crossings"
    refine_budget_s: float | None = None
    max_variables: int = MAX_VARIABLES
    flow_first: bool = True
    walk_bound: bool = True
    relaxation_budget_s: float = AGGREGATE_BUDGET_S
    build_first: bool = True

    def __post_init__(self) -> None:
        for name in ("k", "k_max"):
            v = getattr(self, name)
            if v is not None and (int(v) != v or v < 1):
                raise InputError(f"`{name}` must be a whole number >= 1, not {v}", field=name)
        if not (math.isfinite(self.relaxation_budget_s) and self.relaxation_budget_s > 0):
            raise InputError(
                f"`relaxation_budget_s` must be a positive number, not {self.relaxation_budget_s}",
                field="relaxation_budget_s",
            )
        for name in ("lam", "mu"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise InputError(f"`{name}` must be a finite number >= 0, not {v}", field=name)
        check_formulation(self.formulation)
