"""Hard collision avoidance for Boolean missions: stages, retiming, plan_boolean_hard."""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.errors import InputError, InternalError
from petriplan.io.movingai import parse_map
from petriplan.petri.conflicts import check_runs
from petriplan.petri.grid import Grid
from petriplan.petri.runs import check_firings
from petriplan.planners.boolean import plan_boolean
from petriplan.planners.boolean.hard import HardOptions, expand_stages, plan_boolean_hard, retime
from petriplan.planners.result import PlanStatus
from petriplan.spec.boolean import evaluate, parse


def grid(rows):
    return Grid(
        parse_map(
            f"type octile\nheight {len(rows)}\nwidth {len(rows[0])}\nmap\n" + "\n".join(rows) + "\n"
        ).free
    )


def conflict_free(model, runs):
    v = check_runs(
        runs, n_cells=model.n_places, src=model.src, dst=model.dst, starts=model.robot_places
    )
    assert v.ok, v.summary()


# --------------------------------------------------------------------------------------------
# stages -> unit steps -> retimed steps


def test_expand_stages_walks_each_path_then_waits():
    m = grid(["....."]).team_model([0, 1])  # transitions: (i -> i+1) = 2i, (i+1 -> i) = 2i+1
    stage1 = [2, 4, 6]  # 1 -> 2 -> 3 -> 4
    stage2 = [0, 2, 4]  # 0 -> 1 -> 2 -> 3
    out = expand_stages(m.src, m.dst, m.n_places, m.robot_places, [stage1, stage2])
    assert out.runs.tolist() == [[0, 0, 0, 0, 1, 2, 3], [1, 2, 3, 4, 4, 4, 4]]
    assert out.stage_ends == (3, 6) and out.stage_moves == (3, 3) and out.dropped_firings == 0


def test_expand_stages_drops_empty_cycles_and_rejects_forks():
    m = grid(["...", "..."]).team_model([0])  # cells 0 1 2 / 3 4 5
    cycle = [m.transition(1, 2), m.transition(2, 5), m.transition(5, 4), m.transition(4, 1)]
    out = expand_stages(m.src, m.dst, m.n_places, m.robot_places, [cycle])
    assert out.runs.tolist() == [[0]] and out.dropped_firings == 4
    fork = [m.transition(0, 1), m.transition(0, 3)]
    with pytest.raises(InternalError, match="two transitions out of one cell"):
        expand_stages(m.src, m.dst, m.n_places, m.robot_places, [fork])


def test_retime_keeps_cell_orders_and_never_delays():
    runs = np.array([[0, 0, 0, 0, 1, 2, 3], [1, 2, 3, 4, 4, 4, 4]])
    assert retime(runs).tolist() == [[0, 1, 2, 3], [1, 2, 3, 4]]
    assert retime(runs, following=False).tolist() == [[0, 0, 1, 2, 3], [1, 2, 3, 4, 4]]
    assert retime(runs[:, :1]).tolist() == [[0], [1]]
    assert retime(np.array([[2, 2, 2]])).tolist() == [[2]]


def test_retime_of_a_rotation_needs_following():
    runs = np.array([[0, 1], [1, 4], [4, 3], [3, 0]])  # around a 2 x 2 block
    assert retime(runs).tolist() == runs.tolist()
    with pytest.raises(InternalError, match="cyclic"):
        retime(runs, following=False)


def test_retimed_random_stage_plans_stay_conflict_free():
    from petriplan.planners.teams.tapf import TapfOptions, plan_tapf

    rng = np.random.default_rng(5)
    g = grid(["........", "..@@....", "........", "....@@..", "........"])
    for _ in range(4):
        starts = rng.choice(g.n_cells, 14, replace=False)
        goals = rng.choice(g.n_cells, 14, replace=False)
        m = g.team_model(starts)
        staged = plan_tapf(m, goals, options=TapfOptions(compress=False))
        for following in (True, False):
            runs = retime(staged.runs, following=following)
            conflict_free(m, runs)
            assert runs.shape[1] <= staged.runs.shape[1]
            assert np.array_equal(runs[:, -1], staged.runs[:, -1])


# --------------------------------------------------------------------------------------------
# Boolean missions

GAP = ["..@..", "..@..", "....."]  # a wall at column 2 with a gap in the last row


def gap_model(starts, regions):
    g = grid(GAP)
    c = g.cell_of
    return g, g.team_model(
        [c[r, k] for r, k in starts],
        {name: [c[r, k] for r, k in cells] for name, cells in regions.items()},
    )


