"""The whole road for a MITL mission: scenario -> cells -> time-expanded network -> MILP ->
timed trajectories -> MITL verification.

:func:`plan_mitl` is what the command line calls for ``--mitl``.  The planner
(:mod:`petriplan.planners.timed`) works on a grid of step ``dt``; a plan is reported only after
the independent verifier (:mod:`petriplan.verify.mitl`) has judged its timed trajectories on
the geometry, in continuous time, and accepted them.  See docs/mitl.md.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from petriplan.errors import InputError, InternalError, PlanFileError
from petriplan.geometry import CellComplex, decompose
from petriplan.io.plan_json import read_timed_rows
from petriplan.paths.trajectories import Trajectory
from petriplan.pipeline.boolean import planning_scenario, with_zones
from petriplan.planners.result import COLLISIONS, Collisions
from petriplan.planners.timed import TimedOptions, TimedPlan, plan_timed, timed_team
from petriplan.solve import SolveOptions
from petriplan.spec.mitl import MitlFormula, format_mitl, nnf, parse_mitl
from petriplan.verify.mitl import MitlVerdict, verify_mitl

__all__ = [
    "MitlMissionResult",
    "mitl_plan_document",
    "parse_mission_mitl",
    "plan_mitl",
    "summary_lines",
    "verify_plan_document",
]


@dataclass(frozen=True, eq=False)
class MitlMissionResult:
    """A MITL mission planned and verified (:func:`plan_mitl`).

    Attributes
    ----------
    scenario
        The scenario (2D or 3D).
    decomposition : CellComplex
        Its cells.
    formula : MitlFormula
        The parsed mission.
    plan : TimedPlan
        The plan (its status says whether there is one).
    paths, trajectories, timed : tuple or None
        Per robot, its waypoints, its trajectory (waypoints and their grid steps) and its rows
        ``[t, x, y(, z)]`` (None without a plan).
    verdict : MitlVerdict or None
        The verifier's judgement (None without a plan).
    timings : dict
        Seconds of each stage (parse, decompose, plan, verify).
    speed : float
        The speed of the robots whose type sets none.
    """

    scenario: Any
    decomposition: CellComplex
    formula: MitlFormula
    plan: TimedPlan
    paths: tuple[np.ndarray, ...] | None
    trajectories: tuple[Trajectory, ...] | None
    timed: tuple[np.ndarray, ...] | None
    verdict: MitlVerdict | None
    timings: dict[str, float]
    speed: float
    model: Any = None
    tasks: dict[str, str] = field(default_factory=dict)

    @property
    def spec_text(self) -> str:
        return self.formula.text

    @property
    def normalised(self) -> str:
        """The formula as the parser read it (fully parenthesised where needed)."""
        return format_mitl(self.formula.tree)


def parse_mission_mitl(scenario: Any, text: str, *, source: str = "mitl") -> MitlFormula:
    """``text`` parsed against the scenario's regions, robot and type names."""
    return parse_mitl(
        text,
        scenario.region_names,
        source=source,
        robots=scenario.robot_names,
        types=scenario.type_names,
    )


def _given(**options: Any) -> dict[str, Any]:
    return {n: v for n, v in options.items() if v is not None}


def _check_input(
    scenario: Any, speed: float, collisions: str | None, planner: str, max_states: int | None
) -> None:
    if planner not in ("petri", "product"):
        raise InputError(f"unknown planner '{planner}' (choose petri or product)", field="planner")
    if planner == "petri" and max_states is not None:
        raise InputError("`max_states` applies to `planner` product", field="max_states")
    if not (isinstance(speed, int | float) and math.isfinite(speed) and speed > 0):
        raise InputError(f"the speed must be a positive number, not {speed}", field="speed")
    if collisions is not None and collisions not in COLLISIONS:
        raise InputError(
            f"unknown collision mode '{collisions}' (choose soft or hard)", field="collisions"
        )
    if getattr(scenario, "tasks", None):
        raise InputError(
            "the scenario's robots have tasks of their own, which a MITL mission does not plan: "
            "make them part of the formula (Y1@NAME) or plan them with `spec` or `ltl`",
            field="tasks",
        )


