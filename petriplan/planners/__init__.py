"""Planners: from a team model and a specification to a :class:`~petriplan.planners.plan.Plan`."""

from petriplan.planners.boolean import BooleanOptions, plan_boolean
from petriplan.planners.plan import Attempt, Plan, PlanStatus

__all__ = ["Attempt", "BooleanOptions", "Plan", "PlanStatus", "plan_boolean"]
