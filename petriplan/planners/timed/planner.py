"""The MITL planner: the time-expanded network of :mod:`~petriplan.planners.timed.model`, the
formula's rows of :mod:`~petriplan.planners.timed.encode`, one MILP on HiGHS, and the flow
split into every robot's timed moves.

Before any MILP, every top-level conjunct ``F[a,b] R`` (``R`` an atom) is checked against the
fastest arrival of any robot into ``R`` in the model (shortest times over the start leg and
the half-moves, not rounded): beyond ``b`` the mission is infeasible, and the plan's message
says how far ``R`` is.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InputError
from petriplan.planners.result import NetSize, PlanMetrics, PlanStatus
from petriplan.planners.timed.encode import (
    AtomRows,
    MilpBuilder,
    TooLarge,
    ceil_steps,
    encode_formula,
    floor_steps,
    grid_form,
    subformulas,
)
from petriplan.planners.timed.model import (
    Arcs,
    ClassNetwork,
    RobotClass,
    TimedTeam,
    arrival_times,
    class_network,
    directed_arcs,
    occupancy,
    robot_classes,
    start_steps,
)
from petriplan.planners.timed.motion import Motion, robot_motion
from petriplan.planners.timed.options import (
    DEFAULT_MAX_STEPS,
    TimedOptions,
    TimedPlan,
    TimedStats,
    nice_step,
)
from petriplan.solve import MilpStatus, SolveOptions, solve
from petriplan.spec.mitl import (
    INF,
    Always,
    And,
    Atom,
    Const,
    Eventually,
    Interval,
    Mitl,
    Not,
    Or,
    Until,
    atoms,
    conjuncts,
    nnf,
    subterms,
)

__all__ = [
    "METHOD",
    "Grid",
    "GridStats",
    "Prepared",
    "atom_parts",
    "default_dt",
    "finite_horizon",
    "plan_timed",
    "prepare",
    "motion_plan",
    "status_plan",
]

METHOD = "mitl-grid-milp"


def finite_horizon(t: Mitl) -> float:
    """:func:`~petriplan.spec.mitl.horizon` with every unbounded interval counted from its
    start ``a`` (seconds)."""
    if isinstance(t, (Const, Atom)):
        return 0.0
    if isinstance(t, Not):
        return finite_horizon(t.child)
    if isinstance(t, (And, Or)):
        return max((finite_horizon(c) for c in t.children), default=0.0)
    end = t.interval.hi if t.interval.bounded else t.interval.lo
    if isinstance(t, (Eventually, Always)):
        return end + finite_horizon(t.child)
    return end + max(finite_horizon(t.left), finite_horizon(t.right))


def shortest_interval(t: Mitl) -> float:
    """The shortest ``b - a > 0`` of the formula's bounded intervals (``inf`` without)."""
    spans = [
        x.interval.hi - x.interval.lo
        for x in subterms(t)
        if isinstance(x, (Eventually, Always, Until)) and x.interval.bounded
    ]
    return min((w for w in spans if w > 0), default=INF)


def default_dt(tree: Mitl, crossing_s: float) -> float:
    """The default step: ``(finite horizon + crossing_s) / DEFAULT_MAX_STEPS`` and at most half
    the shortest interval, rounded down to 1, 2, 2.5 or 5 times a power of ten."""
    span = finite_horizon(tree) + crossing_s
    dt = span / DEFAULT_MAX_STEPS if span > 0 else 1.0
    return nice_step(min(dt, shortest_interval(tree) / 2))


@dataclass(frozen=True, eq=False)
class Grid:
    """The grid's step (seconds), its number of steps, and every robot's start-leg steps."""

    dt: float
    steps: int
    start_steps: np.ndarray


def _grid(
    d: Any, arcs: Arcs, team: TimedTeam, tree: Mitl, options: TimedOptions, crossing_s: float
) -> Grid:
    """The step (given or :func:`default_dt`) and the number of steps (the given horizon, or
    the formula's finite horizon plus the longest grid time of any robot to any cell)."""
    dt = options.dt_s if options.dt_s is not None else default_dt(tree, crossing_s)
    s_r = start_steps(team, np.asarray(d.centroids, dtype=float), dt, d.scale)
    if options.horizon_s is not None:
        steps = math.ceil(options.horizon_s / dt - 1e-9)
    else:
        reach = 0.0
        for r in range(team.n_robots):
            at, _ = arrival_times(d, arcs, team, r, dt)
            fin = at[np.isfinite(at)]
            reach = max(reach, float(fin.max()) if len(fin) else 0.0)
        steps = math.ceil(finite_horizon(tree) / dt - 1e-9) + int(reach) + 1
    return Grid(dt, max(steps, int(s_r.max(initial=0)) + 1, 1), s_r)


