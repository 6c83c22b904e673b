"""Branching-time missions: Kripke structures, the CTL / CTL* model checker and the team's
Kripke structure (docs/ctl.md)."""

from petriplan.planners.branching.checker import Evidence, Labelling, any_run, check
from petriplan.planners.branching.kripke import Graph, Kripke, Lasso, kripke_from_edges
from petriplan.planners.branching.star import PathProduct, path_product

__all__ = [
    "Evidence",
    "Graph",
    "Kripke",
    "Labelling",
    "Lasso",
    "PathProduct",
    "any_run",
    "check",
    "kripke_from_edges",
    "path_product",
]
