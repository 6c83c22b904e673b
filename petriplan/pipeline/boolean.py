"""The whole road for a Boolean mission: scenario -> cells -> net -> MILP -> runs -> paths -> check.

:func:`plan_mission` is what the command line calls.  A plan is reported as found only after the
independent verifier (:mod:`petriplan.verify`) has accepted its continuous paths.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np
import shapely

from petriplan.errors import InputError, InternalError, ScenarioError
from petriplan.geometry import CellComplex, decompose
from petriplan.paths.ends import clear_sets, end_points, is_idle
from petriplan.paths.optimize import check_objective, smooth_trajectories
from petriplan.paths.trajectories import Trajectory
from petriplan.petri.colours import ColouredTeam, coloured_team
from petriplan.petri.team import TeamModel
from petriplan.pipeline.stages import stage
from petriplan.planners.boolean import (
    BooleanOptions,
    HardOptions,
    plan_boolean,
    plan_boolean_hard,
)
from petriplan.planners.result import COLLISIONS, Collisions, Plan
from petriplan.scenario import AnyScenario, Scenario, Scenario3D
from petriplan.spec.automata import Automaton
from petriplan.spec.boolean import (
    And,
    Count,
    Final,
    Formula,
    Iff,
    Implies,
    Not,
    Or,
    Visit,
    atoms,
    format_formula,
)
from petriplan.verify import Verdict, verify_paths

__all__ = [
    "MissionResult",
    "mission_task_automata",
    "plan_mission",
    "task_automata",
    "with_tasks_said",
    "planning_scenario",
    "resolve_spec",
    "path_statistics",
    "body_constraints",
    "body_planning",
]


#: a plan of any planner (its message is extended the same way)
AnyPlan = TypeVar("AnyPlan", bound=Plan)


@dataclass(frozen=True, eq=False)
class MissionResult:
    """A Boolean mission planned and verified (:func:`plan_mission`).

    Parameters
    ----------
    scenario : Scenario or Scenario3D
        The scenario (in 3D with the radius the caller asked for).
    decomposition : CellComplex
        Its cells (of the planning scenario: obstacles grown by the radius in 2D).
    model : TeamModel
        The team net.
    spec : Formula
        The user's mission.
    plan : Plan
        The planner's result.
    paths : tuple of (L, d) float arrays, optional
        Every robot's waypoints, when there is a plan.
    verdict : Verdict, optional
        The independent verifier's judgement of the paths.
    timings : dict
        Seconds of every stage (``decompose_seconds``, ``model_seconds``, ...).
    trajectories : tuple of Trajectory, optional
        The paths with the plan step of every waypoint (for time laws).
    path_stats : dict, optional
        The paths' lengths against the plan's distance (:func:`path_statistics`).
    automata : mapping
        The robots' own tasks (robot name -> its automaton), planned with the mission;
        ``tasks`` gives them as written.
    """

    scenario: AnyScenario
    decomposition: CellComplex
    model: TeamModel
    spec: Formula
    plan: Plan
    paths: tuple[np.ndarray, ...] | None
    verdict: Verdict | None
    timings: dict[str, float]
    trajectories: tuple[Trajectory, ...] | None = None
    path_stats: dict[str, Any] | None = None
    automata: Mapping[str, Automaton] = dataclasses.field(default_factory=dict)

    @property
    def tasks(self) -> dict[str, str]:
        """The robots' own tasks as written (robot name -> task)."""
        return {name: aut.source for name, aut in self.automata.items()}

    @property
    def spec_text(self) -> str:
        """The user's mission as text."""
        return format_formula(self.spec)


def resolve_spec(
    scenario: AnyScenario, spec: str | Formula | None, source: str = "spec"
) -> Formula:
    """The mission to plan: ``spec`` if given (text is parsed against the scenario's regions),
    otherwise the scenario's own."""
    if spec is None:
        return scenario.parse_spec()
    if isinstance(spec, Formula):
        return spec
    return scenario.parse_spec(spec, source=source)


