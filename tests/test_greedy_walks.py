"""Walks built on the net's place graph (planners/boolean/greedy.py): counts and tasks as slots,
negotiated congestion, and the large-net path of the planner (built walks, their corridor's
relaxation) that returns a verified plan where the relaxation alone finds none in time."""

from __future__ import annotations

import numpy as np

from petriplan.geometry import decompose
from petriplan.petri.colours import coloured_team
from petriplan.pipeline import plan_mission
from petriplan.pipeline.boolean import task_automata, with_zones
from petriplan.planners.boolean import BooleanOptions, horizon_bounds
from petriplan.planners.boolean.greedy import greedy_walks, mission_goals
from petriplan.planners.boolean.milp import mission_holds
from petriplan.planners.result import PlanStatus
from petriplan.scenario import scenario_from_dict
from petriplan.solve import SolveOptions
from petriplan.spec.clauses import to_clauses


def grid_world(robots, regions, w=12, h=8, types=None, tasks=None):
    data = {
        "name": "greedy",
        "workspace": [0, 0, w, h],
        "regions": regions,
        "robots": robots,
        "decomposition": {"method": "rectangular", "cell_size": 1.0},
    }
    if types:
        data["types"] = types
    if tasks:
        data["tasks"] = tasks
    return scenario_from_dict(data)


def team_of(sc, spec):
    planning = with_zones(sc, sc.for_planning())
    dec = decompose(planning, "rectangular", cell_size=1.0)
    team = coloured_team(
        dec,
        sc.robots,
        sc.parse_spec(spec),
        names=sc.robot_names,
        types=sc.robot_types,
        tasks=task_automata(sc, None),
    )
    return dec, team


def built(team, mu=1000.0):
    m, f = team.model, team.formula
    cf = to_clauses(f)
    forbidden = horizon_bounds(m, cf)[2]
    return greedy_walks(m, f, cf, forbidden, lam=1.0, mu=mu, budget_s=5.0)


def holds(team, walks):
    m = team.model
    V = m.V.toarray().astype(bool)
    names = m.region_names
    seen = {names[g] for g in np.flatnonzero(V @ walks.markings.sum(axis=0) > 0)}
    ended = {names[g] for g in np.flatnonzero(V @ walks.markings[-1] > 0)}
    return mission_holds(m, team.formula, seen, ended, walks.markings[-1])


def congestion(team, walks):
    return int((team.model.cell_post @ walks.firings.sum(axis=0)).max(initial=0))


def robots_of(kinds):
    return [{"name": f"r{i}", "at": [0.5, 0.5 + i], "type": kind} for i, kind in enumerate(kinds)]


def test_a_count_sends_that_many_distinct_robots_of_the_type():
    sc = grid_world(
        robots_of(["ground", "ground", "ground", "air"]),
        {"Depot": {"box": [9, 5, 11, 7]}},
        types={"ground": {}, "air": {}},
    )
    _, team = team_of(sc, "count(final(Depot@ground)) >= 3")
    walks = built(team)
    assert walks is not None and holds(team, walks)
    cells = team.model.cell_of(walks.runs[:, -1])
    depot = team.model.V[team.model.region_names.index("Depot@ground")]
    ends_in = np.asarray(depot.todense()).ravel()[walks.runs[:, -1]] > 0
    assert ends_in[:3].all() and not ends_in[3]  # the air robot is not counted: it stays
    assert len(set(cells[:3].tolist())) == 3  # distinct cells: no congestion at the end


def test_a_task_robot_walks_through_its_task_in_order():
    sc = grid_world(
        robots_of(["robot", "robot"]),
        {"Pick": {"box": [10, 0, 11, 1]}, "Drop": {"box": [5, 7, 6, 8]}},
        tasks={"r1": "F (Pick & F Drop)"},
    )
    dec, team = team_of(sc, "true")
    walks = built(team)
    assert walks is not None and holds(team, walks)
    cells = team.model.cell_of(walks.runs[1])
    pick_cells, drop_cells = set(dec.cells_in_region("Pick")), set(dec.cells_in_region("Drop"))
    pick = [i for i, c in enumerate(cells) if c in pick_cells]
    drop = [i for i, c in enumerate(cells) if c in drop_cells]
    assert pick and drop and min(pick) < max(drop)
    assert (walks.runs[0] == walks.runs[0, 0]).all()  # r0 has nothing to do: it stays


