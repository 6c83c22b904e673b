"""CTL / CTL* on the team abstraction, end to end: the scenario's cells and team net, the
team's Kripke structure (:mod:`petriplan.planners.branching.team`), the model checker, the
witness or counterexample as robot runs and timed trajectories, and its check
(:mod:`petriplan.verify.ctl`).  :func:`check_ctl` answers a formula (``petriplan check``),
:func:`plan_ctl` plans an existential one (``petriplan plan --ctl``), :func:`ctl_document`
writes either as a plan file and :func:`verify_witness_document` judges such a file.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from petriplan.errors import InputError, InternalError, PlanFileError
from petriplan.geometry import CellComplex, decompose
from petriplan.io.plan_json import read_timed_rows
from petriplan.paths.ends import end_points
from petriplan.paths.timing import timed_waypoints
from petriplan.paths.trajectories import Trajectory
from petriplan.petri.team import TeamModel
from petriplan.pipeline.boolean import planning_scenario, with_zones
from petriplan.pipeline.temporal import (
    LtlMissionResult,
    centroid_trajectories,
    lasso_timed,
    ltl_plan_document,
    plan_temporal,
    temporal_net,
    verify_plan_document,
)
from petriplan.planners.branching.checker import Evidence, check, dual
from petriplan.planners.branching.kripke import Lasso
from petriplan.planners.branching.team import TeamKripke, one_robot, team_kripke
from petriplan.planners.result import NetSize, PlanMetrics, PlanStats, PlanStatus
from petriplan.planners.temporal.common import LtlPlan
from petriplan.planners.temporal.product import ProductOptions, TeamSystemCap
from petriplan.spec.automata import Automaton
from petriplan.spec.ctl import CtlFormula, format_ctl, parse_ctl
from petriplan.spec.ltl import LtlFormula, format_ltl, parse_ltl
from petriplan.verify.ctl import (
    CtlVerdict,
    ReferenceLabelling,
    evaluate_path,
    robot_run_problems,
    run_problems,
    to_ltl,
)
from petriplan.verify.temporal import TemporalVerdict, verify_timed

__all__ = ["CtlResult", "check_ctl", "plan_ctl", "ctl_document", "verify_witness_document"]

METHOD = "ctl-labelling"


@dataclass(frozen=True, eq=False)
class CtlResult:
    """A CTL / CTL* formula answered on the team's Kripke structure (:func:`check_ctl`).

    Attributes
    ----------
    formula : CtlFormula
        The parsed formula.
    star : bool
        Parsed as CTL* (else CTL).
    robot : str or None
        The robot whose transition system was checked (None: the team).
    holds : bool or None
        The answer at the initial state (None: a cap stopped the construction).
    evidence : Evidence or None
        The witness or counterexample run (None when the deciding part has none).
    team : TeamKripke or None
        The Kripke structure.
    plan : LtlPlan
        The run as a plan: status optimal / feasible with runs when there is evidence,
        infeasible (the formula fails without a run), limit (a cap), or "optimal" without runs
        (it holds without a run to show); its message says which.
    verdict : CtlVerdict or None
        The run's independent check.
    timed_verdict : TemporalVerdict or None
        The temporal verifier's verdict on the run's trajectories (when it applies).
    scenario, decomposition, model, paths, trajectories, timed, cycle_paths, timed_cycle
        As in :class:`~petriplan.pipeline.temporal.LtlMissionResult`.
    timings : dict
        Seconds of each stage.
    options : dict
        The decomposition and speed used (written to the plan file to check it again).
    """

    formula: CtlFormula
    star: bool
    robot: str | None
    holds: bool | None
    evidence: Evidence | None
    team: TeamKripke | None
    plan: LtlPlan
    verdict: CtlVerdict | None
    timed_verdict: TemporalVerdict | None
    scenario: Any
    decomposition: CellComplex
    model: TeamModel
    paths: tuple[np.ndarray, ...] | None = None
    trajectories: tuple[Trajectory, ...] | None = None
    timed: tuple[np.ndarray, ...] | None = None
    cycle_paths: tuple[np.ndarray, ...] | None = None
    timed_cycle: tuple[np.ndarray, ...] | None = None
    timings: dict = field(default_factory=dict)
    options: dict = field(default_factory=dict)
    tasks: dict = field(default_factory=dict)
    #: the LTL planner's result, for ``E phi`` planned as the LTL mission ``phi``
    ltl: LtlMissionResult | None = None

    @property
    def spec_text(self) -> str:
        return format_ctl(self.formula.tree)


def _robot_index(scenario: Any, robot: str | None) -> int | None:
    if robot is None:
        return None
    names = list(scenario.robot_names)
    if robot not in names:
        raise InputError(f"unknown robot '{robot}' (the team: {', '.join(names)})", field="robot")
    return names.index(robot)


def _parsed(scenario: Any, formula: str, star: bool) -> CtlFormula:
    return parse_ctl(
        formula,
        scenario.region_names,
        star=star,
        robots=scenario.robot_names,
        types=scenario.type_names,
        source="ctlstar" if star else "ctl",
    )


def _ltl_of(scenario: Any, path: Any) -> LtlFormula:
    """The quantifier-free path formula as a parsed LTL formula (Spot's classes)."""
    return parse_ltl(
        format_ltl(to_ltl(path)),
        scenario.region_names,
        robots=scenario.robot_names,
        types=scenario.type_names,
        source="ctl",
    )


def _full_runs(team: TeamKripke, runs: np.ndarray, model: TeamModel, robot: int | None):
    """Runs of every robot of the team: with ``robot``, the others stay at their starts."""
    if robot is None:
        return runs
    full = np.repeat(np.asarray(model.robot_places, dtype=np.int64)[:, None], runs.shape[1], 1)
    full[robot] = runs[0]
    return full


def _motion(dec: CellComplex, model: TeamModel, runs, cycle_runs, scenario, speed, margin):
    """Centroid-to-centroid trajectories of the runs, timed (as temporal plans have them)."""
    cells = model.cell_of(runs)
    starts = np.asarray(scenario.robots, dtype=float)
    speeds = scenario.robot_speeds(speed)
    if cycle_runs is None:
        trajs = centroid_trajectories(dec, cells, starts, direct_start=True)
        ends = end_points(dec, cells, starts, radius=margin)
        out = []
        for tr, end in zip(trajs, ends, strict=True):
            if len(tr.points) > 1:
                pts = np.array(tr.points, dtype=float)
                pts[-1] = end
                tr = Trajectory(pts, tr.steps)
            out.append(tr)
        timed = tuple(timed_waypoints(out, speeds))
        return tuple(t.points for t in out), tuple(out), timed, None, None
    ccells = model.cell_of(cycle_runs)
    prefix_trajs = list(centroid_trajectories(dec, cells, starts))
    ctr = list(centroid_trajectories(dec, ccells, starts, from_centroids=True))
    for r in range(len(prefix_trajs)):
        if (cells[r] == cells[r, 0]).all() and (ccells[r] == cells[r, 0]).all():
            still = Trajectory(starts[r].reshape(1, -1), np.zeros(1, dtype=np.int64))
            prefix_trajs[r] = ctr[r] = still
    trajs = tuple(prefix_trajs)
    timed, shifted = lasso_timed(trajs, ctr, speeds)
    return (tuple(t.points for t in trajs), trajs, timed, tuple(t.points for t in ctr), shifted)


def _setup(scenario, parsed, r_index, radius, decomposition, cell_size, max_cells):
    """The scenario to report, the cells, the team's net and the net checked (one robot's)."""
    report, planning, margin = planning_scenario(scenario, radius)
    planning = with_zones(report, planning)
    dec = decompose(planning, decomposition, cell_size=cell_size, max_cells=max_cells)
    dummy = Automaton(parsed.propositions, 1, 0, frozenset({0}), (), kind="ctl", source="ctl")
    full = temporal_net(report, dec, dummy)
    model = full if r_index is None else one_robot(full, r_index)
    return report, dec, full, model, margin


def _judge(scenario, team, lab, ev, runs, cycle_runs, timed, timed_cycle, robot):
    """The run's check (:mod:`petriplan.verify.ctl`) and the temporal verifier's verdict."""
    ref = ReferenceLabelling(team.kripke)
    problems = run_problems(team.kripke, ev.lasso) + robot_run_problems(team, runs, cycle_runs)
    checks = ["a run of the Kripke structure from its initial state, legal robot moves"]
    if not evaluate_path(ev.path, ev.lasso, ref.sat):
        problems.append(f"the path formula {format_ctl(ev.path)} does not hold on the run")
    checks.append(f"{format_ctl(ev.path)} holds on the run (state subformulas relabelled)")
    if bool(ref.sat(ev.formula)[team.kripke.initial]) != bool(lab.sat(ev.formula)[0]):
        problems.append("the reference labelling disagrees with the model checker")
    tv = None
    quantified = any(n.op in ("E", "A") for n in _nodes(ev.path))
    if not quantified and robot is None:
        ltl = _ltl_of(scenario, ev.path)
        if ltl.stutter_invariant:
            tv = verify_timed(scenario, ltl, timed, cycle=timed_cycle)
            if not tv.ok:
                problems.append(
                    "the trajectories fail the temporal verifier: " + "; ".join(tv.problems)
                )
            checks.append(f"the timed trajectories satisfy {ltl} (temporal verifier)")
    return CtlVerdict(not problems, tuple(checks), tuple(problems)), tv


def _nodes(t):
    yield t
    for a in t.args:
        yield from _nodes(a)


def check_ctl(
    scenario: Any,
    formula: str,
    *,
    star: bool = False,
    robot: str | None = None,
    max_states: int | None = None,
    time_limit_s: float | None = None,
    decomposition: str | None = None,
    cell_size: float | None = None,
    max_cells: int | None = None,
    radius: float | None = None,
    speed: float = 1.0,
) -> CtlResult:
    """Model-check a CTL (``star=False``) or CTL* state formula on the team's Kripke structure
    (docs/ctl.md), at the robots' starts.

    Parameters
    ----------
    scenario
        A 2D or 3D scenario.
    formula : str
        The formula (:mod:`petriplan.spec.ctl`).
    star : bool
        CTL* (else CTL: a formula that is not CTL is refused at its column).
    robot : str, optional
        Check one robot's transition system (the others are left out) instead of the team's.
    max_states : int, optional
        Cap on the team states (the product baseline's ``max_states``).
    time_limit_s : float, optional
        Cap on the construction of the team system.
    decomposition, cell_size, max_cells, radius
        The cells, as for the other missions.
    speed : float
        Units per second, for the run's timed trajectories.

    Returns
    -------
    CtlResult
        ``holds`` and the evidence; a cap is ``plan.status`` limit.

    Raises
    ------
    InputError
        For bad input (a :class:`~petriplan.errors.SpecError` with the column for the formula).
    """
    t0 = time.perf_counter()
    parsed = _parsed(scenario, formula, star)
    r_index = _robot_index(scenario, robot)
    report, dec, full, model, margin = _setup(
        scenario, parsed, r_index, radius, decomposition, cell_size, max_cells
    )
    caps: dict[str, Any] = {"max_states": max_states, "time_limit_s": time_limit_s}
    opts = ProductOptions(**{n: v for n, v in caps.items() if v is not None})
    options = {
        "decomposition": dec.method,
        "cell_size": cell_size,
        "max_cells": max_cells,
        "radius": radius,
        "speed": float(speed),
        "max_states": max_states,
    }
    t1 = time.perf_counter()
    base: dict[str, Any] = {"formula": parsed, "star": star, "robot": robot, "scenario": report}
    base |= {"decomposition": dec, "model": full, "options": options, "verdict": None}
    try:
        team = team_kripke(model, parsed.propositions, opts)
    except TeamSystemCap as cap:
        plan = LtlPlan(PlanStatus.LIMIT, f"the team's Kripke structure stopped at {cap}", METHOD)
        times = {"build_seconds": t1 - t0, "kripke_seconds": time.perf_counter() - t1}
        return CtlResult(
            **base,
            holds=None,
            evidence=None,
            team=None,
            plan=plan,
            timed_verdict=None,
            timings=times,
        )
    t2 = time.perf_counter()
    holds, ev, lab = check(team.kripke, parsed.tree)
    t3 = time.perf_counter()
    times = {"build_seconds": t1 - t0, "kripke_seconds": t2 - t1, "check_seconds": t3 - t2}
    if ev is None:
        status = PlanStatus.OPTIMAL if holds else PlanStatus.INFEASIBLE
        msg = _answer(parsed, holds, None) + " (no run to show)"
        plan = LtlPlan(status, msg, METHOD, stats=_stats(full, team, None, t3 - t0))
        return CtlResult(
            **base,
            holds=holds,
            evidence=None,
            team=team,
            plan=plan,
            timed_verdict=None,
            timings=times,
        )
    geo = (report, dec, full, margin, speed, r_index)
    return _with_run(base, team, holds, ev, lab, geo, times, t3 - t0)


def _with_run(base, team, holds, ev, lab, geo, times, seconds) -> CtlResult:
    """The result of a check with evidence: the run as robot runs, timed and checked."""
    t3 = time.perf_counter()
    report, dec, full, margin, speed, r_index = geo
    own_runs, own_cycle = team.robot_runs(ev.lasso)
    runs = _full_runs(team, own_runs, full, r_index)
    cycle_runs = None if own_cycle is None else _full_runs(team, own_cycle, full, r_index)
    motion = _motion(dec, full, runs, cycle_runs, report, speed, margin)
    verdict, tv = _judge(report, team, lab, ev, own_runs, own_cycle, motion[2], motion[4], r_index)
    if not verdict.ok:
        raise InternalError(
            "the model checker's run fails its check: " + "; ".join(verdict.problems)
        )
    times["verify_seconds"] = time.perf_counter() - t3
    plan = LtlPlan(
        PlanStatus.FEASIBLE,  # there is a run (a witness, or a counterexample)
        _answer(base["formula"], holds, ev),
        METHOD,
        k=runs.shape[1] - 1,
        runs=runs,
        cycle_runs=cycle_runs,
        stats=_stats(full, team, runs, seconds),
    )
    return CtlResult(
        **base | {"verdict": verdict},
        holds=holds,
        evidence=ev,
        team=team,
        plan=plan,
        timed_verdict=tv,
        paths=motion[0],
        trajectories=motion[1],
        timed=motion[2],
        cycle_paths=motion[3],
        timed_cycle=motion[4],
        timings=times,
    )


def _answer(parsed: CtlFormula, holds: bool, ev: Evidence | None) -> str:
    head = f"'{format_ctl(parsed.tree)}' {'holds' if holds else 'does not hold'}"
    if ev is None:
        return head
    what = "a witness of" if ev.kind == "witness" else "a counterexample: a witness of"
    return f"{head}; the run is {what} {format_ctl(ev.formula)}"


def _stats(model: TeamModel, team: TeamKripke, runs, seconds: float) -> PlanStats:
    metrics = None
    if runs is not None:
        moved = (runs[:, 1:] != runs[:, :-1]).sum()
        metrics = PlanMetrics(moves=int(moved))
    return PlanStats(
        net=NetSize(model.n_places, model.n_transitions, model.n_robots),
        k=None if runs is None else runs.shape[1] - 1,
        metrics=metrics,
        seconds=seconds,
    )


def _universal(parsed: CtlFormula) -> bool:
    t = parsed.tree
    return t.op == "A" or (t.op == "not" and t.args[0].op == "E")


def plan_ctl(
    scenario: Any,
    formula: str,
    *,
    star: bool = False,
    robot: str | None = None,
    max_states: int | None = None,
    decomposition: str | None = None,
    cell_size: float | None = None,
    max_cells: int | None = None,
    radius: float | None = None,
    speed: float = 1.0,
    **ltl_options: Any,
) -> CtlResult:
    """Plan an existential CTL / CTL* mission: a run that witnesses it.

    A top-level ``E phi`` with ``phi`` free of quantifiers is planned as the LTL mission
    ``phi`` by the Petri-net planner (:func:`~petriplan.pipeline.temporal.plan_temporal`,
    optimal for the team; ``ltl_options`` are its options); any other existential formula by
    the model checker's witness on the team's Kripke structure (:func:`check_ctl`).

    Raises
    ------
    InputError
        For a universal formula ("a property: check it"), or bad input.
    """
    parsed = _parsed(scenario, formula, star)
    if _universal(parsed):
        raise InputError(
            "a universal formula is a property of the team, not a mission to plan: model-check "
            "it (petriplan check)",
            field="ctlstar" if star else "ctl",
        )
    if parsed.quantifier == "E" and robot is None and parsed.path is not None:
        ltl = plan_temporal(
            scenario,
            ltl=format_ltl(to_ltl(parsed.path)),
            decomposition=decomposition,
            cell_size=cell_size,
            max_cells=max_cells,
            radius=radius,
            speed=speed,
            max_states=max_states,
            **ltl_options,
        )
        return _of_ltl(parsed, star, ltl, speed, decomposition, cell_size, max_cells, radius)
    if ltl_options:
        names = ", ".join(f"`{n}`" for n in sorted(ltl_options))
        raise InputError(
            f"{names} apply to a mission E phi with phi free of quantifiers (planned as LTL); "
            "this one is planned by the model checker",
            field=sorted(ltl_options)[0],
        )
    result = check_ctl(
        scenario,
        formula,
        star=star,
        robot=robot,
        max_states=max_states,
        decomposition=decomposition,
        cell_size=cell_size,
        max_cells=max_cells,
        radius=radius,
        speed=speed,
    )
    if result.plan.status == PlanStatus.LIMIT or (result.holds and result.evidence is not None):
        return result
    plan = LtlPlan(
        PlanStatus.INFEASIBLE,
        f"no run satisfies the mission: {result.plan.message}",
        METHOD,
        stats=result.plan.stats,
    )
    return dataclasses.replace(result, plan=plan)


def _of_ltl(
    parsed, star, ltl: LtlMissionResult, speed, decomposition, cell_size, max_cells, radius
) -> CtlResult:
    options = {
        "decomposition": ltl.decomposition.method,
        "cell_size": cell_size,
        "max_cells": max_cells,
        "radius": radius,
        "speed": float(speed),
        "planner": "ltl",
    }
    return CtlResult(
        parsed,
        star,
        None,
        bool(ltl.plan.has_plan),
        None,
        None,
        ltl.plan,
        None,
        ltl.verdict,
        ltl.scenario,
        ltl.decomposition,
        ltl.model,
        ltl.paths,
        ltl.trajectories,
        ltl.timed,
        ltl.cycle_paths,
        ltl.timed_cycle,
        dict(ltl.timings),
        options,
        ltl=ltl,
    )


def ctl_document(result: CtlResult) -> dict:
    """The plan file of a checked or planned CTL / CTL* formula: a ``petriplan-plan/1``
    document whose robots carry the run as ``timed`` trajectories (and ``cycle_cells``,
    ``cycle_path``, ``timed_cycle`` for a lasso, as LTL plan files), plus a ``ctl`` entry:
    the formula, whether it holds, the evidence's kind, the run of K states (docs/ctl.md)."""
    from petriplan.io.plan_json import jsonable, plan_document

    if result.ltl is not None:
        doc = ltl_plan_document(result.ltl)
    else:
        doc = plan_document(result, speed=float(result.options.get("speed", 1.0)))
        if result.plan.has_plan and result.plan.cycle_runs is not None:
            if result.cycle_paths is None or result.timed_cycle is None:
                raise InternalError("a lasso run without the trajectories of its cycle")
            for r, entry in enumerate(doc["robots"]):
                entry["cycle_cells"] = [
                    int(c) for c in result.model.cell_of(result.plan.cycle_runs[r])
                ]
                entry["cycle_path"] = [[float(v) for v in p] for p in result.cycle_paths[r]]
                entry["timed_cycle"] = [[float(v) for v in p] for p in result.timed_cycle[r]]
        if result.holds is not None and result.plan.status != PlanStatus.LIMIT:
            doc["status"] = "optimal" if result.holds else "infeasible"
    ev = result.evidence
    ctl: dict[str, Any] = {
        "formula": result.formula.text,
        "normalized": format_ctl(result.formula.tree),
        "star": result.star,
        "is_ctl": result.formula.is_ctl,
        "robot": result.robot,
        "holds": result.holds,
        "evidence": None if ev is None else ev.kind,
        "shows": None if ev is None else format_ctl(ev.formula),
        "options": result.options,
        "planner": "ltl" if result.ltl is not None else "model-checker",
    }
    if result.ltl is not None:
        ctl["evidence"] = "witness" if result.plan.has_plan else None
        ctl["shows"] = format_ctl(result.formula.tree) if result.plan.has_plan else None
    if ev is not None and result.team is not None:
        k = result.team.kripke
        ctl["run"] = {"states": list(ev.lasso.states), "loop": ev.lasso.loop}
        ctl["kripke"] = {
            "states": k.n_states,
            "team_states": result.team.n_team,
            "edges": k.n_edges,
            "propositions": list(k.propositions),
        }
    elif result.team is not None:
        k = result.team.kripke
        ctl["kripke"] = {
            "states": k.n_states,
            "team_states": result.team.n_team,
            "edges": k.n_edges,
            "propositions": list(k.propositions),
        }
    if result.verdict is not None:
        ctl["checked"] = list(result.verdict.checks)
    doc["ctl"] = jsonable(ctl)
    return doc


def verify_witness_document(scenario: Any, raw: dict) -> CtlVerdict:
    """Judge a CTL plan file (:func:`ctl_document`) on the scenario.

    A run planned as LTL is judged by the temporal verifier against the path formula; a
    model checker's file is checked again: the formula on the team's Kripke structure rebuilt
    from the scenario (its answer must be the file's), the file's run a legal run of it from
    the initial state on which the evidence's path formula holds (state subformulas labelled
    by the reference labelling) and, for a quantifier-free stutter-invariant path formula, the
    file's timed trajectories accepted by the temporal verifier.

    Raises
    ------
    PlanFileError
        For a file without a readable ``ctl`` entry.
    """
    ctl = raw.get("ctl")
    if not isinstance(ctl, dict) or not isinstance(ctl.get("formula"), str):
        raise PlanFileError("not a CTL plan: missing 'ctl' with a 'formula'", field="ctl")
    star = bool(ctl.get("star"))
    opts: dict[str, Any] = ctl["options"] if isinstance(ctl.get("options"), dict) else {}
    parsed = _parsed(scenario, ctl["formula"], star)
    if ctl.get("planner") == "ltl":
        return _verify_ltl_witness(scenario, raw, parsed)
    again = check_ctl(
        scenario,
        ctl["formula"],
        star=star,
        robot=ctl.get("robot"),
        max_states=opts.get("max_states"),
        decomposition=opts.get("decomposition"),
        cell_size=opts.get("cell_size"),
        max_cells=opts.get("max_cells"),
        radius=opts.get("radius"),
        speed=float(opts.get("speed") or 1.0),
    )
    checks, problems = ["the formula checked again on the rebuilt Kripke structure"], []
    if again.holds is None:
        problems.append(f"the check stopped: {again.plan.message}")
        return CtlVerdict(False, tuple(checks), tuple(problems))
    if again.holds != ctl.get("holds"):
        problems.append(f"the file says holds={ctl.get('holds')}, the check says {again.holds}")
    run = ctl.get("run")
    if run is None:
        if ctl.get("evidence") is not None:
            problems.append("the file names evidence but has no run")
        return CtlVerdict(not problems, tuple(checks), tuple(problems))
    return _verify_run(scenario, raw, ctl, again, checks, problems)


def _verify_run(scenario, raw, ctl, again: CtlResult, checks, problems) -> CtlVerdict:
    """The file's run against the rebuilt structure (see :func:`verify_witness_document`)."""
    team = again.team
    if team is None:
        raise InternalError("a check without its structure")
    try:
        lasso = Lasso(tuple(int(s) for s in run_states(ctl)), int(ctl["run"]["loop"]))
        shows = parse_ctl(
            str(ctl["shows"]),
            scenario.region_names,
            star=True,
            robots=scenario.robot_names,
            types=scenario.type_names,
            source="plan file",
        )
    except (KeyError, TypeError, ValueError, InputError) as exc:
        raise PlanFileError(f"unreadable run: {exc}", field="ctl.run") from None
    if shows.tree.op != "E":
        raise PlanFileError("the evidence's formula must be E phi", field="ctl.shows")
    k = team.kripke
    problems += run_problems(k, lasso)
    checks.append("the run is a run of the structure from its initial state")
    if problems:
        return CtlVerdict(False, tuple(checks), tuple(problems))
    ref = ReferenceLabelling(k)
    path = shows.tree.args[0]
    if not evaluate_path(path, lasso, ref.sat):
        problems.append(f"{format_ctl(path)} does not hold on the run")
    checks.append(f"{format_ctl(path)} holds on the run (reference labelling)")
    if not _implies(shows.tree, again.formula.tree, ctl.get("evidence")):
        problems.append("the evidence does not decide the formula")
    quantified = any(n.op in ("E", "A") for n in _nodes(path))
    if not quantified and ctl.get("robot") is None:
        ltl = _ltl_of(scenario, path)
        if ltl.stutter_invariant:
            timed, cycle = read_timed_rows(raw)
            tv = verify_timed(scenario, ltl, timed, cycle=cycle)
            checks.append(f"the file's timed trajectories satisfy {ltl} (temporal verifier)")
            if not tv.ok:
                problems.append("the temporal verifier: " + "; ".join(tv.problems))
    return CtlVerdict(not problems, tuple(checks), tuple(problems))


def run_states(ctl: dict) -> list[int]:
    """The K states of a file's ``ctl.run``."""
    states = ctl["run"]["states"]
    if not isinstance(states, list) or not states:
        raise ValueError("'states' must be a non-empty list")
    return [int(s) for s in states]


def _implies(shows, formula, kind) -> bool:
    """A witness shows an existential part of a formula that holds; a counterexample the
    negation of a universal part of one that fails (both: the part occurs in the formula)."""
    texts = {format_ctl(n) for n in _nodes(formula)}
    if kind == "witness":
        return format_ctl(shows) in texts
    return any(n.op == "A" and format_ctl(dual(n)) == format_ctl(shows) for n in _nodes(formula))


def _verify_ltl_witness(scenario: Any, raw: dict, parsed: CtlFormula) -> CtlVerdict:
    """A run planned as the LTL mission ``phi`` of ``E phi``: the temporal verifier."""
    if parsed.path is None or parsed.quantifier != "E":
        raise PlanFileError("an LTL-planned CTL file needs a formula E phi", field="ctl.formula")
    temporal = raw.get("temporal")
    mission = temporal.get("mission") if isinstance(temporal, dict) else None
    want = _ltl_of(scenario, parsed.path)
    got = parse_ltl(
        str(mission),
        scenario.region_names,
        robots=scenario.robot_names,
        types=scenario.type_names,
        source="plan file",
    )
    problems = []
    if str(got) != str(want):
        problems.append(f"the plan's mission {got} is not the path formula {want}")
    tv = verify_plan_document(scenario, raw)
    if not tv.ok:
        problems += list(tv.problems)
    checks = (
        f"the timed trajectories satisfy {want} (temporal verifier): a witness of E ({want})",
    )
    return CtlVerdict(not problems, checks, tuple(problems))