def planning_scenario(
    scenario: AnyScenario, radius: float | None = None
) -> tuple[AnyScenario, AnyScenario, float]:
    """The scenario to report, the one to decompose and the waypoints' margin.

    Parameters
    ----------
    scenario : Scenario or Scenario3D
        The scenario as loaded.
    radius : float, optional
        The robots' radius (default: the scenario's ``robot_radius``).

    Returns
    -------
    (scenario, planning, margin)
        The scenario (in 3D with ``robot_radius`` replaced by ``radius`` when given), the
        scenario to decompose (2D: obstacles grown and walls moved in by the radius,
        :meth:`~petriplan.scenario.Scenario.for_planning`; 3D: the scenario, whose
        decomposition keeps the drones' radius itself) and the radius that waypoints keep from
        the ends of the edges they cross.
    """
    if isinstance(scenario, Scenario3D):
        if radius is not None:
            scenario = dataclasses.replace(scenario, robot_radius=float(radius))
        return scenario, scenario, scenario.robot_radius
    margin = scenario.robot_radius if radius is None else float(radius)
    return scenario, scenario.for_planning(radius), margin


def body_constraints(
    scenario: AnyScenario, decomposition: CellComplex, runs: np.ndarray, radius: float
) -> tuple[np.ndarray, dict[Any, Any]]:
    """``(ends, clear)`` for :func:`~petriplan.paths.optimize.smooth_trajectories`: every
    robot's end point (:func:`~petriplan.paths.ends.end_points`; the bodies of the robots that
    end keep ``radius`` from the regions no robot ends in) and, in 2D with a radius, the clear
    parts of the cells (:func:`~petriplan.paths.ends.clear_sets`) that keep every body out of
    the regions the plan does not enter."""
    d = decomposition
    runs = np.asarray(runs)
    avoid_path = avoid_end = None
    if radius > 0 and isinstance(scenario, Scenario):
        cols = [list(d.region_names).index(n) for n in scenario.region_names]
        entered = d.labels[np.unique(runs)][:, cols].any(axis=0)
        final = d.labels[runs[:, -1]][:, cols].any(axis=0)
        polys = scenario.region_polygons
        avoid_path = shapely.union_all([p for p, e in zip(polys, entered, strict=True) if not e])
        avoid_end = shapely.union_all([p for p, e in zip(polys, final, strict=True) if not e])
    ends = end_points(d, runs, scenario.robots, radius=radius, avoid=avoid_end)
    clear = clear_sets(d, runs, avoid_path, radius) if avoid_path is not None else {}
    return ends, clear


def path_statistics(
    decomposition: CellComplex, runs: np.ndarray, trajectories: tuple[Trajectory, ...]
) -> dict[str, Any]:
    """The paths' total length against the plan's distance.

    The plan's distance (the transitions' costs ``w``) counts, for every move, centroid ->
    shared-edge midpoint (face centroid) -> centroid; a path runs start -> crossings -> end
    point.  For the ``midpoint`` path (with no clearance cut) each robot's length is at most its
    distance plus ``|start - first centroid| + |end - last centroid|`` (the triangle
    inequality), summed in ``start_end_offset``; the ``euclid`` path is never longer than the
    ``midpoint`` one.  A robot that never changes cell has distance, offset and length 0."""
    d = decomposition
    runs = np.asarray(runs)
    distance = offset = 0.0
    moving = 0
    for r, tr in enumerate(trajectories):
        run = runs[r]
        if is_idle(run):
            continue
        moving += 1
        for a, b in zip(run[:-1], run[1:], strict=True):
            if a == b:
                continue
            m = d.edge_midpoints[d.edge_index(int(a), int(b))]
            leg = np.linalg.norm(d.centroids[a] - m) + np.linalg.norm(m - d.centroids[b])
            distance += float(leg)
        offset += float(np.linalg.norm(tr.points[0] - d.centroids[run[0]]))
        offset += float(np.linalg.norm(tr.points[-1] - d.centroids[run[-1]]))
    length = float(sum(tr.length for tr in trajectories))
    return {
        "path_length": length,
        "plan_distance": distance,
        "start_end_offset": offset,
        "moving_robots": moving,
        "idle_robots": int(runs.shape[0]) - moving,
    }


_BODY = "~body"  # suffix of the planning regions that grow a negated region by the radius


def _grown(poly: Any, radius: float) -> Any:
    """``poly`` grown by a little more than ``radius`` (the buffer's polygon circumscribes the
    rounded one, so a point outside keeps at least ``radius``)."""
    return poly.buffer(radius / np.cos(np.pi / 16) * (1 + 1e-9), quad_segs=4)