def atom_parts(d: Any, name: str) -> tuple[np.ndarray, str | None]:
    region, _, who = name.partition("@")
    if region not in d.region_names:
        raise InputError(
            f"the formula names {region!r}, which is not a region "
            f"(regions: {', '.join(n for n in d.region_names if not n.startswith('~'))})",
            field="mitl",
        )
    return np.asarray(d.labels)[:, d.region_names.index(region)].astype(bool), who or None


def _deadlines(
    d: Any, team: TimedTeam, tree: Mitl, entered: list[np.ndarray]
) -> tuple[dict[str, float], str | None]:
    """The fastest arrival into every atom of a top-level ``F[a,b] R``; a message when one is
    beyond its deadline."""
    fastest: dict[str, float] = {}
    for c in conjuncts(tree):
        if not (isinstance(c, Eventually) and isinstance(c.child, Atom) and c.interval.bounded):
            continue
        name = c.child.name
        mask, who = atom_parts(d, name)
        robots = team.selected(who)
        best = min((float(entered[r][mask].min(initial=INF)) for r in robots), default=INF)
        fastest[name] = best
        whom = "robot" if who is None else f"robot of {who}"
        if best == INF:
            return fastest, f"no {whom} can reach {name}"
        if best > c.interval.hi * (1 + 1e-12) + 1e-9:
            return fastest, (
                f"{name} is {best:.1f} s away from the nearest {whom} along the cells' centroids "
                f"and edge midpoints (deadline {c.interval.hi:g} s)"
            )
    return fastest, None


def plan_timed(
    decomposition: Any, team: TimedTeam, formula: Mitl, options: TimedOptions | None = None
) -> TimedPlan:
    """Plan the MITL ``formula`` (a tree of :mod:`petriplan.spec.mitl`) for ``team`` on the
    cells of ``decomposition``.

    Returns
    -------
    TimedPlan
        Status, message, the robots' moves and timed rows; infeasible deadlines, an
        infeasible MILP and the limits are statuses.

    Raises
    ------
    InputError
        For a region the decomposition does not have, a negated until, or hard collisions with
        two robots in one start cell.
    """
    t0 = time.perf_counter()
    options = options or TimedOptions()
    d = decomposition
    pre = prepare(d, team, formula, options)
    grid, tree, stats, fastest = pre.grid, pre.tree, pre.stats, pre.fastest
    if pre.late is not None:
        return status_plan(PlanStatus.INFEASIBLE, pre.late, grid, stats.done(t0), fastest)
    if options.collisions == "hard":
        _distinct_starts(team)
    nets = _networks(d, team, pre.arcs, pre.classes, grid)
    estimate = sum(n.n_columns for n in nets) + subformulas(tree) * (grid.steps + 1)
    try:
        if estimate > options.max_variables:
            raise TooLarge(estimate)
        built = _build(d, team, nets, grid, tree, options)
    except TooLarge as exc:
        msg = (
            f"the MILP on the `dt` = {grid.dt:g} s grid ({grid.steps} steps) needs at least "
            f"{exc.needed:,} variables, more than `max_variables` = {options.max_variables:,}: "
            "raise it, or give a larger `dt`"
        )
        return status_plan(PlanStatus.LIMIT, msg, grid, stats.done(t0), fastest)
    return _solved(d, team, grid, built, options, stats, fastest, t0)


@dataclass(frozen=True, eq=False)
class Prepared:
    """What every planner on the grid starts from: the formula for the grid, the moves, the
    grid, the robot classes, the fastest arrivals (and the deadline they miss, if any) and
    the statistics known before planning."""

    tree: Mitl
    arcs: Arcs
    grid: Grid
    classes: tuple[RobotClass, ...]
    fastest: dict[str, float]
    late: str | None
    stats: GridStats