def test_final_mission_through_a_gap_takes_one_stage_per_robot():
    g, m = gap_model([(0, 0), (1, 1)], {"A": [(0, 4)], "B": [(1, 3)]})
    spec = parse("final(A) & final(B)", m.region_names)
    plan = plan_boolean_hard(m, spec)
    assert plan.status == PlanStatus.OPTIMAL and plan.method == "boolean-hard-stages"
    st = plan.stats
    assert st.stages == 2 and st.stages_minimal and st.synchronisations == 2
    conflict_free(m, plan.runs)
    check_firings(m, plan.markings, plan.firings)
    ends = {int(c) for c in plan.runs[:, -1]}
    assert ends == {int(g.cell_of[0, 4]), int(g.cell_of[1, 3])}
    assert st.metrics.moves == plan.firings.sum() and st.metrics.makespan == plan.k
    # the seed's soft plan shares the gap: same final cells, congestion 2 in the gap
    soft = plan_boolean(m, spec)
    assert soft.has_plan


def test_avoided_regions_are_never_entered_and_visits_are_made():
    g, m = gap_model([(0, 0)], {"Y1": [(1, 3)], "Y2": [(0, 1)], "Y3": [(0, 4)]})
    spec = parse("Y2 & !Y1 & final(Y3)", m.region_names)
    plan = plan_boolean_hard(m, spec)
    assert plan.has_plan
    cells = set(plan.runs.ravel().tolist())
    assert int(g.cell_of[1, 3]) not in cells  # Y1 is avoided...
    assert int(g.cell_of[0, 1]) in cells  # ...Y2 visited...
    assert plan.runs[0, -1] == g.cell_of[0, 4]  # ...and the robot ends in Y3
    visited = {
        n
        for n, c in zip(
            m.region_names, ([g.cell_of[1, 3]], [g.cell_of[0, 1]], [g.cell_of[0, 4]]), strict=True
        )
        if set(map(int, c)) & cells
    }
    assert evaluate(spec, visited, {"Y3"})


def test_visit_without_stopping_at_the_end():
    g, m = gap_model([(0, 0), (0, 1)], {"R": [(0, 4)], "S": [(0, 0)]})
    plan = plan_boolean_hard(m, parse("R & !final(R) & final(S)", m.region_names))
    assert plan.has_plan
    assert int(g.cell_of[0, 4]) in set(plan.runs.ravel().tolist())
    assert g.cell_of[0, 4] not in plan.runs[:, -1]
    conflict_free(m, plan.runs)


def test_rmtool_grid_needs_ten_stages(grid_scenario):
    """RMTool's example: ten robots through a one-cell gap, so ten stages exactly."""
    from petriplan.geometry import decompose
    from petriplan.petri import team_model

    d = decompose(grid_scenario)
    m = team_model(d, grid_scenario.robots)
    plan = plan_boolean_hard(m, grid_scenario.parse_spec())
    assert plan.status == PlanStatus.OPTIMAL
    assert plan.stats.stages == 10 and plan.stats.stages_minimal
    assert plan.stats.metrics.makespan < plan.stats.makespan_by_stages
    conflict_free(m, plan.runs)


def test_unit_capacity_final_cells_make_a_mission_infeasible():
    g = grid(["..."])
    m = g.team_model([0, 1, 2], {"Y": [1]})
    # soft: two robots may share cell 0 or 2 at the end; hard: three robots, two cells
    spec = parse("!final(Y)", m.region_names)
    assert plan_boolean(m, spec).has_plan
    plan = plan_boolean_hard(m, spec)
    assert plan.status == PlanStatus.INFEASIBLE and "any number of stages" in plan.message


def test_contradictions_fixed_stages_and_caps():
    g, m = gap_model([(0, 0), (1, 1)], {"A": [(0, 4)], "B": [(1, 3)]})
    plan = plan_boolean_hard(m, parse("false"))
    assert plan.status == PlanStatus.INFEASIBLE and "contradiction" in plan.message
    plan = plan_boolean_hard(m, parse("A & !A", m.region_names))
    assert plan.status == PlanStatus.INFEASIBLE and "requires and forbids" in plan.message
    spec = parse("final(A) & final(B)", m.region_names)
    one = plan_boolean_hard(m, spec, HardOptions(stages=1))
    assert one.status == PlanStatus.INFEASIBLE and "within 1 stages" in one.message
    capped = plan_boolean_hard(m, spec, HardOptions(max_stages=1))
    assert capped.status == PlanStatus.LIMIT and "cap of the stage search" in capped.message
    kept = plan_boolean_hard(m, spec, HardOptions(stages=3, compress=False))
    assert kept.has_plan and kept.stats.stage_ends[-1] == kept.k
    conflict_free(m, kept.runs)
    with pytest.raises(InputError, match="whole number"):
        HardOptions(stages=0)


def test_bad_input():
    g, m = gap_model([(0, 0), (0, 0)], {"A": [(0, 4)]})
    with pytest.raises(InputError, match="start in the same cell"):
        plan_boolean_hard(m, parse("final(A)", m.region_names))
    g, m = gap_model([(0, 0)], {"A": [(0, 4)]})
    with pytest.raises(InputError, match="unknown region"):
        plan_boolean_hard(m, parse("final(Z)"))
    plan = plan_boolean_hard(m, parse("!A & final(A)", m.region_names))
    assert plan.status == PlanStatus.INFEASIBLE