def _polar(f: Formula, negated: set[str], positive: bool = True) -> Formula:
    """``f`` with every atom under an odd number of negations renamed to its body region
    (``Y`` -> ``Y~body``) when ``Y`` is in ``negated``; ``->`` and ``<->`` are expanded."""
    if isinstance(f, Visit | Final):
        if not positive and f.region in negated:
            return dataclasses.replace(f, region=f.region + _BODY)
        return f
    if isinstance(f, Not):
        return Not(_polar(f.arg, negated, not positive))
    if isinstance(f, And | Or):
        return type(f)(tuple(_polar(a, negated, positive) for a in f.args))
    if isinstance(f, Implies):
        return _polar(Or((Not(f.left), f.right)), negated, positive)
    if isinstance(f, Iff):
        both = And((Or((Not(f.left), f.right)), Or((Not(f.right), f.left))))
        return _polar(both, negated, positive)
    return f


def _negated_regions(f: Formula, positive: bool = True) -> set[str]:
    if isinstance(f, Count):
        return set()  # a count reads the centres (the bodies' reading is the verifier's)
    if isinstance(f, Visit | Final):
        return set() if positive else {f.region}
    if isinstance(f, Not):
        return _negated_regions(f.arg, not positive)
    if isinstance(f, And | Or):
        return set().union(*(_negated_regions(a, positive) for a in f.args))
    if isinstance(f, Implies):
        return _negated_regions(f.left, not positive) | _negated_regions(f.right, positive)
    if isinstance(f, Iff):
        return {_region(a) for a in atoms(f)}
    return set()


def body_planning(
    scenario: AnyScenario, planning: AnyScenario, formula: Formula, radius: float
) -> tuple[AnyScenario, Formula]:
    """``(planning, formula)`` for robots with a body (2D, ``radius`` > 0): every region the
    mission negates gets a planning region ``Y~body``, the region grown by the radius, and its
    negated occurrences (``!Y``, ``!final(Y)``) read it instead, so the planner keeps every
    robot's body out of ``Y`` while a visit still needs the centre inside ``Y``.  Raises
    :class:`ScenarioError` when a start's body already touches such a region (it cannot keep
    out of it)."""
    if radius <= 0 or not isinstance(scenario, Scenario) or not isinstance(planning, Scenario):
        return planning, formula
    negated = _negated_regions(formula) & set(scenario.region_names)
    if not negated:
        return planning, formula
    names, polys = list(planning.region_names), list(planning.region_polygons)
    tol = 1e-9 * scenario.scale
    for name, poly in zip(scenario.region_names, scenario.region_polygons, strict=True):
        if name not in negated:
            continue
        body = _grown(poly, radius).intersection(planning.workspace)
        inner = poly.buffer(-tol)
        for r, p in enumerate(scenario.robots):
            pt = shapely.Point(p)
            if body.intersects(pt) and not inner.intersects(pt):
                raise ScenarioError(
                    f"robot {r} starts {poly.distance(pt):.3g} from region {name}, within its "
                    f"radius {radius:g}, and the mission negates {name}: its body touches the "
                    "region before it moves; move the start or lower the radius",
                    source=scenario.source,
                    field=f"robots[{r}]",
                )
        names.append(name + _BODY)
        polys.append(body)
    planning = dataclasses.replace(
        planning, region_names=tuple(names), region_polygons=tuple(polys)
    )
    return planning, _polar(formula, negated)


def _region(atom: Formula) -> str:
    if isinstance(atom, Count):
        return atom.atom.region
    if isinstance(atom, Visit | Final):
        return atom.region
    raise InternalError(f"{atom!r} is not an atom")


def _checked_options(smooth: str, collisions: str) -> Collisions:
    """The collision mode, once ``smooth`` and ``collisions`` are known values."""
    check_objective(smooth)
    if collisions not in COLLISIONS:
        raise InputError(
            f"`collisions` must be 'soft' or 'hard', not {collisions!r}", field="collisions"
        )
    return "hard" if collisions == "hard" else "soft"


def _team(
    scenario: AnyScenario, dec: CellComplex, formula: Formula, automata: Mapping[str, Automaton]
) -> ColouredTeam:
    """The team's net for the mission (plain, or coloured when robots are told apart)."""
    return coloured_team(
        dec,
        scenario.robots,
        formula,
        names=scenario.robot_names,
        types=scenario.robot_types,
        source=scenario.source,
        tasks=automata,
    )


def with_tasks_said(plan: AnyPlan, automata: Mapping[str, Automaton]) -> AnyPlan:
    """``plan`` (Boolean or temporal) whose message also says the robots' own tasks."""
    if not automata:
        return plan
    own = "; ".join(f"{name}: {aut.source}" for name, aut in automata.items())
    return dataclasses.replace(plan, message=f"{plan.message}; the robots' own tasks: {own}")


