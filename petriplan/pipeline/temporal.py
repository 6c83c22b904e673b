"""The whole road for a temporal mission: scenario -> cells -> net -> automaton -> planner ->
runs -> timed trajectories -> temporal verification.

:func:`plan_ltl_mission` is what the command line calls for ``--ltl``, ``--regex``,
``--buchi`` and ``--omega-regex``.  Like :func:`petriplan.pipeline.plan_mission`, a plan is
reported only after the independent verifier (:mod:`petriplan.verify.temporal`) has accepted the
team's word read off the continuous, timed trajectories.

Trajectories of temporal plans go from cell centroid to cell centroid through the midpoint of
the shared edge (face, in 3D), on the synchronised time law of :mod:`petriplan.paths.timing`:
at every marking of the plan every robot is inside its cell (at its centroid, or still at its
start before its first move; a robot that never moves stays at its start), so the team's
observation there is exactly the marking's letter, and in each step the one robot that changes
its letter shows the crossing letter on the shared edge (the word of
:mod:`petriplan.planners.temporal.common`).  A lasso plan's robots go to their first centroid
first, since its cycle starts and ends at the centroids.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal, NamedTuple, get_args

import numpy as np

from petriplan.errors import InputError, InternalError, ScenarioError, SpecError
from petriplan.geometry import CellComplex, decompose
from petriplan.io.plan_json import read_timed_rows
from petriplan.paths.timing import timed_waypoints
from petriplan.paths.trajectories import Trajectory
from petriplan.petri.colours import selector_net, task_region
from petriplan.petri.team import TeamModel, team_model
from petriplan.pipeline.boolean import (
    planning_scenario,
    task_automata,
    with_tasks_said,
    with_zones,
)
from petriplan.pipeline.stages import stage
from petriplan.planners.temporal.common import SUFFIXES, LtlPlan, Suffix, suffix_lasso, team_letters
from petriplan.planners.temporal.options import COLLISIONS, Collisions, LtlPetriOptions, Method
from petriplan.planners.temporal.petri import plan_ltl_petri
from petriplan.planners.temporal.product import ProductCollisions, ProductOptions, plan_product
from petriplan.planners.temporal.stats import ProductStats, TemporalStats
from petriplan.scenario.team import ZONE_PREFIX
from petriplan.solve import SolveOptions
from petriplan.spec.automata import (
    Automaton,
    accepts_lasso,
    count_proposition,
    letter_names,
    proposition_problem,
    with_eventually,
)
from petriplan.spec.hoa import read_hoa, to_hoa
from petriplan.verify.temporal import (
    TemporalVerdict,
    observed_regions,
    robot_propositions,
    selectors_of,
    verify_timed,
)

__all__ = [
    "KINDS",
    "MissionKind",
    "PLANNERS",
    "Planner",
    "LtlMissionResult",
    "parse_mission",
    "plan_ltl_mission",
    "plan_temporal",
    "summary_lines",
    "centroid_trajectories",
    "temporal_net",
    "ltl_plan_document",
    "verify_plan_document",
    "task_problems_lasso",
    "with_tasks_checked",
]

#: how a temporal mission is written: LTL (Spot syntax), a regular expression, a HOA automaton,
#: an omega-regular expression
MissionKind = Literal["ltl", "regex", "hoa", "omega"]
KINDS: tuple[MissionKind, ...] = get_args(MissionKind)
#: the Petri-net planner or the transition-system x Büchi product baseline
Planner = Literal["petri", "product"]
PLANNERS: tuple[Planner, ...] = get_args(Planner)


@dataclass(frozen=True, eq=False)
class LtlMissionResult:
    """A temporal mission planned and verified (:func:`plan_ltl_mission`).

    Attributes
    ----------
    scenario
        The scenario (2D or 3D).
    decomposition : CellComplex
        Its cells.
    model : TeamModel
        The team's Petri net.
    kind : {"ltl", "regex", "hoa", "omega"}
        How the mission was written.
    spec
        The parsed mission: an ``LtlFormula``, a ``RegularMission``, (hoa) an
        :class:`Automaton` or an ``OmegaRegularMission``.
    automaton : Automaton
        The mission's Büchi automaton.
    planner : {"petri", "product"}
        The planner that made the plan.
    plan : LtlPlan
        The plan (its status says whether there is one).
    paths, trajectories, timed : tuple or None
        Per robot, the waypoints of the prefix, its trajectory, and its rows [t, x, y(, z)] on
        the team's clock (None without a plan).
    cycle_paths, timed_cycle : tuple or None
        For a plan with a suffix cycle, per robot, one period (times continue the prefix's).
    verdict : TemporalVerdict or None
        The verifier's judgement of the timed trajectories (None without a plan).
    timings : dict
        Seconds of each stage (automaton, decomposition, planning, verification).
    speed : float
        The robots' speed of the time law (units per second).
    tasks : mapping
        The robots' own tasks (robot name -> the task as given), planned with the mission.
    """

    scenario: Any
    decomposition: CellComplex
    model: TeamModel
    kind: MissionKind
    spec: Any
    automaton: Automaton
    planner: Planner
    plan: LtlPlan
    paths: tuple[np.ndarray, ...] | None
    trajectories: tuple[Trajectory, ...] | None
    timed: tuple[np.ndarray, ...] | None
    cycle_paths: tuple[np.ndarray, ...] | None
    timed_cycle: tuple[np.ndarray, ...] | None
    verdict: TemporalVerdict | None
    timings: dict
    speed: float
    tasks: Mapping[str, str] = dataclasses.field(default_factory=dict)

    @property
    def spec_text(self) -> str:
        if isinstance(self.spec, Automaton):
            return f"Büchi automaton {self.spec.source}"
        return str(self.spec)

    @property
    def classification(self) -> dict:
        """What kind of mission it is and what the planners guarantee for it."""
        from petriplan.spec.ltl import LtlFormula, guarantee_text

        if isinstance(self.spec, LtlFormula):
            return {
                "class": self.spec.mp_class,
                "cosafe": self.spec.cosafe,
                "stutter_invariant": self.spec.stutter_invariant,
                "guarantee": guarantee_text(self.spec),
            }
        cosafe = self.automaton.cosafe
        what = {
            "regex": "a regular expression",
            "omega": "an omega-regular expression",
        }.get(self.kind, "a Büchi automaton")
        if cosafe:
            text = (
                f"{what} with a co-safe language: a finite plan; the robots stop at its end and "
                "a prefix of the team's word is accepted"
            )
        else:
            text = (
                f"{what}: the plan ends with the robots stopped (the last observation repeated "
                "forever) or in a suffix cycle repeated forever"
            )
        return {
            "class": "guarantee" if cosafe else "unknown",
            "cosafe": cosafe,
            "stutter_invariant": self.automaton.stutter_invariant,
            "guarantee": text,
        }


def parse_mission(
    scenario: Any, spec: str | Automaton, kind: MissionKind = "ltl", *, source: str | None = None
) -> tuple[Any, Automaton]:
    """The mission ``spec`` parsed and translated into its automaton.

    Parameters
    ----------
    scenario
        Its region names are the mission's propositions, and ``Y1@NAME`` for a region ``Y1``
        and a robot or type ``NAME`` of its team.
    spec : str or Automaton
        The mission's text (an :class:`Automaton` too for ``kind="hoa"``).
    kind : {"ltl", "regex", "hoa", "omega"}
        LTL (Spot syntax, needs Spot), a regular expression, a HOA automaton or an
        omega-regular expression (:mod:`petriplan.spec.omega`).
    source : str, optional
        Where the text came from, for error messages.

    Returns
    -------
    tuple
        ``(mission, automaton)``: the parsed mission (an ``LtlFormula``, a
        ``RegularMission``, the automaton itself or an ``OmegaRegularMission``) and its
        :class:`Automaton`.

    Raises
    ------
    SpecError
        For a text that does not parse or names a region, robot or type the scenario does
        not have.
    InputError
        For an unknown ``kind``.
    OptionalDependencyError
        When LTL needs Spot and it is missing.
    """
    names = scenario.region_names
    team = {"robots": scenario.robot_names, "types": scenario.type_names}
    if kind == "ltl":
        from petriplan.spec.ltl import ltl_automaton, parse_ltl

        f = parse_ltl(_text(spec, kind), names, source=source or "ltl", **team)
        return f, ltl_automaton(f)
    if kind == "regex":
        from petriplan.spec.regex import parse_regex, regex_automaton

        r = parse_regex(_text(spec, kind), names, source=source or "regex", **team)
        return r, regex_automaton(r)
    if kind == "omega":
        from petriplan.spec.omega import parse_omega_regex

        w = parse_omega_regex(_text(spec, kind), names, source=source or "omega_regex", **team)
        return w, w.automaton
    if kind == "hoa":
        aut = spec if isinstance(spec, Automaton) else read_hoa(spec, source=source or "<hoa>")
        _check_hoa(aut, scenario, source)
        return aut, aut
    raise InputError(
        f"unknown mission kind '{kind}' (choose ltl, regex, hoa or omega)", field="kind"
    )


def _check_hoa(aut: Automaton, scenario: Any, source: str | None) -> None:
    """The automaton's propositions are the scenario's regions (or ``Y1@NAME``)."""
    names = scenario.region_names
    problems = [
        (p, proposition_problem(p, names, scenario.robot_names, scenario.type_names))
        for p in aut.propositions
    ]
    unknown = [p for p, problem in problems if problem is not None]
    if not unknown:
        return
    selectors = [p for p in unknown if "@" in p and p.partition("@")[0] in names]
    if selectors:
        problem = dict(problems)[selectors[0]]
        message = problem[0] if problem is not None else ""
        raise SpecError(
            f"the automaton's proposition {selectors[0]!r}: {message}", source=source, field="AP"
        )
    raise SpecError(
        f"the automaton's proposition(s) {', '.join(repr(u) for u in unknown)} are not "
        f"regions of the scenario (its regions: {', '.join(names) or 'none'})",
        source=source,
        field="AP",
    )


def _text(spec: str | Automaton, kind: str) -> str:
    if not isinstance(spec, str):
        raise InputError(f"a mission of kind '{kind}' is text, not {type(spec).__name__}")
    return spec


def centroid_trajectories(
    decomposition,
    runs: np.ndarray,
    starts: np.ndarray,
    *,
    from_centroids: bool = False,
    direct_start: bool = False,
) -> tuple[Trajectory, ...]:
    """Per robot: its start, the centroid of its first cell, then for every move the midpoint
    of the shared edge and the centroid of the next cell, all reached in the step of the move
    (the start-to-centroid leg in step 1).  ``from_centroids``: the robots start at the
    centroids of their first cells (a suffix cycle).  ``direct_start``: a robot goes from its
    start straight to the midpoint of its first crossing (its cell is convex and shows one
    letter, so the word is the same) and a robot that never moves stays at its start."""
    d = decomposition
    out = []
    for r in range(runs.shape[0]):
        run = runs[r]
        c0 = int(run[0])
        if from_centroids:
            pts, steps = [d.centroids[c0]], [0]
        else:
            pts, steps = [np.asarray(starts[r], dtype=float)], [0]
            if not direct_start and np.linalg.norm(pts[0] - d.centroids[c0]) > 1e-12 * d.scale:
                pts.append(d.centroids[c0])
                steps.append(1)
        cell = c0
        for i in range(1, runs.shape[1]):
            nxt = int(run[i])
            if nxt == cell:
                continue
            pts.append(d.edge_midpoints[d.edge_index(cell, nxt)])
            steps.append(i)
            pts.append(d.centroids[nxt])
            steps.append(i)
            cell = nxt
        arr = np.array(pts, dtype=float)
        st = np.array(steps, dtype=np.int64)
        arr.setflags(write=False)
        st.setflags(write=False)
        out.append(Trajectory(arr, st))
    return tuple(out)


def _ending_at(trajectories, ends: np.ndarray) -> tuple[Trajectory, ...]:
    """``trajectories`` whose last point (the final cell's centroid) is replaced by ``ends``
    (points of the same convex cell: the word does not change)."""
    out = []
    for tr, end in zip(trajectories, ends, strict=True):
        if len(tr.points) > 1:
            pts = np.array(tr.points, dtype=float)
            pts[-1] = end
            pts.setflags(write=False)
            tr = Trajectory(pts, tr.steps)
        out.append(tr)
    return tuple(out)


def _stay_at_starts(trajectories, idle, starts) -> tuple[Trajectory, ...]:
    """``trajectories`` with the robots of ``idle`` standing at their starts."""
    out = list(trajectories)
    for r in idle:
        pts = np.asarray(starts[r], dtype=float).reshape(1, -1)
        st = np.zeros(1, dtype=np.int64)
        pts.setflags(write=False)
        st.setflags(write=False)
        out[r] = Trajectory(pts, st)
    return tuple(out)


def _check_starts(scenario, model: TeamModel, aut: Automaton) -> None:
    """The robots' starts must show the letters of their cells (a start on the boundary of a
    region the mission names would observe something the plan does not know)."""
    tl = team_letters(model, aut)
    obs = observed_regions(scenario, np.asarray(scenario.robots, dtype=float))
    names = list(scenario.region_names)
    props = {p for p in tl.propositions if count_proposition(p) is None}  # a count reads Y
    selectors = selectors_of(tl.propositions)
    for r, p in enumerate(model.robot_places):
        cell_regions = set(letter_names(int(tl.cell[p]), tl.propositions)) & props
        inside = [names[g] for g in np.flatnonzero(obs[r])]
        here = robot_propositions(scenario, r, inside, selectors) & props
        if here != cell_regions:
            bad = sorted(here ^ cell_regions)
            raise ScenarioError(
                f"robot {r} starts on the boundary of region {bad[0].partition('@')[0]}, which "
                "the mission names; "
                "move the start inside the region or away from it",
                source=getattr(scenario, "source", None),
                field=f"robots[{r}]",
            )


def temporal_net(
    scenario: Any,
    decomposition: CellComplex,
    aut: Automaton,
    tasks: Mapping[str, Automaton] | None = None,
) -> TeamModel:
    """The team's net for a temporal mission: the plain net when the team is one type that may
    go everywhere and neither the mission names a robot or type nor a robot has a task of its
    own, else the coloured net (:func:`~petriplan.petri.colours.selector_net`) with rows
    ``Y1@NAME`` for the selectors the automaton's propositions name, and ``#task:NAME`` (the
    places of robot NAME where it has read a good prefix of its task) for every task.

    Parameters
    ----------
    scenario
        The team (names, types, starts).
    decomposition : CellComplex
        The cells, with the hidden regions of the types' zones
        (:func:`~petriplan.pipeline.boolean.with_zones`).
    aut : Automaton
        The mission's automaton.
    tasks : mapping, optional
        Robot name -> its own (co-safe) task's automaton.
    """
    source = getattr(scenario, "source", None)
    base = team_model(decomposition, scenario.robots, source=source)
    selectors = selectors_of(aut.propositions)
    zones = any(n.startswith(ZONE_PREFIX) for n in decomposition.region_names)
    if not selectors and not zones and not tasks and len(set(scenario.robot_types)) <= 1:
        return base
    names, types = scenario.robot_names, scenario.robot_types
    return selector_net(base, decomposition, selectors, names, types, tasks=tasks, good_prefix=True)


class _Motion(NamedTuple):
    """The continuous motion of a plan: per robot, waypoints, trajectories and timed rows of
    the prefix and (a lasso) of one period of the cycle."""

    paths: tuple[np.ndarray, ...]
    trajectories: tuple[Trajectory, ...]
    timed: tuple[np.ndarray, ...]
    cycle_paths: tuple[np.ndarray, ...] | None
    timed_cycle: tuple[np.ndarray, ...] | None


def _motion(
    dec: CellComplex,
    model: TeamModel,
    plan: LtlPlan,
    scenario: Any,
    speed: float,
    margin: float,
) -> _Motion:
    """Centroid-to-centroid trajectories of ``plan`` (see the module docstring), timed."""
    stage("paths")
    if plan.runs is None:
        raise InternalError("a plan without robot runs")
    runs = model.cell_of(plan.runs)  # places of a coloured net stand for cells
    starts = np.asarray(scenario.robots, dtype=float)
    # a lasso's cycle starts at the centroids, so its prefix must end there
    cycle_runs = None if plan.cycle_runs is None else model.cell_of(plan.cycle_runs)
    trajs = centroid_trajectories(dec, runs, starts, direct_start=cycle_runs is None)
    if cycle_runs is None:  # robots that end in one cell end at distinct points of it
        from petriplan.paths.ends import end_points

        ends = end_points(dec, runs, starts, radius=margin)
        trajs = _ending_at(trajs, ends)
        timed = tuple(timed_waypoints(trajs, scenario.robot_speeds(speed)))
        return _Motion(tuple(t.points for t in trajs), trajs, timed, None, None)
    ctr = centroid_trajectories(dec, cycle_runs, starts, from_centroids=True)
    # a robot that moves neither in the prefix nor in the cycle stays at its start
    idle = [
        r
        for r in range(scenario.n_robots)
        if (runs[r] == runs[r, 0]).all() and (cycle_runs[r] == runs[r, 0]).all()
    ]
    trajs = _stay_at_starts(trajs, idle, starts)
    ctr = _stay_at_starts(ctr, idle, starts)
    timed, shifted = lasso_timed(trajs, ctr, scenario.robot_speeds(speed))
    cycle_paths = tuple(t.points for t in ctr)
    return _Motion(tuple(t.points for t in trajs), trajs, timed, cycle_paths, shifted)


def lasso_timed(
    prefix: Sequence[Trajectory], cycle: Sequence[Trajectory], speeds: Sequence[float]
) -> tuple[tuple[np.ndarray, ...], tuple[np.ndarray, ...]]:
    """A lasso's timed rows: the prefix's, and one period of the cycle's, which starts when
    the last robot ends its prefix (the team enters the cycle together)."""
    timed = tuple(timed_waypoints(prefix, speeds))
    t_end = max(float(t[-1, 0]) for t in timed)
    shifted = []
    for t in timed_waypoints(cycle, speeds):
        t = t.copy()
        t[:, 0] += t_end
        shifted.append(t)
    return timed, tuple(shifted)


def _verified(
    scenario: Any, mission: Any, motion: _Motion, tasks: Mapping[str, Automaton]
) -> TemporalVerdict:
    """The verifier's verdict on the timed trajectories (and every robot's own task on its
    path); a plan it rejects is a bug."""
    stage("verify")
    verdict = verify_timed(scenario, mission, motion.timed, cycle=motion.timed_cycle)
    verdict = with_tasks_checked(verdict, scenario, motion.timed, motion.timed_cycle, tasks)
    if not verdict.ok:
        raise InternalError(
            "the planner produced a plan that fails temporal verification: "
            + "; ".join(verdict.problems)
        )
    return verdict


def task_problems_lasso(
    scenario: Any,
    paths: Any,
    cycles: Any,
    tasks: Mapping[str, Automaton],
) -> list[str]:
    """A line for every robot whose path (then its cycle forever, or its last point) does not
    do its own task: its word read off the path (:func:`~petriplan.verify.team.robot_word`)
    is not accepted by the task's automaton.

    Parameters
    ----------
    scenario
        The team.
    paths : sequence of (n, d) arrays
        Every robot's prefix (waypoints, or timed rows whose first column is dropped).
    cycles : sequence of arrays or None
        One period of every robot's cycle (None: the robots stay at their last points).
    tasks : mapping
        Robot name -> its task's automaton.
    """
    from petriplan.verify.team import robot_word, task_problems

    if cycles is None:
        return task_problems(scenario, list(paths), tasks)
    out = []
    for name, aut in tasks.items():
        r = list(scenario.robot_names).index(name)
        word = robot_word(scenario, np.asarray(paths[r], dtype=float), aut)
        cycle = robot_word(scenario, np.asarray(cycles[r], dtype=float), aut)[1:]
        if not accepts_lasso(aut, word, cycle):
            shown = " ".join(
                "{" + ",".join(letter_names(x, aut.propositions)) + "}" for x in word[:12]
            )
            out.append(
                f"robot {name} does not do its task '{aut.source}' (it reads {shown}, then its "
                "cycle forever)"
            )
    return out


def with_tasks_checked(
    verdict: TemporalVerdict,
    scenario: Any,
    timed: Any,
    timed_cycle: Any,
    tasks: Mapping[str, Automaton],
) -> TemporalVerdict:
    """``verdict`` with the robots' own tasks checked on their timed trajectories (rows
    ``[t, x, y(, z)]``; a failed task is a problem of the verdict)."""
    if not tasks:
        return verdict
    paths = [np.asarray(t, dtype=float)[:, 1:] for t in timed]
    cycles = (
        None if timed_cycle is None else [np.asarray(t, dtype=float)[:, 1:] for t in timed_cycle]
    )
    problems = task_problems_lasso(scenario, paths, cycles, tasks)
    if not problems:
        return verdict
    return dataclasses.replace(verdict, ok=False, problems=(*verdict.problems, *problems))


def _cosafe_tasks(
    scenario: Any, tasks: Mapping[str, str | Automaton] | None
) -> dict[str, Automaton]:
    """The robots' own tasks as automata; a temporal plan may go on forever, so only co-safe
    tasks (done once a good prefix is read) are planned."""
    automata = task_automata(scenario, tasks)
    for name, aut in automata.items():
        if not aut.cosafe:
            raise InputError(
                f"the task of robot {name}, '{aut.source}', is not co-safe: with a temporal "
                "mission a robot's task must be done after finitely many steps (a guarantee "
                "formula such as F (Pick & F Drop)); plan it with a Boolean mission (`spec`), "
                "where the robots stop, or make it part of the temporal mission",
                field="tasks",
            )
    return automata


def _plan(
    model: TeamModel,
    aut: Automaton,
    planner: Planner,
    petri: LtlPetriOptions | None,
    product: ProductOptions | None,
    tasks: Mapping[str, Automaton],
) -> LtlPlan:
    """The chosen planner's plan for ``aut``, its message saying the robots' own tasks."""
    if planner == "petri":
        plan = plan_ltl_petri(model, aut, petri)
    else:
        plan = plan_product(model, aut, product)
    return with_tasks_said(plan, tasks)


def _check_arguments(planner: str, speed: float) -> None:
    if planner not in PLANNERS:
        raise InputError(f"unknown planner '{planner}' (choose petri or product)", field="planner")
    if not (np.isfinite(speed) and speed > 0):
        raise InputError(f"the speed must be a positive number, not {speed}", field="speed")


def plan_ltl_mission(
    scenario: Any,
    spec: str | Automaton,
    *,
    kind: MissionKind = "ltl",
    planner: Planner = "petri",
    decomposition: str | None = None,
    cell_size: float | None = None,
    max_cells: int | None = None,
    petri: LtlPetriOptions | None = None,
    product: ProductOptions | None = None,
    speed: float = 1.0,
    radius: float | None = None,
    source: str | None = None,
    tasks: Mapping[str, str | Automaton] | None = None,
) -> LtlMissionResult:
    """Plan ``scenario`` for a temporal mission and verify the plan on the timed trajectories.

    Parameters
    ----------
    scenario
        A 2D or 3D scenario.
    spec : str or Automaton
        LTL (``kind="ltl"``, Spot syntax, needs Spot), a regular expression (``"regex"``,
        :mod:`petriplan.spec.regex`), a Büchi automaton in HOA format (``"hoa"``: its text,
        or an :class:`Automaton`) or an omega-regular expression (``"omega"``,
        :mod:`petriplan.spec.omega`).
    kind : {"ltl", "regex", "hoa", "omega"}
        How ``spec`` is written.
    planner : {"petri", "product"}
        The Petri-net planner (:mod:`petriplan.planners.temporal.petri`, options ``petri``) or
        the transition-system baseline (:mod:`~petriplan.planners.temporal.product`, options
        ``product``).
    decomposition, cell_size, max_cells
        The cell decomposition (default: the scenario's).
    petri, product : LtlPetriOptions or ProductOptions, optional
        The chosen planner's options.
    speed : float
        Units per second: the time law of the ``timed`` trajectories.
    radius : float, optional
        Grows the obstacles for planning, as in :func:`petriplan.pipeline.plan_mission`
        (default: the scenario's ``robot_radius``).
    source : str, optional
        Where ``spec`` came from, for error messages.
    tasks : mapping, optional
        Robot name -> its own co-safe task (LTL or an automaton), planned with the mission
        (default: the scenario's ``tasks``; see docs/teams.md).

    Returns
    -------
    LtlMissionResult
        An infeasible mission or a limit is the plan's status.

    Raises
    ------
    InputError
        For bad input (:class:`InternalError` when a plan fails the temporal verification).
    """
    _check_arguments(planner, speed)
    t0 = time.perf_counter()
    stage("automaton")
    mission, aut = parse_mission(scenario, spec, kind, source=source)
    automata = _cosafe_tasks(scenario, tasks)
    planned = with_eventually(aut, [task_region(n) for n in automata])
    t1 = time.perf_counter()
    stage("decompose")
    scenario, planning, margin = planning_scenario(scenario, radius)
    planning = with_zones(scenario, planning)
    dec = decompose(planning, decomposition, cell_size=cell_size, max_cells=max_cells)
    stage("net")
    model = temporal_net(scenario, dec, aut, automata)
    _check_starts(scenario, model, aut)
    t2 = time.perf_counter()
    stage("solve")
    plan = _plan(model, planned, planner, petri, product, automata)
    t3 = time.perf_counter()
    motion = _motion(dec, model, plan, scenario, speed, margin) if plan.has_plan else None
    verdict = _verified(scenario, mission, motion, automata) if motion is not None else None
    stages = ("automaton", "decompose", "plan", "verify")
    ts = (t0, t1, t2, t3, time.perf_counter())
    timings = {f"{n}_seconds": b - a for n, a, b in zip(stages, ts[:-1], ts[1:], strict=True)}
    return LtlMissionResult(
        scenario,
        dec,
        model,
        kind,
        mission,
        aut,
        planner,
        plan,
        motion.paths if motion else None,
        motion.trajectories if motion else None,
        motion.timed if motion else None,
        motion.cycle_paths if motion else None,
        motion.timed_cycle if motion else None,
        verdict,
        timings,
        float(speed),
        {n: a.source for n, a in automata.items()},
    )


def _rows(a) -> list[list[float]]:
    return [[float(v) for v in row] for row in np.asarray(a)]


def ltl_plan_document(result: LtlMissionResult) -> dict:
    """The plan file (``petriplan-plan/1``) of a temporal mission: the Boolean planner's
    document (:func:`petriplan.io.plan_json.plan_document`) plus, per robot, ``timed`` (and for
    a lasso ``cycle_cells``, ``cycle_path``, ``timed_cycle``), and a top-level ``temporal``
    entry (see docs/ltl.md)."""
    from petriplan.io.plan_json import jsonable, plan_document

    doc = plan_document(result, speed=result.speed)
    plan = result.plan
    cycle_runs, cycle_paths, timed_cycle = plan.cycle_runs, result.cycle_paths, result.timed_cycle
    if plan.has_plan and cycle_runs is not None:  # "timed" is the Boolean document's, same clock
        if cycle_paths is None or timed_cycle is None:
            raise InternalError("a lasso plan without the trajectories of its cycle")
        for r, entry in enumerate(doc["robots"]):
            entry["cycle_cells"] = [int(c) for c in result.model.cell_of(cycle_runs[r])]
            entry["cycle_path"] = _rows(cycle_paths[r])
            entry["timed_cycle"] = _rows(timed_cycle[r])
    temporal = {
        "kind": result.kind,
        "mission": result.spec_text if result.kind != "hoa" else to_hoa(result.spec),
        **result.classification,
        "planner": result.planner,
        "automaton_states": result.automaton.n_states,
        "propositions": list(result.automaton.propositions),
        "lasso": bool(plan.has_plan and plan.is_lasso),
        "speed": result.speed,
    }
    if result.verdict is not None:
        temporal["word"] = [list(x) for x in result.verdict.word]
        temporal["word_times"] = list(result.verdict.times)
        temporal["cycle_word"] = [list(x) for x in result.verdict.cycle]
    doc["temporal"] = jsonable(temporal)
    return doc


def plan_temporal(
    scenario: Any,
    *,
    ltl: str | None = None,
    regex: str | None = None,
    buchi: str | None = None,
    omega_regex: str | None = None,
    planner: Planner = "petri",
    collisions: Collisions | None = None,
    k: int | None = None,
    k_max: int | None = None,
    time_limit_s: float | None = None,
    lam: float | None = None,
    mu: float | None = None,
    solver: SolveOptions | None = None,
    suffix: Suffix | None = None,
    method: Method | None = None,
    decomposition: str | None = None,
    cell_size: float | None = None,
    max_cells: int | None = None,
    max_variables: int | None = None,
    max_states: int | None = None,
    radius: float | None = None,
    speed: float = 1.0,
    tasks: Mapping[str, str | Automaton] | None = None,
) -> LtlMissionResult:
    """The command line's entry point: a temporal mission planned with the options of
    ``petriplan plan``.

    Parameters
    ----------
    scenario
        A 2D or 3D scenario.
    ltl, regex, buchi, omega_regex : str, optional
        Exactly one: an LTL formula, a regular expression, the path of a HOA file or an
        omega-regular expression.
    planner : {"petri", "product"}
        The Petri-net planner or the product baseline.
    collisions : {"soft", "hard"}, optional
        Hard: at most one robot per cell (the product's ``"avoid"``).
    k, k_max, lam, mu, suffix, method, max_variables, solver
        The Petri-net planner's options (:class:`LtlPetriOptions`); ``suffix`` applies to the
        product too (its ``lasso``), the others only to the Petri-net planner.
    time_limit_s : float, optional
        Wall-clock cap of the whole planner.
    max_states : int, optional
        The product's cap on its states.
    decomposition, cell_size, max_cells, radius, speed, tasks
        As in :func:`plan_ltl_mission`.

    The options left None are the planners' defaults.

    Returns
    -------
    LtlMissionResult

    Raises
    ------
    InputError
        For bad input (an option of the other planner included).
    """
    kind, value, source = _mission_text(
        (("ltl", ltl), ("regex", regex), ("buchi", buchi), ("omega_regex", omega_regex)),
        collisions,
    )
    petri = product = None
    if planner == "petri":
        petri = _petri_options(
            collisions, k, k_max, time_limit_s, lam, mu, solver, suffix, method, max_variables
        )
    elif planner == "product":
        product = _product_options(collisions, k, k_max, time_limit_s, suffix, method, max_states)
    return plan_ltl_mission(
        scenario,
        value,
        kind=kind,
        planner=planner,
        decomposition=decomposition,
        cell_size=cell_size,
        max_cells=max_cells,
        petri=petri,
        product=product,
        speed=speed,
        radius=radius,
        source=source,
        tasks=tasks,
    )


#: the mission kind of each option of :func:`plan_temporal`
_OPTION_KINDS: dict[str, MissionKind] = {
    "ltl": "ltl",
    "regex": "regex",
    "buchi": "hoa",
    "omega_regex": "omega",
}


def _mission_text(
    options: tuple[tuple[str, str | None], ...], collisions: Collisions | None
) -> tuple[MissionKind, str, str]:
    """``(kind, text, source)`` of the one mission option given (a HOA file read), the
    collision mode checked on the way."""
    given = [(n, v) for n, v in options if v is not None]
    if len(given) != 1:
        raise InputError(
            "give exactly one of `ltl`, `regex` and `buchi`, or `omega_regex`", field="mission"
        )
    option, value = given[0]
    if collisions is not None and collisions not in COLLISIONS:
        raise InputError(
            f"unknown collision mode '{collisions}' (choose soft or hard)", field="collisions"
        )
    kind = _OPTION_KINDS[option]
    source = option  # errors in the text cite the option that gave it
    if kind == "hoa":
        if not str(value).strip():
            raise InputError("give the path of a HOA file", field="buchi")
        from petriplan.files.text import read_text

        source = str(value)
        value = read_text(value, field="buchi")
    return kind, str(value), source


def _given(**options: Any) -> dict[str, Any]:
    """The options that are not None (the others keep the planner's defaults)."""
    return {name: v for name, v in options.items() if v is not None}


def _petri_options(
    collisions: Collisions | None,
    k: int | None,
    k_max: int | None,
    time_limit_s: float | None,
    lam: float | None,
    mu: float | None,
    solver: SolveOptions | None,
    suffix: Suffix | None,
    method: Method | None,
    max_variables: int | None,
) -> LtlPetriOptions:
    return LtlPetriOptions(
        k=k,
        k_max=k_max,
        **_given(
            lam=lam,
            mu=mu,
            collisions=collisions,
            suffix=suffix,
            method=method,
            solver=solver,
            time_limit_s=time_limit_s,
            max_variables=max_variables,
        ),
    )


#: the product planner's name of each collision mode
_PRODUCT_COLLISIONS: dict[Collisions, ProductCollisions] = {"soft": "ignore", "hard": "avoid"}


def _product_options(
    collisions: Collisions | None,
    k: int | None,
    k_max: int | None,
    time_limit_s: float | None,
    suffix: Suffix | None,
    method: Method | None,
    max_states: int | None,
) -> ProductOptions:
    if suffix is not None and suffix not in SUFFIXES:  # the Petri-net planner's options check it
        raise InputError(
            f"unknown suffix {suffix!r} (choose one of {', '.join(SUFFIXES)})", field="suffix"
        )
    if method not in (None, "auto"):
        raise InputError("`method` applies to the Petri-net planner", field="method")
    if k is not None or k_max is not None:
        raise InputError("`k` and `k_max` apply to the Petri-net planner", field="k")
    return ProductOptions(
        **_given(
            collisions=None
            if collisions is None
            else "avoid"
            if collisions == "hard"
            else "ignore",
            time_limit_s=time_limit_s,
            max_states=max_states,
            lasso=None if suffix is None else suffix_lasso(suffix),
        )
    )


def summary_lines(result: LtlMissionResult) -> list[str]:
    """Human-readable lines about a temporal plan (the command line prints them)."""
    c = result.classification
    plan = result.plan
    st = plan.stats
    lines = [
        f"mission   {result.kind}: {result.spec_text}",
        f"class     {c['class']}{' (co-safe)' if c['cosafe'] else ''}; {c['guarantee']}",
        f"automaton {result.automaton.n_states} states, {result.automaton.n_edges} edges",
        f"planner   {result.planner} ({plan.method}); status {plan.status.value}: {plan.message}",
    ]
    prod = st if isinstance(st, ProductStats) else None
    size = None if prod is None else prod.size
    if prod is not None and size is not None and size.product_states is not None:
        lines.append(
            f"product   {size.team_states:,} team states, {size.product_states:,} "
            f"product states, {size.product_edges or 0:,} edges, "
            f"{prod.memory_mb_estimated:.1f} MB"
        )
    if plan.has_plan:
        dist = st.metrics.distance if st.metrics is not None else None
        dist = 0.0 if dist is None else dist
        cyc = st.cycle if isinstance(st, TemporalStats) else None
        tail = f" + a cycle of {cyc.distance:.4g} repeated forever" if cyc is not None else ""
        lines.append(f"plan      k = {plan.k} steps, distance {dist:.4g}{tail}")
        if result.verdict is not None:
            lines.append(f"verified  {result.verdict.summary()}")
            word = " ".join("{" + ",".join(x) + "}" for x in result.verdict.word[:16])
            more = " ..." if len(result.verdict.word) > 16 else ""
            lines.append(f"word      {word}{more}")
            if result.verdict.cycle:
                lines.append(
                    "cycle     " + " ".join("{" + ",".join(x) + "}" for x in result.verdict.cycle)
                )
    return lines


def verify_plan_document(scenario, raw: dict) -> TemporalVerdict:
    """Judge a temporal plan file (the ``raw`` JSON of :func:`ltl_plan_document`) on the
    scenario: its ``timed`` (and ``timed_cycle``) trajectories against its ``temporal``
    mission.  Raises :class:`InputError` (a :class:`~petriplan.errors.PlanFileError`) for a
    file without them."""
    from petriplan.errors import PlanFileError

    temporal = raw.get("temporal")
    if not isinstance(temporal, dict) or temporal.get("kind") not in KINDS:
        raise PlanFileError(
            "not a temporal plan: missing 'temporal' with a 'kind'", field="temporal"
        )
    mission = temporal.get("mission")
    if not isinstance(mission, str):
        raise PlanFileError("missing the mission text", field="temporal.mission")
    spec, _aut = parse_mission(scenario, mission, temporal["kind"], source="plan file")
    robots = raw.get("robots") or []
    timed, cycle = read_timed_rows(raw)
    if not timed:
        raise PlanFileError("the plan has no robots (no plan was found)", field="robots")
    verdict = verify_timed(scenario, spec, timed, cycle=cycle)
    given = [(r.get("name"), r.get("task")) for r in robots if r.get("task") is not None]
    if not given:
        return verdict
    own: dict[str, str | Automaton] = {}
    for name, task in given:
        if not (isinstance(name, str) and isinstance(task, str)):
            raise PlanFileError(
                "a robot's 'task' is LTL text, with the robot's 'name'", field="robots"
            )
        own[name] = task
    tasks = task_automata(scenario, own)
    if verdict.problems and not verdict.word:  # trajectories too broken to read
        return verdict
    return with_tasks_checked(verdict, scenario, timed, cycle, tasks)
