"""Heterogeneous teams: the coloured net (one class a type) against labelled robots (one class
a robot), side by side on the same Boolean missions with selectors and counts.

Random worlds on a unit grid (200 to 5000 cells, rectangular cells of side 1), 2 to 50 robots of
1 to 4 types; type ``t`` avoids region ``W<t>`` (types after the first); the mission sends some
robot of every type to its own region at the end, asks for at least two robots of the first
type in ``R0`` at the end, and names one robot.  petriplan's Boolean planner builds walks on
the place graph first (negotiated congestion), improves them with the relaxation restricted to
their corridor, then solves the relaxation on the whole net (and by congestion levels); it runs
with a short and a long time limit, and with ``build_first=False`` (the relaxation on the whole
net, then k-step MILPs: the planner before).  The labelled formulation has a class per robot,
so its net grows with the team, which is what a product of the robots' transition systems
(P_MAS_TG) or a per-robot MILP does.  The product baseline (team transition system x Büchi
automaton, ``planner="product"``) runs the same mission in LTL until its caps.  Every plan of
the coloured net is checked by the verifier (``plan_mission``).

    python bench/hetero.py [--quick] [--time-limit S] [--fast-limit S] [--no-write]

Prints a table and replaces the ``hetero`` section of ``bench/RESULTS.md``.
"""

from __future__ import annotations

import argparse
import multiprocessing
import time
from typing import NamedTuple

import numpy as np
from _results import machine, table, update_section

from petriplan.geometry import decompose
from petriplan.petri.colours import coloured_team
from petriplan.pipeline import plan_mission
from petriplan.pipeline.boolean import task_automata, with_zones
from petriplan.planners.boolean import BooleanOptions, plan_boolean
from petriplan.scenario import scenario_from_dict
from petriplan.solve import SolveOptions

#: (cells, robots, types, robots with a task of their own)
SIZES = [
    (200, 2, 1, 0),
    (200, 6, 2, 1),
    (1000, 10, 2, 2),
    (1000, 20, 3, 5),
    (2000, 30, 3, 5),
    (5000, 50, 4, 10),
]


def world(cells: int, robots: int, types: int, seed: int, tasks: int = 0) -> tuple[dict, str]:
    """A scenario dict and its mission (see the module); robots r1..r<tasks> get a task of
    their own, ``F (R<a> & F R<b>)`` over two regions their type may enter."""
    rng = np.random.default_rng(seed)
    h = max(8, int(round(np.sqrt(cells / 2))))
    w = int(round(cells / h))
    regions, taken = {}, []

    def free_box(size: float) -> list[float]:
        for _ in range(1000):
            x, y = rng.integers(1, w - size - 1), rng.integers(1, h - size - 1)
            b = [float(x), float(y), float(x + size), float(y + size)]
            if all(b[2] < o[0] or b[0] > o[2] or b[3] < o[1] or b[1] > o[3] for o in taken):
                taken.append([b[0] - 1, b[1] - 1, b[2] + 1, b[3] + 1])
                return b
        raise RuntimeError("no room")

    for t in range(types):
        regions[f"R{t}"] = {"box": free_box(2)}
    for t in range(1, types):
        regions[f"W{t}"] = {"box": free_box(3)}
    kinds = [f"T{t}" for t in range(types)]
    robot_entries = []
    for r in range(robots):
        x, y = free_box(0)[:2]
        robot_entries.append({"name": f"r{r}", "at": [x + 0.5, y + 0.5], "type": kinds[r % types]})
    own = {}
    for r in range(1, min(tasks, robots - 1) + 1):  # r0 is named by the mission
        own[f"r{r}"] = f"F (R{r % types} & F R{(r + 1) % types})"
    data = {
        "name": f"hetero-{cells}-{robots}-{types}",
        "workspace": [0, 0, w, h],
        "types": {k: ({"avoid": [f"W{t}"]} if t else {}) for t, k in enumerate(kinds)},
        "regions": regions,
        "robots": robot_entries,
        "decomposition": {"method": "rectangular", "cell_size": 1.0},
        **({"tasks": own} if own else {}),
    }
    parts = [f"final(R{t}@{k})" for t, k in enumerate(kinds)]
    if sum(1 for e in robot_entries if e["type"] == kinds[0]) >= 2:
        parts.append(f"count(final(R0@{kinds[0]})) >= 2")
    parts.append(f"R{types - 1}@r0" if types > 1 else "R0@r0")
    return data, " & ".join(parts)