def mission_task_automata(mission: MissionResult) -> Mapping[str, Automaton] | None:
    """The automata of the tasks a planned mission did (``None`` without tasks), to judge
    them again on flown or logged trajectories."""
    return mission.automata or None


def task_automata(
    scenario: AnyScenario, tasks: Mapping[str, str | Automaton] | None
) -> dict[str, Automaton]:
    """Every robot's own task as an automaton: ``tasks`` (default: the scenario's ``tasks``),
    LTL text parsed against the scenario's regions (Spot) and translated."""
    if tasks is None:
        tasks = getattr(scenario, "tasks", None) or {}
    out = {}
    for name, task in tasks.items():
        if name not in scenario.robot_names:
            raise InputError(
                f"a task for {name!r}, which is no robot of the scenario (robots: "
                f"{', '.join(scenario.robot_names)})",
                field="tasks",
            )
        if isinstance(task, Automaton):
            out[name] = task
            continue
        from petriplan.spec.ltl import ltl_automaton, parse_ltl

        aut = ltl_automaton(parse_ltl(task, scenario.region_names, source=f"tasks.{name}"))
        out[name] = dataclasses.replace(aut, source=task.strip())  # messages quote the user
    return out


def with_zones(scenario: AnyScenario, planning: AnyScenario) -> AnyScenario:
    """``planning`` with the scenario's zones (:meth:`~petriplan.scenario.Scenario.zone_regions`:
    where each type may not be) as hidden regions, so that every cell of the decomposition is
    wholly inside or outside each zone."""
    if isinstance(scenario, Scenario) and isinstance(planning, Scenario):
        zones = scenario.zone_regions()
        if not zones:
            return planning
        ws = planning.workspace
        polys = (*planning.region_polygons, *(z.intersection(ws) for z in zones.values()))
        names = (*planning.region_names, *zones)
        return dataclasses.replace(planning, region_names=names, region_polygons=polys)
    if isinstance(scenario, Scenario3D) and isinstance(planning, Scenario3D):
        prisms3 = scenario.zone_regions()
        if not prisms3:
            return planning
        names = (*planning.region_names, *prisms3)
        prisms = (*planning.region_prisms, *prisms3.values())
        return dataclasses.replace(planning, region_names=names, region_prisms=prisms)
    raise InternalError("a planning scenario of another dimension than its scenario")


def _plan_on_net(
    model: TeamModel,
    net_formula: Formula,
    plan_formula: Formula,
    formula: Formula,
    margin: float,
    collisions: Collisions,
    options: BooleanOptions | None,
    hard_options: HardOptions | None,
) -> Plan:
    """The planner's plan for ``net_formula`` (``plan_formula``, the mission with the bodies'
    regions, on the team's net), its message saying the user's ``formula``."""
    if collisions == "hard":
        if hard_options is None:
            solver = options.solver if options is not None else None
            hard_options = HardOptions() if solver is None else HardOptions(solver=solver)
        plan = plan_boolean_hard(model, net_formula, hard_options)
    else:
        plan = plan_boolean(model, net_formula, options)
    message = plan.message.replace(format_formula(net_formula), format_formula(formula))
    if plan_formula is not formula:  # say what the radius did to the mission
        grown = sorted(
            {_region(a)[: -len(_BODY)] for a in atoms(plan_formula) if _region(a).endswith(_BODY)}
        )
        message += f"; bodies of radius {margin:g} kept off {', '.join(grown)} where forbidden"
    if message != plan.message:
        plan = dataclasses.replace(plan, message=message)
    return plan


@dataclass(frozen=True, eq=False)
class _Paths:
    """A plan's verified paths."""

    trajectories: tuple[Trajectory, ...]
    paths: tuple[np.ndarray, ...]
    stats: dict[str, Any]
    verdict: Verdict
    smooth_seconds: float


def _verified_paths(
    scenario: AnyScenario,
    dec: CellComplex,
    formula: Formula,
    runs: np.ndarray,
    smooth: str,
    margin: float,
    tasks: Mapping[str, Automaton] | None = None,
) -> _Paths:
    """The plan's runs as smoothed paths, accepted by the independent verifier (else an
    :class:`InternalError`)."""
    ts = time.perf_counter()
    ends, clear = body_constraints(scenario, dec, runs, margin)
    stage("paths")
    trajectories = smooth_trajectories(
        dec, runs, scenario.robots, smooth, margin=margin, ends=ends, clear=clear
    )
    smooth_seconds = time.perf_counter() - ts
    paths = tuple(t.points for t in trajectories)
    stats = path_statistics(dec, runs, trajectories)
    stage("verify")
    verdict = verify_paths(scenario, formula, paths, radius=margin, tasks=tasks)
    if not verdict.ok:
        raise InternalError(
            "the planner produced a plan that fails verification: " + "; ".join(verdict.problems)
        )
    return _Paths(trajectories, paths, stats, verdict, smooth_seconds)