def prepare(decomposition: Any, team: TimedTeam, formula: Mitl, options: TimedOptions) -> Prepared:
    """The grid and the checks before planning (shared by the MILP and the product search).

    Raises
    ------
    InputError
        For a region the decomposition does not have, or a negated until.
    """
    d = decomposition
    tree = grid_form(nnf(formula))
    for name in atoms(tree):
        atom_parts(d, name)
    arcs = directed_arcs(d)
    times = [arrival_times(d, arcs, team, r) for r in range(team.n_robots)]
    crossing = max((float(a[np.isfinite(a)].max(initial=0.0)) for a, _ in times), default=0.0)
    fastest, late = _deadlines(d, team, nnf(formula), [e for _, e in times])
    grid = _grid(d, arcs, team, tree, options, crossing)
    selectors = {a.partition("@")[2] for a in atoms(tree) if "@" in a}
    classes = robot_classes(team, selectors)
    stats = GridStats(d, team, grid, classes, arcs, tree)
    return Prepared(tree, arcs, grid, classes, fastest, late, stats)


def _distinct_starts(team: TimedTeam) -> None:
    seen: dict[int, int] = {}
    for r, c in enumerate(team.start_cells):
        if int(c) in seen:
            raise InputError(
                f"with `collisions` hard the robots must start in different cells: robots "
                f"{team.names[seen[int(c)]]} and {team.names[r]} start in cell {int(c)}",
                field="collisions",
            )
        seen[int(c)] = r


class GridStats:
    """The statistics known before the solve."""

    def __init__(self, d, team, grid, classes, arcs, tree) -> None:
        self.net = NetSize(
            places=d.n_cells,
            transitions=len(arcs.src),
            robots=team.n_robots,
            regions=len([n for n in d.region_names if not n.startswith("~")]),
        )
        self.grid, self.classes, self.tree = grid, len(classes), tree
        self.arcs = sum(int(np.count_nonzero(c.allowed)) for c in classes) + sum(
            int(np.count_nonzero(c.allowed[arcs.src] & c.allowed[arcs.dst])) for c in classes
        )

    def done(self, t0: float, **more: Any) -> TimedStats:
        return TimedStats(
            net=self.net,
            k=self.grid.steps,
            seconds=time.perf_counter() - t0,
            dt_s=self.grid.dt,
            horizon_s=self.grid.steps * self.grid.dt,
            steps=self.grid.steps,
            robot_classes=self.classes,
            arcs=self.arcs,
            subformulas=subformulas(self.tree),
            **more,
        )


def status_plan(
    status: PlanStatus,
    message: str,
    grid: Grid,
    stats: TimedStats,
    fastest: dict[str, float],
    method: str = METHOD,
) -> TimedPlan:
    """A plan without motion: ``status`` (infeasible, a limit) and why."""
    return TimedPlan(
        status,
        message,
        method,
        k=grid.steps,
        stats=stats,
        dt_s=grid.dt,
        horizon_s=grid.steps * grid.dt,
        fastest=fastest,
    )


@dataclass(frozen=True, eq=False)
class _Built:
    problem: Any
    networks: tuple[ClassNetwork, ...]
    offsets: tuple[int, ...]


def _networks(
    d: Any, team: TimedTeam, arcs: Arcs, classes: tuple[RobotClass, ...], grid: Grid
) -> list[ClassNetwork]:
    """Every class's network, from the first step its robots can reach each cell."""
    out = []
    for cls in classes:
        supply = tuple((int(team.start_cells[r]), int(grid.start_steps[r])) for r in cls.robots)
        earliest = np.full(d.n_cells, np.inf)
        for r in cls.robots:
            earliest = np.minimum(earliest, arrival_times(d, arcs, team, r, grid.dt)[0])
        out.append(class_network(cls, arcs, grid.dt, grid.steps, supply, earliest))
    return out