def labelled(scenario, spec: str, time_limit: float):
    """The same mission with one class a robot: (places, transitions, seconds, plan)."""
    t0 = time.perf_counter()
    planning = with_zones(scenario, scenario.for_planning())
    dec = decompose(planning, "rectangular", cell_size=1.0)
    team = coloured_team(
        dec,
        scenario.robots,
        scenario.parse_spec(spec),
        names=scenario.robot_names,
        types=scenario.robot_types,
        per_robot=True,
        tasks=task_automata(scenario, None),
    )
    opts = BooleanOptions(solver=SolveOptions(time_limit_s=time_limit))
    plan = plan_boolean(team.model, team.formula, opts)
    m = team.model
    return m.n_places, m.n_transitions, time.perf_counter() - t0, plan


def ours(sc, spec: str, time_limit: float, build_first: bool = True):
    """petriplan's pipeline: (seconds, result)."""
    t0 = time.perf_counter()
    opts = BooleanOptions(solver=SolveOptions(time_limit_s=time_limit), build_first=build_first)
    res = plan_mission(sc, spec, options=opts)
    return time.perf_counter() - t0, res


class Run(NamedTuple):
    """One measurement, as a fresh process reports it."""

    seconds: float
    outcome: str
    objective: float | None
    bound: float | None
    cells: int
    classes: int
    places: int
    transitions: int


def outcome(plan, verdict=None) -> str:
    """``status objective (verified)``."""
    obj = "" if plan.objective is None else f" {plan.objective:g}"
    ok = " (verified)" if verdict is not None and verdict.ok else ""
    return f"{plan.status.value}{obj}{ok}"


def bound_of(plan) -> float | None:
    """The lower bound the plan's search proved (an optimum for one horizon is none)."""
    search = plan.stats.search
    if search is None:
        return None
    found = [] if search.lower_bound is None else [search.lower_bound]
    if search.optimal_for_every_k and plan.objective is not None:
        found.append(plan.objective)
    return max(found) if found else None


def measure(size: tuple[int, int, int, int], kind: str, limit: float) -> Run:
    """One run (``ours``, ``before`` or ``labelled``) of an instance, in this process."""
    cells, robots, types, tasks = size
    data, spec = world(cells, robots, types, seed=cells + robots + types, tasks=tasks)
    sc = scenario_from_dict(data)
    if kind == "product":
        return product_run(sc, spec, limit)
    if kind == "labelled":
        places, transitions, seconds, plan = labelled(sc, spec, limit)
        found = bound_of(plan)
        return Run(seconds, outcome(plan), plan.objective, found, 0, 0, places, transitions)
    seconds, res = ours(sc, spec, limit, build_first=kind == "ours")
    m = res.model
    return Run(
        seconds,
        outcome(res.plan, res.verdict),
        res.plan.objective,
        bound_of(res.plan),
        res.decomposition.n_cells,
        len(m.class_names),
        m.n_places,
        m.n_transitions,
    )


def temporal_of(spec: str) -> str:
    """The Boolean mission as LTL for the product baseline: a plan ends and its robots stay, so
    ``final(X)`` is ``F G X`` (a count of ends an instant's count, forever) and a visit ``F X``."""
    ends, visits = [], []
    for part in spec.split(" & "):
        if part.startswith("count(final("):
            inner, _, rest = part[len("count(final(") :].partition("))")
            ends.append(f"count({inner}){rest}")
        elif part.startswith("final("):
            ends.append(part[len("final(") : -1])
        else:
            visits.append(f"F {part}")
    return " & ".join([f"F G ({' & '.join(ends)})", *visits] if ends else visits)


def product_run(sc, spec: str, limit: float) -> Run:
    """The product baseline (team transition system x Buchi automaton, exact shortest plans,
    robots' tasks by the same flags), within ``limit`` and its state and memory caps."""
    from petriplan.pipeline.temporal import plan_temporal

    t0 = time.perf_counter()
    res = plan_temporal(sc, ltl=temporal_of(spec), planner="product", time_limit_s=limit)
    plan = res.plan
    metrics = plan.stats.metrics
    dist = None if metrics is None else metrics.distance
    text = plan.status.value + ("" if dist is None else f", distance {dist:g}")
    return Run(time.perf_counter() - t0, text, dist, None, 0, 0, 0, 0)