def plan_mission(
    scenario: AnyScenario,
    spec: str | Formula | None = None,
    *,
    decomposition: str | None = None,
    cell_size: float | None = None,
    max_cells: int | None = None,
    options: BooleanOptions | None = None,
    smooth: str = "midpoint",
    radius: float | None = None,
    collisions: str = "soft",
    hard_options: HardOptions | None = None,
    tasks: Mapping[str, str | Automaton] | None = None,
) -> MissionResult:
    """Plan ``scenario`` for ``spec`` and verify the plan on the geometry.

    Parameters
    ----------
    scenario : Scenario or Scenario3D
        The environment and the team.
    spec : str or Formula, optional
        The mission (text is parsed against the scenario's regions); default: the scenario's.
    decomposition, cell_size, max_cells
        The cell decomposition (:func:`~petriplan.geometry.decompose`).
    options : BooleanOptions, optional
        Options of the soft-collision planner (its solver options also serve the hard one
        when ``hard_options`` is not given).
    smooth : {"midpoint", "l1", "l2sq", "linf", "euclid"}
        The waypoint objective (:mod:`petriplan.paths.optimize`), applied before verification;
        every waypoint keeps its plan step.
    radius : float, optional
        The robots' radius (default: the scenario's ``robot_radius``): grows the obstacles and
        shrinks the workspace for planning (2D; in 3D it replaces the drones'
        ``robot_radius``), and keeps the waypoints that far from the ends of the edges (faces)
        they cross.
    collisions : {"soft", "hard"}
        ``"hard"`` plans with at most one robot per cell at every step and no swaps
        (:func:`~petriplan.planners.boolean.plan_boolean_hard`, options ``hard_options``);
        ``"soft"`` is the seed's congestion term (``options``).
    hard_options : HardOptions, optional
        Options of the hard-collision planner.
    tasks : mapping, optional
        Robot name -> its own task (LTL text, or an automaton), over its own observations,
        planned jointly with the mission (default: the scenario's ``tasks``; see
        docs/teams.md).

    Returns
    -------
    MissionResult
        The plan and, when there is one, its verified paths.

    Raises
    ------
    InputError
        When an option or the mission is wrong (the scenario's own errors are
        :class:`ScenarioError`).
    InternalError
        When the verifier rejects the plan's paths.
    """
    mode = _checked_options(smooth, collisions)
    formula = resolve_spec(scenario, spec)
    t0 = time.perf_counter()
    stage("decompose")
    scenario, planning, margin = planning_scenario(scenario, radius)
    planning, plan_formula = body_planning(scenario, planning, formula, margin)
    planning = with_zones(scenario, planning)
    dec = decompose(planning, decomposition, cell_size=cell_size, max_cells=max_cells)
    if margin > 0 and isinstance(scenario, Scenario):
        dec = dataclasses.replace(dec, parameters={**dec.parameters, "robot_radius": margin})
    t1 = time.perf_counter()
    stage("net")
    automata = task_automata(scenario, tasks)
    team = _team(scenario, dec, plan_formula, automata)
    model = team.model
    t2 = time.perf_counter()
    stage("solve")
    plan = _plan_on_net(
        model, team.formula, plan_formula, formula, margin, mode, options, hard_options
    )
    plan = with_tasks_said(plan, automata)
    t3 = time.perf_counter()
    made = None
    if plan.has_plan and plan.runs is not None:
        cells = model.cell_of(plan.runs)
        made = _verified_paths(scenario, dec, formula, cells, smooth, margin, automata)
    t4 = time.perf_counter()
    smooth_seconds = 0.0 if made is None else made.smooth_seconds
    timings = {
        "decompose_seconds": t1 - t0,
        "model_seconds": t2 - t1,
        "plan_seconds": t3 - t2,
        "smooth_seconds": smooth_seconds,
        "verify_seconds": t4 - t3 - smooth_seconds,
    }
    if made is None:
        return MissionResult(
            scenario, dec, model, formula, plan, None, None, timings, automata=automata
        )
    paths = (made.paths, made.verdict, timings, made.trajectories, made.stats)
    return MissionResult(scenario, dec, model, formula, plan, *paths, automata=automata)