def _build(
    d: Any,
    team: TimedTeam,
    nets: list[ClassNetwork],
    grid: Grid,
    tree: Mitl,
    options: TimedOptions,
) -> _Built:
    """The MILP: flows per class, conservation, collisions, the formula, the objective."""
    T = grid.steps
    b = MilpBuilder(options.max_variables)
    offsets, occ = [], []
    lengths = np.concatenate([n.length[n.is_move] for n in nets])
    min_len = float(lengths.min()) if len(lengths) else 1.0
    w_time = 1e-3 * options.lam * min_len / (T + 1) if options.lam > 0 else 1.0
    for net in nets:
        cls = net.cls
        cost = options.lam * net.length + w_time * np.where(net.is_move, net.end, 0)
        off = b.columns(net.n_columns, hi=float(len(cls.robots)), cost=cost, integer=True)
        _conservation(b, net, off, d.n_cells)
        offsets.append(off)
        occ.append(occupancy(net))
    legs = _start_legs(team, grid)
    if options.collisions == "hard":
        _hard_rows(b, nets, offsets, occ, legs, T)
    rest: list[Mitl] = []
    for c in conjuncts(tree):
        if not isinstance(c, (Eventually, Until)):
            rest.append(c)
            continue
        target = c.child if isinstance(c, Eventually) else c.right
        if not isinstance(c, Eventually) or not isinstance(target, Atom):
            rest.append(c)  # its rows, and the visits it implies as cuts
        for name in necessary_atoms(target):
            mask, who = atom_parts(d, name)
            _visit_rows(b, nets, offsets, occ, legs, mask, team.selected(who), grid, c.interval)
    encode_formula(b, And(tuple(rest)), T, grid.dt, _atoms(d, team, nets, offsets, occ, legs, T, b))
    return _Built(
        b.problem({"flows": (0, offsets[-1] + nets[-1].n_columns)}), tuple(nets), tuple(offsets)
    )


def necessary_atoms(t: Mitl) -> tuple[str, ...]:
    """The positive atoms that hold in every unit interval where ``t`` holds (``R``, the
    conjuncts' atoms, the atoms of ``p`` in ``G[0,b] p``)."""
    if isinstance(t, Atom):
        return (t.name,)
    if isinstance(t, And):
        return tuple(dict.fromkeys(a for c in t.children for a in necessary_atoms(c)))
    if isinstance(t, Always) and t.interval.lo == 0:
        return necessary_atoms(t.child)
    return ()


def _visit_rows(
    b: MilpBuilder,
    nets: list[ClassNetwork],
    offsets: list[int],
    occ: list[Any],
    legs: _Legs,
    mask: np.ndarray,
    robots: tuple[int, ...],
    grid: Grid,
    iv: Interval,
) -> None:
    """A top-level ``F[a,b] R`` (or the one ``p U[a,b] R`` implies): a unit of visit flow
    ``v <= x`` leaves the robots' starts and ends where a robot is in ``R`` in the window's
    first unit interval ``L`` or enters it in ``(L, U]``; at least one unit must end so.  Each
    unit of ``v`` ends once, so a fraction of a robot entering ``R`` again and again does not
    count for a whole robot (the relaxation of counting entries is weak)."""
    T = grid.steps
    A, B = iv.lo / grid.dt, iv.hi / grid.dt
    L = min(ceil_steps(A), T)
    U = T if not iv.bounded else min(floor_steps(B), T)
    if ceil_steps(A) > U and ceil_steps(A) <= T:  # an empty window: never
        b.rows(np.zeros(0), np.zeros(0), 1.0, 1.0, np.inf, 1)
        return
    if legs.const(robots, mask, T)[L] >= 1:
        return
    chosen = set(robots)
    ends_k: list[np.ndarray] = []
    for net, off, o in zip(nets, offsets, occ, strict=True):
        if not chosen.issuperset(net.cls.robots):
            continue
        n = net.n_columns
        v = b.columns(n, hi=np.inf)
        idx = np.arange(n)
        b.upper(np.r_[idx, idx], np.r_[v + idx, off + idx], np.r_[np.ones(n), -np.ones(n)], n)
        mid = net.start + net.n1
        ends = net.is_move & ~mask[net.src] & mask[net.dst] & (mid > L) & (mid <= U)
        here = o.sure & (o.tau == L) & mask[o.cell]
        ends[o.col[here]] = True
        sv = b.columns(len(net.cls.robots))
        T_ = net.steps
        out_id = net.src * T_ + net.start
        into = (net.end < T_) & ~ends
        in_id = net.dst[into] * T_ + net.end[into]
        sup = np.array([c * T_ + s for c, s in net.supply], dtype=np.int64)
        ids, inv = np.unique(np.r_[out_id, in_id, sup], return_inverse=True)
        no, ni = len(out_id), len(in_id)
        rows = inv
        k = np.r_[v + idx, v + idx[into], sv + np.arange(len(sup))]
        vals = np.r_[np.ones(no), -np.ones(ni), -np.ones(len(sup))]
        b.rows(rows, k, vals, 0.0, 0.0, len(ids))
        ends_k.append(v + np.flatnonzero(ends))
    k = np.concatenate(ends_k) if ends_k else np.zeros(0, dtype=np.int64)
    b.rows(np.zeros(len(k)), k, 1.0, 1.0, np.inf, 1)


