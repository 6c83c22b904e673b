"""The whole road for a Boolean mission: scenario -> cells -> net -> MILP -> runs -> paths -> check.

:func:`plan_mission` is what the command line calls.  A plan is reported as found only after the
independent verifier (:mod:`petriplan.verify`) has accepted its continuous paths.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

from petriplan.errors import InputError, InternalError
from petriplan.geometry import Decomposition, decompose
from petriplan.paths.optimize import check_objective, smooth_trajectories
from petriplan.paths.trajectories import Trajectory
from petriplan.petri.team import TeamModel, team_model
from petriplan.planners.boolean import BooleanOptions, plan_boolean
from petriplan.planners.plan import Plan
from petriplan.scenario import Scenario
from petriplan.spec.boolean import Formula, format_formula
from petriplan.verify import Verdict, verify_paths

__all__ = ["MissionResult", "plan_mission", "planning_scenario", "resolve_spec"]


@dataclass(frozen=True, eq=False)
class MissionResult:
    scenario: Scenario
    decomposition: Decomposition
    model: TeamModel
    spec: Formula
    plan: Plan
    paths: tuple | None
    verdict: Verdict | None
    timings: dict
    #: the paths with the plan step of every waypoint (for time laws)
    trajectories: tuple[Trajectory, ...] | None = None

    @property
    def spec_text(self) -> str:
        return format_formula(self.spec)


def resolve_spec(scenario: Scenario, spec: str | Formula | None, source: str = "--spec") -> Formula:
    """The mission to plan: ``spec`` if given (text is parsed against the scenario's regions),
    otherwise the scenario's own."""
    if spec is None:
        return scenario.parse_spec()
    if isinstance(spec, Formula):
        return spec
    return scenario.parse_spec(spec, source=source)


def planning_scenario(scenario, radius: float | None = None):
    """``(scenario, planning, margin)``: the scenario (in 3D with ``robot_radius`` replaced by
    ``radius`` when given), the scenario to decompose (2D: obstacles grown and walls moved in by
    the radius, :meth:`~petriplan.scenario.Scenario.for_planning`; 3D: the scenario, whose
    decomposition keeps the drones' radius itself) and the radius that waypoints keep from the
    ends of the edges they cross."""
    if scenario.dim == 3:
        if radius is not None:
            scenario = dataclasses.replace(scenario, robot_radius=float(radius))
        return scenario, scenario, scenario.robot_radius
    margin = scenario.robot_radius if radius is None else float(radius)
    return scenario, scenario.for_planning(radius), margin


def plan_mission(
    scenario: Scenario,
    spec: str | Formula | None = None,
    *,
    decomposition: str | None = None,
    cell_size: float | None = None,
    max_cells: int | None = None,
    options: BooleanOptions | None = None,
    smooth: str = "midpoint",
    radius: float | None = None,
    collisions: str = "soft",
    hard_options=None,
) -> MissionResult:
    """Plan ``scenario`` for ``spec`` and verify the plan on the geometry.

    ``radius`` (default: the scenario's ``robot_radius``) grows the obstacles and shrinks the
    workspace for planning (2D; in 3D it replaces the drones' ``robot_radius``), and keeps the
    waypoints that far from the ends of the edges (faces) they cross.  ``smooth`` is the
    waypoint objective (:mod:`petriplan.paths.optimize`: ``midpoint``, ``l1``, ``l2sq``,
    ``linf`` or ``euclid``), applied before verification; every waypoint keeps its plan step.
    ``collisions="hard"`` plans with at most one robot per cell at every step and no swaps
    (:func:`petriplan.planners.hard.plan_boolean_hard`, options ``hard_options``); ``"soft"``
    is the seed's congestion term (``options``).
    """
    check_objective(smooth)
    if collisions not in ("soft", "hard"):
        raise InputError(
            f"collisions must be 'soft' or 'hard', not {collisions!r}", field="collisions"
        )
    formula = resolve_spec(scenario, spec)
    t0 = time.perf_counter()
    scenario, planning, margin = planning_scenario(scenario, radius)
    dec = decompose(planning, decomposition, cell_size=cell_size, max_cells=max_cells)
    if margin > 0 and scenario.dim == 2:
        dec = dataclasses.replace(dec, parameters={**dec.parameters, "robot_radius": margin})
    t1 = time.perf_counter()
    model = team_model(dec, scenario.robots, source=scenario.source)
    t2 = time.perf_counter()
    if collisions == "hard":
        from petriplan.planners.hard import HardOptions, plan_boolean_hard

        if hard_options is None:
            solver = options.solver if options is not None else None
            hard_options = HardOptions() if solver is None else HardOptions(solver=solver)
        plan = plan_boolean_hard(model, formula, hard_options)
    else:
        plan = plan_boolean(model, formula, options)
    t3 = time.perf_counter()
    paths = verdict = trajectories = None
    smooth_seconds = 0.0
    if plan.has_plan:
        ts = time.perf_counter()
        trajectories = smooth_trajectories(dec, plan.runs, scenario.robots, smooth, margin=margin)
        smooth_seconds = time.perf_counter() - ts
        paths = tuple(t.points for t in trajectories)
        verdict = verify_paths(scenario, formula, paths)
        if not verdict.ok:
            raise InternalError(
                "the planner produced a plan that fails verification: "
                + "; ".join(verdict.problems)
            )
    t4 = time.perf_counter()
    timings = {
        "decompose_seconds": t1 - t0,
        "model_seconds": t2 - t1,
        "plan_seconds": t3 - t2,
        "smooth_seconds": smooth_seconds,
        "verify_seconds": t4 - t3 - smooth_seconds,
    }
    return MissionResult(scenario, dec, model, formula, plan, paths, verdict, timings, trajectories)