def _planned(
    dec: Any,
    team: Any,
    formula: MitlFormula,
    options: TimedOptions,
    planner: str,
    max_states: int | None,
) -> TimedPlan:
    """The MILP's plan, or the product search's (``planner`` product)."""
    if planner == "product":
        from petriplan.planners.timed.product import DEFAULT_MAX_STATES, plan_timed_product

        cap = DEFAULT_MAX_STATES if max_states is None else max_states
        return plan_timed_product(dec, team, formula.tree, options, max_states=cap)
    return plan_timed(dec, team, formula.tree, options)


def plan_mitl(
    scenario: Any,
    formula_text: str,
    *,
    dt: float | None = None,
    speed: float = 1.0,
    collisions: Collisions | None = None,
    lam: float | None = None,
    time_limit_s: float | None = None,
    max_variables: int | None = None,
    solver: SolveOptions | None = None,
    decomposition: str | None = None,
    cell_size: float | None = None,
    max_cells: int | None = None,
    radius: float | None = None,
    planner: str = "petri",
    max_states: int | None = None,
) -> MitlMissionResult:
    """Plan ``scenario`` for the MITL mission ``formula_text`` and verify the plan.

    Parameters
    ----------
    scenario
        A 2D or 3D scenario (its ``tasks``, if any, are refused: not planned with MITL).
    formula_text : str
        The mission (docs/mitl.md), e.g. ``F[0,60] Y1 & G[0,300] !Y2``.
    dt : float, optional
        The grid's step in seconds (default: :class:`~petriplan.planners.timed.TimedOptions`).
    speed : float
        The speed of robots whose type sets none (units per second).
    collisions, lam, time_limit_s, max_variables, solver
        The planner's options (:class:`~petriplan.planners.timed.TimedOptions`).
    decomposition, cell_size, max_cells, radius
        The cells, as for the other missions.
    planner : {"petri", "product"}
        The MILP on the time-expanded network (default), or the baseline: the exhaustive
        product search on the same grid (:mod:`petriplan.planners.timed.product`; its fragment
        only, soft collisions).
    max_states : int, optional
        ``planner="product"``: the cap on its states.

    Returns
    -------
    MitlMissionResult
        Infeasible and limits are the plan's status.

    Raises
    ------
    InputError
        For bad input; :class:`InternalError` when a plan fails the verifier.
    """
    _check_input(scenario, speed, collisions, planner, max_states)
    t0 = time.perf_counter()
    formula = parse_mission_mitl(scenario, formula_text)
    t1 = time.perf_counter()
    scenario, planning, _margin = planning_scenario(scenario, radius)
    planning = with_zones(scenario, planning)
    dec = decompose(planning, decomposition, cell_size=cell_size, max_cells=max_cells)
    team = timed_team(scenario, dec, speed)
    t2 = time.perf_counter()
    options = TimedOptions(
        dt_s=dt,
        **_given(
            lam=lam,
            collisions=collisions,
            time_limit_s=time_limit_s,
            max_variables=max_variables,
            solver=solver,
        ),
    )
    plan = _planned(dec, team, formula, options, planner, max_states)
    t3 = time.perf_counter()
    verdict = None
    trajs = None
    if plan.has_plan:
        verdict = verify_mitl(scenario, formula, plan.timed, speeds=team.speeds)
        if not verdict.ok:
            raise InternalError(
                "the MITL planner produced a plan that fails verification: "
                + "; ".join(verdict.problems)
            )
        trajs = tuple(
            Trajectory(p, s) for p, s in zip(plan.waypoints, plan.waypoint_steps, strict=True)
        )
    ts = (t0, t1, t2, t3, time.perf_counter())
    stages = ("parse", "decompose", "plan", "verify")
    timings = {f"{n}_seconds": b - a for n, a, b in zip(stages, ts[:-1], ts[1:], strict=True)}
    return MitlMissionResult(
        scenario,
        dec,
        formula,
        plan,
        plan.waypoints if trajs is not None else None,
        trajs,
        plan.timed if trajs is not None else None,
        verdict,
        timings,
        float(speed),
    )


