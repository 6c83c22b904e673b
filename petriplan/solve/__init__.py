"""Sparse MILP container and solver back-ends (HiGHS via highspy; scipy.optimize.milp)."""

from petriplan.solve.milp import BACKENDS, MilpProblem, MilpResult, MilpStatus, SolveOptions, solve

__all__ = ["BACKENDS", "MilpProblem", "MilpResult", "MilpStatus", "SolveOptions", "solve"]