def fresh(size: tuple[int, int, int, int], kind: str, limit: float) -> Run:
    """:func:`measure` in a fresh process: no run inherits another's memory or solver
    threads (in one long process later runs were measured up to 3x slower)."""
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(1) as pool:
        return pool.apply(measure, (size, kind, limit))


def row(cells: int, robots: int, types: int, tasks: int, quick_limit: float, limit: float):
    size = (cells, robots, types, tasks)
    fast = fresh(size, "ours", quick_limit)
    long = fresh(size, "ours", limit)
    before = fresh(size, "before", limit)
    lab = fresh(size, "labelled", limit)
    prod = fresh(size, "product", limit)
    bounds = [r.bound for r in (fast, long, before, lab) if r.bound is not None]
    bound = max(bounds) if bounds else None
    best = long.objective
    gap = "-" if bound is None or best is None else f"{100 * max(0.0, best - bound) / best:.2f} %"
    return [
        f"{long.cells} cells, {robots} robots, {types} type(s), {tasks} task(s)",
        long.classes,
        f"{long.places} / {long.transitions}",
        f"{fast.seconds:.2f}",
        fast.outcome,
        f"{long.seconds:.2f}",
        long.outcome,
        "-" if bound is None else f"{bound:g}",
        gap,
        f"{before.seconds:.2f}",
        before.outcome,
        f"{lab.places} / {lab.transitions}",
        f"{lab.seconds:.2f}",
        lab.outcome,
        f"{prod.seconds:.2f}",
        prod.outcome,
    ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the three smallest instances")
    ap.add_argument("--time-limit", type=float, default=30.0, help="per long run (30 s)")
    ap.add_argument("--fast-limit", type=float, default=3.0, help="the fast run's limit (3 s)")
    ap.add_argument("--no-write", action="store_true", help="do not update bench/RESULTS.md")
    args = ap.parse_args()
    sizes = SIZES[:3] if args.quick else SIZES
    headers = [
        "instance",
        "classes",
        "coloured places / transitions",
        f"{args.fast_limit:g} s limit: whole s",
        "plan",
        f"{args.time_limit:g} s limit: whole s",
        "plan",
        "lower bound",
        "gap",
        "relaxation first: whole s",
        "plan",
        "labelled places / transitions",
        "labelled s",
        "labelled plan",
        "product baseline s",
        "product plan",
    ]
    rows = []
    for cells, robots, types, tasks in sizes:
        t0 = time.perf_counter()
        r = row(cells, robots, types, tasks, args.fast_limit, args.time_limit)
        rows.append(r)
        print(f"({time.perf_counter() - t0:.0f} s for the row)", flush=True)
        print(" | ".join(str(c) for c in r), flush=True)
    body = "\n".join(
        [
            "## Heterogeneous teams (`bench/hetero.py`)",
            "",
            f"Machine: {machine()}.  Each run in a fresh process.  Whole pipeline times "
            "(decomposition, net, planner, paths, verification) of petriplan on its coloured "
            "net (one token class a type, one for each named robot or robot with a task) "
            "with a short and a long time limit; the "
            "same with `build_first=False` (the planner before walks were built first: the "
            "relaxation on the whole net, then k-step MILPs); and the *labelled* formulation "
            "(one class a robot, the per-robot models' formulation) with the long limit.  "
            "Mission: some robot of every type ends in its region, two robots of the first "
            "type end in R0, r0 visits a region; types after the first avoid a region of their "
            "own; robots r1.. have their own tasks F (Ra & F Rb).  Objective: lambda x "
            "distance + mu x congestion (1, 1000).  *lower bound*: the best any run proved "
            "(relaxation, congestion levels); *gap*: of the long run's plan to it.  *product "
            "baseline*: the team's transition system x the mission's Buchi automaton "
            "(`planner=product`, exact shortest distance, no congestion term; finals as "
            "`F G`, visits as `F`), with the long limit and its state and memory caps.",
            "",
            table(headers, rows),
        ]
    )
    print()
    print(body)
    if not args.no_write:
        update_section("hetero", body)


if __name__ == "__main__":
    main()