def mitl_plan_document(result: MitlMissionResult) -> dict[str, Any]:
    """The plan file (``petriplan-plan/1``) of a MITL mission: the usual document (robots'
    ``cells`` per unit interval of the grid, ``path``, ``steps`` on the grid, ``timed``) and a
    ``mitl`` entry: the formula, its normalised text, the grid (``dt``, ``steps``,
    ``horizon``), the fastest arrivals checked, the verdict."""
    from petriplan.io.plan_json import jsonable, plan_document

    doc = plan_document(result, speed=result.speed)
    plan = result.plan
    speeds = result.scenario.robot_speeds(result.speed)
    doc["timing"] = {"law": "mitl-grid", "dt": plan.dt_s, "speeds": list(speeds)}
    mitl: dict[str, Any] = {
        "formula": result.formula.text,
        "normalised": result.normalised,
        "nnf": format_mitl(nnf(result.formula.tree)),
        "dt": plan.dt_s,
        "steps": plan.k,
        "horizon": plan.horizon_s,
        "speed": result.speed,
        "fastest_arrivals": dict(plan.fastest),
    }
    if result.verdict is not None:
        v = result.verdict
        mitl["verdict"] = {
            "ok": v.ok,
            "satisfied": v.satisfied,
            "problems": list(v.problems),
            "t_end": v.t_end,
        }
    doc["mitl"] = jsonable(mitl)
    return doc


def summary_lines(result: MitlMissionResult) -> list[str]:
    """Human-readable lines about a MITL plan (the command line prints them)."""
    plan = result.plan
    st = plan.stats
    lines = [
        f"mission   mitl: {result.formula.text}",
        f"grid      dt = {plan.dt_s:g} s, {plan.k} steps ({plan.horizon_s:g} s)",
    ]
    if plan.fastest:
        lines.append(
            "arrivals  "
            + ", ".join(f"{n} in {t:.1f} s" for n, t in plan.fastest.items())
            + " at the soonest"
        )
    if st.milp is not None:
        m = st.milp
        lines.append(
            f"MILP      {m.variables} variables ({m.integer_variables} integer, "
            f"{m.binary_variables} binary), {m.equalities} equalities, {m.inequalities} "
            "inequalities"
        )
    if plan.has_plan:
        dist = st.metrics.distance if st.metrics is not None else None
        lines.append(
            f"solved    {st.solve_seconds or 0.0:.3f} s by {st.solved_by or plan.method}; "
            f"objective {plan.objective or 0.0:.4g}, distance {dist or 0.0:.4g}"
        )
    lines.append(f"status    {plan.status.value}: {plan.message}")
    if result.verdict is not None:
        lines.append(f"verified  {result.verdict.summary()}")
    if result.timed is not None:
        names = result.scenario.robot_names
        for r, rows in enumerate(result.timed):
            moves = len(plan.moves[r])
            cells = plan.runs[r] if plan.runs is not None else []
            lines.append(
                f"  robot {names[r]}: {moves} moves, ends at t = {rows[-1, 0]:g} s in cell "
                f"{int(cells[-1]) if len(cells) else '-'}"
            )
    return lines


def verify_plan_document(scenario: Any, raw: dict[str, Any]) -> MitlVerdict:
    """Judge a MITL plan file (the ``raw`` JSON of :func:`mitl_plan_document`): its robots'
    ``timed`` rows against its ``mitl.formula``.  :class:`PlanFileError` for a file without
    them."""
    mitl = raw.get("mitl")
    if not isinstance(mitl, dict) or not isinstance(mitl.get("formula"), str):
        raise PlanFileError("not a MITL plan: missing 'mitl' with a 'formula'", field="mitl")
    formula = parse_mission_mitl(scenario, mitl["formula"], source="plan file")
    robots = raw.get("robots") or []
    if not robots:
        raise PlanFileError("the plan has no robots (no plan was found)", field="robots")
    timed, _cycle = read_timed_rows(raw)
    speed = mitl.get("speed", 1.0)
    if not (isinstance(speed, int | float) and math.isfinite(speed) and speed > 0):
        raise PlanFileError(f"'mitl.speed' must be a positive number, not {speed!r}", field="mitl")
    return verify_mitl(scenario, formula, timed, speeds=scenario.robot_speeds(float(speed)))