def _conservation(b: MilpBuilder, net: ClassNetwork, off: int, n_cells: int) -> None:
    """Out minus in equals the supply at every node ``(cell, t)``, ``t < T``."""
    T = net.steps
    cols = off + np.arange(net.n_columns)
    out_id = net.src * T + net.start
    into = net.end < T
    in_id = net.dst[into] * T + net.end[into]
    sup = np.array([c * T + s for c, s in net.supply], dtype=np.int64)
    ids, inv = np.unique(np.r_[out_id, in_id, sup], return_inverse=True)
    n_out, n_in = len(out_id), len(in_id)
    rhs = np.bincount(inv[n_out + n_in :], minlength=len(ids)).astype(float)
    rows = inv[: n_out + n_in]
    k = np.r_[cols, cols[into]]
    v = np.r_[np.ones(n_out), -np.ones(n_in)]
    b.rows(rows, k, v, rhs, rhs, len(ids))


@dataclass(frozen=True, eq=False)
class _Legs:
    """The robots on their start legs: per robot, its cell and the unit intervals ``0 ..
    steps - 1`` it spends there before entering the network."""

    cells: np.ndarray
    steps: np.ndarray

    def const(self, robots: tuple[int, ...], mask: np.ndarray, T: int) -> np.ndarray:
        out = np.zeros(T + 1)
        for r in robots:
            if mask[self.cells[r]]:
                out[: self.steps[r]] += 1
        return out


def _start_legs(team: TimedTeam, grid: Grid) -> _Legs:
    return _Legs(np.asarray(team.start_cells), np.asarray(grid.start_steps))


def _atoms(d, team, nets, offsets, occ, legs, T, b):
    """``atom(name, negated)`` for :func:`encode_formula`: the rows of the robots of the atom's
    selector surely (possibly) in its region."""

    def atom(name: str, negated: bool) -> AtomRows:
        mask, who = atom_parts(d, name)
        robots = team.selected(who)
        chosen = set(robots)
        cols, taus, e_cols, e_taus = [], [], [], []
        for net, off, o in zip(nets, offsets, occ, strict=True):
            if not chosen.issuperset(net.cls.robots):
                continue
            enter = np.flatnonzero(~mask[net.src] & mask[net.dst])
            e_cols.append(off + enter)
            e_taus.append(net.start[enter] + net.n1[enter])
            keep = mask[o.cell] & (o.sure | negated)
            c, t = o.col[keep] + off, o.tau[keep]
            if negated:  # a robot counts once in an interval
                key = np.unique(c * (T + 1) + t)
                c, t = key // (T + 1), key % (T + 1)
            cols.append(c)
            taus.append(t)
        c = np.concatenate(cols) if cols else np.zeros(0, dtype=np.int64)
        t = np.concatenate(taus) if taus else np.zeros(0, dtype=np.int64)
        m = sp.csr_matrix((np.ones(len(c)), (t, c)), shape=(T + 1, b.n))
        ec = np.concatenate(e_cols) if e_cols else np.zeros(0, dtype=np.int64)
        et = np.concatenate(e_taus) if e_taus else np.zeros(0, dtype=np.int64)
        e = sp.csr_matrix((np.ones(len(ec)), (et, ec)), shape=(T + 1, b.n))
        return AtomRows(m, legs.const(robots, mask, T), len(robots), e)

    return atom


