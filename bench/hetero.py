"""Heterogeneous teams: the coloured net (one class a type) against labelled robots (one class
a robot), side by side on the same Boolean missions with selectors and counts.

Random worlds on a unit grid (200 to 5000 cells, rectangular cells of side 1), 2 to 50 robots of
1 to 4 types; type ``t`` avoids region ``W<t>`` (types after the first); the mission sends some
robot of every type to its own region at the end, asks for at least two robots of the first
type in ``R0`` at the end, and names one robot.  Both formulations are the same MILP family
(petriplan's Boolean planner: horizon-free relaxation, then k-step MILPs); the labelled one has
a class per robot, so its net grows with the team, which is what a product of the robots'
transition systems (P_MAS_TG) or a per-robot MILP does.  Every plan of the coloured net is
checked by the verifier (``plan_mission``).

    python bench/hetero.py [--quick] [--time-limit S] [--no-write]

Prints a table and replaces the ``hetero`` section of ``bench/RESULTS.md``.
"""

from __future__ import annotations

import argparse
import time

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
    """The same mission with one class a robot: (places, transitions, seconds, status)."""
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


def row(cells: int, robots: int, types: int, tasks: int, time_limit: float) -> list:
    data, spec = world(cells, robots, types, seed=cells + robots + types, tasks=tasks)
    sc = scenario_from_dict(data)
    t0 = time.perf_counter()
    opts = BooleanOptions(solver=SolveOptions(time_limit_s=time_limit))
    res = plan_mission(sc, spec, options=opts)
    ours = time.perf_counter() - t0
    m = res.model
    lp, lt, theirs, lplan = labelled(sc, spec, time_limit)
    same = (
        "yes"
        if res.plan.objective is not None
        and lplan.objective is not None
        and abs(res.plan.objective - lplan.objective) <= 1e-6 * max(1.0, abs(lplan.objective))
        else "-"
    )
    return [
        f"{res.decomposition.n_cells} cells, {robots} robots, {types} type(s), {tasks} task(s)",
        len(m.class_names),
        f"{m.n_places} / {m.n_transitions}",
        res.plan.stats.milp.variables if res.plan.stats.milp else "-",
        f"{ours:.2f}",
        res.plan.status.value
        + (" (verified)" if res.verdict is not None and res.verdict.ok else ""),
        f"{lp} / {lt}",
        f"{theirs:.2f}",
        lplan.status.value,
        same,
    ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the three smallest instances")
    ap.add_argument("--time-limit", type=float, default=120.0, help="per planner (120 s)")
    ap.add_argument("--no-write", action="store_true", help="do not update bench/RESULTS.md")
    args = ap.parse_args()
    sizes = SIZES[:3] if args.quick else SIZES
    headers = [
        "instance",
        "classes",
        "coloured places / transitions",
        "variables (plan's MILP)",
        "coloured s",
        "coloured status",
        "labelled places / transitions",
        "labelled s",
        "labelled status",
        "same objective",
    ]
    rows = []
    for cells, robots, types, tasks in sizes:
        r = row(cells, robots, types, tasks, args.time_limit)
        rows.append(r)
        print(" | ".join(str(c) for c in r), flush=True)
    body = "\n".join(
        [
            "## Heterogeneous teams (`bench/hetero.py`)",
            "",
            f"Machine: {machine()}.  Whole planner times (decomposition, net, MILPs; the "
            "coloured one also smooths and verifies its paths); time limit "
            f"{args.time_limit:g} s each.  *coloured*: petriplan's net, one token class a type "
            "(and one for the named robot r0); *labelled*: the same mission with one class a "
            "robot, the formulation of per-robot models.  Mission: some robot of every type "
            "ends in its region, two robots of the first type end in R0, r0 visits a region; "
            "types after the first avoid a region of their own; robots r1.. have their own "
            "tasks F (Ra & F Rb).",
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