def test_negotiation_spreads_robots_over_parallel_lanes():
    # four robots in a column all go to the far column: their shortest walks can share cells
    # (unnegotiated, the assignment picks the same rows); negotiated, no cell is entered twice
    robots = [{"at": [0.5, 2.5 + i]} for i in range(4)]
    sc = grid_world(robots, {"Far": {"box": [11, 0, 12, 8]}})
    _, team = team_of(sc, "count(final(Far)) >= 4")
    plain, negotiated = built(team, mu=0.0), built(team)
    assert plain is not None and negotiated is not None
    assert holds(team, plain) and holds(team, negotiated)
    assert congestion(team, negotiated) == 1
    assert congestion(team, negotiated) <= congestion(team, plain)


def test_goals_refuse_what_walks_cannot_build():
    sc = grid_world(robots_of(["robot", "robot"]), {"A": {"box": [3, 3, 4, 4]}})
    for spec in ("A | final(A)", "!(count(final(A)) >= 2)"):
        _, team = team_of(sc, spec)
        assert mission_goals(team.model, to_clauses(team.formula)) is None
    _, team = team_of(sc, "A & !final(A)")
    goals = mission_goals(team.model, to_clauses(team.formula))
    assert goals is not None and goals.visit and goals.no_final and not goals.slots


def test_more_ends_than_robots_builds_nothing():
    regions = {"A": {"box": [3, 3, 5, 5]}, "B": {"box": [8, 3, 10, 5]}}
    sc = grid_world([{"at": [0.5, 0.5]}], regions)
    _, team = team_of(sc, "final(A) & final(B)")  # one robot cannot end in both
    cf = to_clauses(team.formula)
    assert len(mission_goals(team.model, cf).slots) == 2
    assert greedy_walks(team.model, team.formula, cf, None) is None
    _, team = team_of(sc, "final(A) & B")
    walks = built(team)
    assert walks is not None and holds(team, walks)


def test_a_large_coloured_net_gets_a_verified_plan_within_a_short_time_limit():
    """~1000 cells, 12 robots of 3 types, 3 own tasks and a count: within 3 s the relaxation on
    the whole net finds nothing; the built walks (improved in their corridor) are the plan."""
    rng = np.random.default_rng(7)
    kinds = ["T0", "T1", "T2"]
    robots = []
    taken = set()
    while len(robots) < 12:
        x, y = int(rng.integers(0, 44)), int(rng.integers(0, 22))
        if (x, y) in taken or 15 <= x <= 30:
            continue
        taken.add((x, y))
        robots.append(
            {"name": f"r{len(robots)}", "at": [x + 0.5, y + 0.5], "type": kinds[len(robots) % 3]}
        )
    regions = {
        "R0": {"box": [20, 2, 22, 4]},
        "R1": {"box": [20, 10, 22, 12]},
        "R2": {"box": [20, 18, 22, 20]},
        "W1": {"box": [30, 8, 33, 11]},
    }
    sc = grid_world(
        robots,
        regions,
        w=45,
        h=22,
        types={"T0": {}, "T1": {"avoid": ["W1"]}, "T2": {}},
        tasks={"r1": "F (R1 & F R2)", "r2": "F (R2 & F R0)", "r4": "F (R0 & F R1)"},
    )
    spec = "final(R0@T0) & final(R1@T1) & final(R2@T2) & count(final(R0@T0)) >= 2 & R2@r0"
    opts = BooleanOptions(solver=SolveOptions(time_limit_s=3.0))
    res = plan_mission(sc, spec, options=opts)
    assert res.model.n_transitions >= 20_000  # the large-net path
    assert res.plan.status in (PlanStatus.FEASIBLE, PlanStatus.OPTIMAL)
    assert res.verdict is not None and res.verdict.ok
    labels = [a.label for a in res.plan.attempts]
    assert labels[0] == "greedy-walks"