def _hard_rows(b, nets, offsets, occ, legs, T) -> None:
    """At most one robot per closed cell in every unit interval; at most one robot at an
    edge's midpoint at an instant (no swaps)."""
    cell = np.concatenate([o.cell[o.sure] for o in occ])
    tau = np.concatenate([o.tau[o.sure] for o in occ])
    col = np.concatenate([o.col[o.sure] + off for o, off in zip(occ, offsets, strict=True)])
    const = np.zeros((int(cell.max(initial=0)) + 1 if len(cell) else 1, T + 1))
    for r in range(len(legs.cells)):
        c = int(legs.cells[r])
        if c >= const.shape[0]:
            const = np.vstack([const, np.zeros((c + 1 - const.shape[0], T + 1))])
        const[c, : legs.steps[r]] += 1
    ids, inv = np.unique(cell * (T + 1) + tau, return_inverse=True)
    hi = 1.0 - const[ids // (T + 1), ids % (T + 1)]
    b.rows(inv, col, 1.0, -np.inf, hi, len(ids))
    edges, mids, mcols = [], [], []
    for net, off in zip(nets, offsets, strict=True):
        mv = net.is_move
        edges.append(net.edge[mv])
        mids.append((net.start + net.n1)[mv])
        mcols.append(off + np.flatnonzero(mv))
    e, m, k = np.concatenate(edges), np.concatenate(mids), np.concatenate(mcols)
    ids, inv = np.unique(e * (T + 1) + m, return_inverse=True)
    b.rows(inv, k, 1.0, -np.inf, 1.0, len(ids))


def _solved(d, team, grid, built, options, stats, fastest, t0) -> TimedPlan:
    """Solve the MILP; the plan read off its flows, or the status."""
    base = options.solver or SolveOptions()
    limit = options.time_limit_s if options.time_limit_s is not None else base.time_limit_s
    solver = replace(base, time_limit_s=limit, label=base.label or "MITL grid")
    res = solve(built.problem, solver)
    size = built.problem.size()
    T, dt = grid.steps, grid.dt
    if res.status == MilpStatus.INFEASIBLE:
        msg = (
            f"no plan meets the mission on the `dt` = {dt:g} s grid within {T * dt:g} s (the "
            "grid is conservative by up to one step per half-move: try a smaller `dt`)"
        )
        st = stats.done(t0, milp=size, solve_seconds=res.solve_seconds)
        return status_plan(PlanStatus.INFEASIBLE, msg, grid, st, fastest)
    if not res.status.has_solution or res.x is None:
        msg = (
            f"the solver stopped ({res.status.value}: {res.message}) before finding a plan "
            "(raise `time_limit`, or give a larger `dt`)"
        )
        st = stats.done(t0, milp=size, solve_seconds=res.solve_seconds)
        return status_plan(PlanStatus.LIMIT, msg, grid, st, fastest)
    motion = robot_motion(d, team, grid.dt, grid.steps, grid.start_steps, built, res.x)
    status = PlanStatus.OPTIMAL if res.status == MilpStatus.OPTIMAL else PlanStatus.FEASIBLE
    metrics = PlanMetrics(
        objective=res.objective,
        distance=motion.distance,
        moves=sum(len(m) for m in motion.moves),
        makespan=motion.makespan,
    )
    how = "LP relaxation (integral)" if res.method == "lp" else "MILP"
    st = stats.done(t0, milp=size, solve_seconds=res.solve_seconds, metrics=metrics, solved_by=how)
    msg = f"a plan on the `dt` = {dt:g} s grid ({T} steps, {T * dt:g} s)" + (
        "" if status == PlanStatus.OPTIMAL else ": a limit stopped the proof of optimality"
    )
    return motion_plan(status, msg, METHOD, grid, motion, res.objective, st, fastest)


def motion_plan(
    status: PlanStatus,
    message: str,
    method: str,
    grid: Grid,
    motion: Motion,
    objective: float | None,
    stats: TimedStats,
    fastest: dict[str, float],
) -> TimedPlan:
    """A plan with its robots' motion on the grid."""
    return TimedPlan(
        status,
        message,
        method,
        k=grid.steps,
        runs=motion.runs,
        objective=objective,
        stats=stats,
        dt_s=grid.dt,
        horizon_s=grid.steps * grid.dt,
        moves=motion.moves,
        start_steps=tuple(int(s) for s in grid.start_steps),
        timed=motion.timed,
        waypoints=motion.waypoints,
        waypoint_steps=motion.waypoint_steps,
        fastest=fastest,
    )
