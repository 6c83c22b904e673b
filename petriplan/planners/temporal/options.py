"""The Petri-net LTL planner's options and their choices (the planner is
:func:`petriplan.planners.temporal.petri.plan_ltl_petri`; its methods
:mod:`~petriplan.planners.temporal.stages` and :mod:`~petriplan.planners.temporal.composed` read
these options too)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal, get_args

from petriplan.errors import InputError
from petriplan.planners.result import COLLISIONS, Collisions
from petriplan.planners.temporal.common import SUFFIXES, Suffix
from petriplan.planners.temporal.stages import StageBudget
from petriplan.solve import SolveOptions

__all__ = ["LtlPetriOptions", "Collisions", "COLLISIONS", "Method", "METHODS"]

#: "auto": stage MILPs first, then the quotient check, then the composed MILP; or one alone
Method = Literal["auto", "stages", "composed"]
METHODS: tuple[Method, ...] = get_args(Method)


@dataclass(frozen=True)
class LtlPetriOptions:
    """Options of :func:`~petriplan.planners.temporal.petri.plan_ltl_petri`.

    Parameters
    ----------
    k : int, optional
        Fixed horizon (steps; for a lasso, of the prefix and of the cycle each); None: search.
    k_max : int, optional
        Cap on the automatic horizon (default: (automaton states + 1) x the hop diameter).
    lam, mu : float
        Weights of the travelled distance and of the congestion.
    collisions : {"soft", "hard"}
        Soft: the congestion cost ``mu b``; hard: at most one robot per cell, no swaps.
    suffix : {"auto", "never", "always"}
        "auto": stop if possible, else (formulas that are not co-safe) a suffix cycle;
        "never": stop only; "always": a suffix cycle.
    solver : SolveOptions
        The MILP solver's options.
    refine : bool
        Keep growing k while the optimum improves.
    max_variables : int
        Never build a MILP larger than this.
    method : {"auto", "stages", "composed"}
        "auto": stage MILPs along automaton runs first (fast, soft collisions), then the
        quotient check, then the composed k-step MILP; "stages" or "composed" alone.
    stages : StageBudget
        The stage search's budget.
    time_limit_s : float, optional
        Wall-clock cap of the whole planner (None: no cap).
    quotient_max_states, quotient_max_memory_mb, quotient_time_limit_s
        Caps of the quotient check.

    Raises
    ------
    InputError
        For a value out of range or an unknown choice.
    """

    k: int | None = None
    k_max: int | None = None
    lam: float = 1.0
    mu: float = 1000.0
    collisions: Collisions = "soft"
    suffix: Suffix = "auto"
    solver: SolveOptions = field(default_factory=SolveOptions)
    refine: bool = True
    max_variables: int = 2_000_000
    method: Method = "auto"
    stages: StageBudget = field(default_factory=StageBudget)
    time_limit_s: float | None = 300.0
    quotient_max_states: int = 2_000_000
    quotient_max_memory_mb: float = 1024.0
    quotient_time_limit_s: float = 60.0

    def __post_init__(self) -> None:
        for name in ("k", "k_max"):
            v = getattr(self, name)
            if v is not None and (int(v) != v or v < 1):
                raise InputError(f"`{name}` must be a whole number >= 1, not {v}", field=name)
        for name in ("lam", "mu"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise InputError(f"`{name}` must be a finite number >= 0, not {v}", field=name)
        if self.collisions not in COLLISIONS:
            raise InputError(
                f"unknown collision mode '{self.collisions}' (choose soft or hard)",
                field="collisions",
            )
        if self.method not in METHODS:
            raise InputError(
                f"unknown method '{self.method}' (choose auto, stages or composed)",
                field="method",
            )
        if self.suffix not in SUFFIXES:
            raise InputError(
                f"unknown suffix mode '{self.suffix}' (choose auto, never or always)",
                field="suffix",
            )
