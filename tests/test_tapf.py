"""The large-team planner (stage-expanded and time-expanded flows) and its min-cost flow solver."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from petriplan.errors import InputError
from petriplan.io.movingai import parse_map
from petriplan.io.plan_json import stats_document
from petriplan.petri.conflicts import check_runs
from petriplan.petri.grid import Grid
from petriplan.planners.result import NetSize, PlanStatus
from petriplan.planners.teams import MinCostFlowStats, StageLpStats, StageStep, TapfStats
from petriplan.planners.teams.tapf import TapfOptions, plan_tapf
from petriplan.solve.mincost import (
    FlowResult,
    Network,
    check_optimality,
    max_flow,
    max_flow_from,
    min_cost_flow,
)
from petriplan.solve.problem import MilpStatus


def grid(rows: list[str]):
    return Grid(
        parse_map(
            f"type octile\nheight {len(rows)}\nwidth {len(rows[0])}\nmap\n" + "\n".join(rows) + "\n"
        ).free
    )


CORRIDOR = grid(["....."])  # cells 0..4 in a row


def verify(model, plan, goals=None, clauses=None):
    v = check_runs(
        plan.runs,
        n_cells=model.n_places,
        src=model.src,
        dst=model.dst,
        starts=model.robot_places,
        goals=goals,
        goal_clauses=clauses,
    )
    assert v.ok, v.summary()


# --------------------------------------------------------------------------------------------
# exact answers on tiny instances


def test_corridor_needs_two_stages_and_six_moves():
    model = CORRIDOR.team_model([0, 1])
    goals = np.array([3, 4])
    plan = plan_tapf(model, goals, options=TapfOptions(compress=False))
    assert plan.status == PlanStatus.OPTIMAL and plan.method == "tapf-stages/min-cost-flow"
    st = plan.stats
    # the robot at 0 cannot enter cell 1 in the stage its occupant leaves it
    assert st.stage_one.congestion_bound == 2 and st.stages == 2
    assert st.stage_search.fewest_stages_proven
    assert st.metrics.moves == 6 and st.synchronisations == 2
    assert st.stage_ends == (3, 6) and st.metrics.makespan == 6
    assert st.stage_two.optimality_certified and st.lp_integral
    assert plan.runs.tolist() == [[0, 0, 0, 0, 1, 2, 3], [1, 2, 3, 4, 4, 4, 4]]
    verify(model, plan, goals)


def test_stats_are_typed_and_written_as_plan_files_had_them():
    model = CORRIDOR.team_model([0, 1])
    plan = plan_tapf(model, np.array([3, 4]), options=TapfOptions(compress=False))
    st = plan.stats
    assert isinstance(st, TapfStats) and isinstance(st.stage_two, MinCostFlowStats)
    assert st.net == NetSize(places=5, transitions=8, robots=2)
    assert st.stage_search.steps == (StageStep(stages=2, robots_through=2),)
    doc = stats_document(st)
    assert set(doc) == {
        "places", "transitions", "robots", "collisions", "goals", "stage_one", "stage_search",
        "stages", "network", "stage_two", "cost", "lp_integral", "synchronisations",
        "dropped_firings", "solve_seconds", "stage_ends", "moves", "makespan",
        "makespan_before_retiming", "retimed", "following", "check_seconds", "seconds",
        "peak_memory_mb", "verified",
    }  # fmt: skip
    assert doc["stage_search"]["steps"] == [{"stages": 2, "robots_through": 2}]
    assert doc["network"] == {"nodes": 22, "arcs": 35} and doc["stage_ends"] == [3, 6]
    two = doc["stage_two"]
    assert set(two) == {"solver", "phases", "seconds", "complete", "optimality_certified"}
    lp = plan_tapf(model, np.array([3, 4]), options=TapfOptions(solver="highs"))
    assert isinstance(lp.stats.stage_two, StageLpStats)
    two = stats_document(lp.stats)["stage_two"]  # the LP's size in its place
    assert two["status"] == "optimal" and two["max_fractionality"] == 0.0
    assert {"variables", "nonzeros"} <= set(two) and "size" not in two
    # Stage I finds no capacity at all: the bound is left out (it was written as null)
    cut = plan_tapf(grid(["..@.."]).team_model([0]), np.array([3]))
    assert set(stats_document(cut.stats)["stage_one"]) == {"max_flows", "seconds"}


def test_retiming_shortens_the_corridor_plan():
    model = CORRIDOR.team_model([0, 1])
    goals = np.array([3, 4])
    follow = plan_tapf(model, goals)
    assert follow.stats.metrics.makespan == 3 and follow.stats.makespan_before_retiming == 6
    assert follow.runs.tolist() == [[0, 1, 2, 3], [1, 2, 3, 4]]
    strict = plan_tapf(model, goals, options=TapfOptions(following=False))
    assert strict.stats.metrics.makespan == 4 and not strict.stats.following
    for p in (follow, strict):
        assert p.stats.metrics.moves == 6
        verify(model, p, goals)


def test_time_expanded_is_makespan_optimal_on_the_corridor():
    model = CORRIDOR.team_model([0, 1])
    plan = plan_tapf(model, np.array([3, 4]), options=TapfOptions(method="time-expanded"))
    assert plan.method == "tapf-time-expanded/min-cost-flow"
    assert plan.stats.horizon == 3 and plan.stats.horizon_search.makespan_optimal
    assert plan.stats.metrics.moves == 6 and plan.stats.flow.optimality_certified
    verify(model, plan, np.array([3, 4]))


def test_robots_already_on_their_goals_need_no_move():
    model = CORRIDOR.team_model([0, 4])
    plan = plan_tapf(model, np.array([4, 0]))  # anonymous: any robot may take any goal
    assert plan.status == PlanStatus.OPTIMAL
    assert plan.stats.metrics.moves == 0 and plan.stats.metrics.makespan == 0 and plan.k == 0
    assert plan.runs.tolist() == [[0], [4]]


def test_a_one_cell_gap_takes_one_stage_per_robot():
    g = grid(["...@...", "...@...", "......."])
    left = [g.cell_of[r, c] for r, c in ((0, 0), (1, 1), (0, 2))]
    right = [g.cell_of[r, c] for r, c in ((0, 6), (1, 5), (0, 4))]
    model = g.team_model(left)
    plan = plan_tapf(model, np.array(right))
    assert plan.stats.stages == 3  # the gap cell holds one robot a stage
    verify(model, plan, np.array(right))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_network_flow_and_highs_lp_agree(seed):
    """The min-cost flow and HiGHS on the paper's Petri-net LP find the same optimum, and the
    LP's vertex is integral (total unimodularity, Theorem 4)."""
    rng = np.random.default_rng(seed)
    free = rng.random((7, 7)) > 0.2
    rows = ["".join("." if f else "@" for f in row) for row in free]
    g = grid(rows)
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    p = g.pairs
    _, comp = connected_components(
        coo_matrix((np.ones(len(p)), (p[:, 0], p[:, 1])), shape=(g.n_cells,) * 2), directed=False
    )
    big = np.flatnonzero(comp == np.bincount(comp).argmax())
    n = 12
    starts = rng.choice(big, n, replace=False)
    goals = rng.choice(big, n, replace=False)
    model = g.team_model(starts)
    net = plan_tapf(model, goals)
    lp = plan_tapf(model, goals, options=TapfOptions(solver="highs"))
    assert lp.method == "tapf-stages/highs-lp" and lp.stats.lp_integral
    assert net.stats.stages == lp.stats.stages
    assert net.stats.cost == pytest.approx(lp.stats.cost)
    for plan in (net, lp):
        verify(model, plan, goals)


def test_disjoint_goal_clauses_are_a_network():
    g = grid(["......", "......", "......"])
    c = g.cell_of
    starts = [c[0, 0], c[1, 0], c[2, 0], c[2, 1]]
    clauses = [np.array([c[0, 5], c[1, 5]]), np.array([c[2, 5]]), np.array([c[0, 3], c[2, 3]])]
    model = g.team_model(starts)
    plan = plan_tapf(model, clauses=clauses)
    assert plan.status == PlanStatus.OPTIMAL
    assert plan.stats.clause_structure.startswith("disjoint")
    verify(model, plan, clauses=clauses)
    lp = plan_tapf(model, clauses=clauses, options=TapfOptions(solver="highs"))
    assert lp.stats.cost == pytest.approx(plan.stats.cost) and lp.stats.lp_integral


def test_overlapping_clauses_go_through_the_stage_one_milp():
    model = CORRIDOR.team_model([0])
    clauses = [np.array([2, 3]), np.array([3, 4])]  # one robot in cell 3 satisfies both
    plan = plan_tapf(model, clauses=clauses)
    assert plan.status == PlanStatus.OPTIMAL
    assert plan.stats.clause_structure.startswith("overlapping")
    assert plan.runs[0, -1] == 3 and plan.stats.metrics.moves == 3
    verify(model, plan, clauses=clauses)
    none = plan_tapf(model, clauses=[np.array([1, 2]), np.array([2, 3]), np.array([4])])
    assert none.status == PlanStatus.INFEASIBLE and "final marking" in none.message


def test_infeasible_and_limit_statuses():
    g = grid(["..@.."])  # two parts: cells 0-1 and 2-3
    model = g.team_model([0])
    plan = plan_tapf(model, np.array([3]))
    assert plan.status == PlanStatus.INFEASIBLE and "any number of stages" in plan.message
    plan = plan_tapf(model, clauses=[np.array([1]), np.array([2])])
    assert plan.status == PlanStatus.INFEASIBLE and "need 2 robots" in plan.message
    capped = plan_tapf(
        CORRIDOR.team_model([0, 1]), np.array([3, 4]), options=TapfOptions(max_stages=1)
    )
    assert capped.status == PlanStatus.LIMIT and "cap of 1 stages" in capped.message
    assert not capped.has_plan


def test_an_expired_deadline_falls_back_to_the_maximum_flow():
    g = grid(["............"] * 10)
    starts = [g.cell_of[r, 0] for r in range(10)]
    goals = np.array([g.cell_of[r, r + 1] for r in range(10)])  # ten path lengths: ten phases
    model = g.team_model(starts)
    plan = plan_tapf(model, goals, options=TapfOptions(time_limit_s=1e-6))
    assert plan.status == PlanStatus.FEASIBLE and plan.method == "tapf-stages/max-flow"
    assert not plan.stats.stage_two.complete
    verify(model, plan, goals)
    full = plan_tapf(model, goals)
    assert full.status == PlanStatus.OPTIMAL
    assert full.stats.metrics.moves <= plan.stats.metrics.moves


@pytest.mark.parametrize(
    ("kwargs", "needle"),
    [
        ({"goals": np.array([3, 3])}, "given twice"),
        ({"goals": np.array([3])}, "1 goals for 2 robots"),
        ({"goals": np.array([3, 9])}, "cell numbers 0..4"),
        ({"clauses": [np.array([], dtype=np.int64)]}, "has no cell"),
        ({"clauses": [np.array([7])]}, "outside 0..4"),
        ({"clauses": []}, "no goal clause"),
        ({}, "either anonymous goals or goal clauses"),
        ({"goals": np.array([3, 4]), "clauses": [np.array([1])]}, "either"),
    ],
)
def test_bad_input_is_an_input_error(kwargs, needle):
    with pytest.raises(InputError, match=needle):
        plan_tapf(CORRIDOR.team_model([0, 1]), **kwargs)


def test_shared_starts_and_bad_options_are_input_errors():
    with pytest.raises(InputError, match="start in the same cell"):
        plan_tapf(CORRIDOR.team_model([1, 1]), np.array([3, 4]))
    with pytest.raises(InputError, match="unknown method"):
        TapfOptions(method="astar")
    with pytest.raises(InputError, match="unknown solver"):
        TapfOptions(solver="cplex")
    with pytest.raises(InputError, match="positive"):
        TapfOptions(time_limit_s=0)


# --------------------------------------------------------------------------------------------
# the min-cost flow solver against networkx


def random_network(rng, n=12, m=40):
    tail = rng.integers(0, n, m)
    head = rng.integers(0, n, m)
    keep = tail != head
    pairs = np.unique(np.stack([tail[keep], head[keep]], axis=1), axis=0)
    cap = rng.integers(1, 4, len(pairs))
    cost = rng.integers(0, 6, len(pairs))
    return Network(n, pairs[:, 0], pairs[:, 1], cap, cost)


@pytest.mark.parametrize("seed", range(6))
def test_min_cost_flow_matches_networkx(seed):
    rng = np.random.default_rng(seed)
    net = random_network(rng)
    G = nx.DiGraph()
    for a, b, c, w in zip(net.tail, net.head, net.capacity, net.cost, strict=True):
        G.add_edge(int(a), int(b), capacity=int(c), weight=int(w))
    G.add_nodes_from(range(net.n_nodes))
    value = nx.maximum_flow_value(G, 0, net.n_nodes - 1)
    res = min_cost_flow(net, 0, net.n_nodes - 1, 10**6)
    assert res.finished and res.value == value
    assert max_flow(net, 0, net.n_nodes - 1)[0] == value
    if value:
        ref = nx.max_flow_min_cost(G, 0, net.n_nodes - 1)
        assert res.cost == nx.cost_of_flow(G, ref)
    assert check_optimality(net, res)
    # flow conservation at every inner node
    bal = np.bincount(net.head, res.flow, net.n_nodes) - np.bincount(
        net.tail, res.flow, net.n_nodes
    )
    assert (bal[1:-1] == 0).all() and bal[-1] == value


def test_optimality_check_rejects_a_dearer_flow():
    # two parallel routes 0-1-3 (cost 1) and 0-2-3 (cost 5), one unit
    net = Network(
        4,
        np.array([0, 1, 0, 2]),
        np.array([1, 3, 2, 3]),
        np.ones(4, dtype=np.int64),
        np.array([1, 0, 5, 0]),
    )
    best = min_cost_flow(net, 0, 3, 1)
    assert best.cost == 1 and check_optimality(net, best)
    dear = FlowResult(np.array([0, 0, 1, 1]), 1, 5, True, 1, 0.0, best.potentials)
    assert not check_optimality(net, dear)
    over = FlowResult(np.array([2, 2, 0, 0]), 2, 2, True, 1, 0.0, best.potentials)
    assert not check_optimality(net, over)


def test_network_validation():
    with pytest.raises(ValueError, match="outside"):
        Network(2, np.array([0]), np.array([2]), np.array([1]), np.array([0]))
    with pytest.raises(ValueError, match="non-negative"):
        Network(2, np.array([0]), np.array([1]), np.array([1]), np.array([-1]))
    with pytest.raises(ValueError, match="entries"):
        Network(2, np.array([0]), np.array([1, 0]), np.array([1]), np.array([0]))
    par = Network(2, np.array([0, 0]), np.array([1, 1]), np.array([1, 1]), np.array([0, 1]))
    with pytest.raises(ValueError, match="parallel"):
        max_flow(par, 0, 1)
    assert min_cost_flow(par, 0, 1, 2).cost == 1  # the min-cost solver takes parallel arcs


@pytest.mark.parametrize("seed", [3, 4])
def test_congestion_bound_is_the_ceiling_of_the_stage_one_lp(seed):
    """Stage I (the paper's LP min 1'sigma + M s, Post sigma + m0 <= s 1, on HiGHS) and the
    max-flow bisection agree: the bound is ceil(s*) (Theorem 3: TU once s is fixed)."""
    import scipy.sparse as sp

    from petriplan.solve import MilpProblem, solve

    rng = np.random.default_rng(seed)
    g = grid(["........", "..@@@...", "........", "...@@@..", "........"])
    starts = rng.choice(g.n_cells, 16, replace=False)
    goals = rng.choice(g.n_cells, 16, replace=False)
    model = g.team_model(starts)
    P, T = model.n_places, model.n_transitions
    m0 = model.m0.astype(float)
    mf = np.zeros(P)
    mf[goals] = 1
    A = sp.vstack(
        [sp.hstack([model.C, sp.csr_matrix((P, 1))]), sp.hstack([model.post, -np.ones((P, 1))])],
        format="csr",
    )
    prob = MilpProblem(
        np.r_[np.ones(T), T + 1.0],
        A,
        np.r_[mf - m0, np.full(P, -np.inf)],
        np.r_[mf - m0, -m0],
        np.zeros(T + 1),
        np.full(T + 1, np.inf),
        np.zeros(T + 1, dtype=bool),
    )
    res = solve(prob)
    s_star = res.x[-1]
    plan = plan_tapf(model, goals)
    assert plan.stats.stage_one.congestion_bound == int(np.ceil(s_star - 1e-9))
    assert plan.stats.stages >= plan.stats.stage_one.congestion_bound


@pytest.mark.parametrize("grouped", [False, True])
def test_a_flow_carried_into_more_stages_stays_a_flow(grouped):
    from petriplan.planners.teams import network as tapf

    g = grid(["......", "..@...", "......", "...@..", "......"])
    rng = np.random.default_rng(9)
    starts = rng.choice(g.n_cells, 12, replace=False)
    model = g.team_model(starts)
    if grouped:
        cells = rng.choice(g.n_cells, 14, replace=False)
        goals = tapf.grouped_goals(np.split(cells, [3, 5, 9, 10, 12]), g.n_cells, 12)
    else:
        goals = tapf.anonymous_goals(rng.choice(g.n_cells, 12, replace=False))
    small, lay1 = tapf.stage_network(model, 1, goals, tie_break=False)
    value, flow = max_flow(small, lay1.source, lay1.sink)
    big, lay3 = tapf.stage_network(model, 3, goals, tie_break=False)
    carried = tapf.extend_flow(model, flow, 1, 3, goals)
    bal = np.bincount(big.head, carried, big.n_nodes) - np.bincount(big.tail, carried, big.n_nodes)
    assert bal[lay3.sink] == value and bal[lay3.source] == -value
    assert np.count_nonzero(bal) == (2 if value else 0)
    warm, _ = max_flow_from(big, lay3.source, lay3.sink, carried)
    assert warm == max_flow(big, lay3.source, lay3.sink)[0]
    with pytest.raises(ValueError, match="capacities"):
        max_flow_from(big, lay3.source, lay3.sink, carried + 5)
    broken = carried.copy()
    broken[np.flatnonzero(carried)[0]] = 0
    with pytest.raises(ValueError, match="not conserved"):
        max_flow_from(big, lay3.source, lay3.sink, broken)


def test_disjoint_restriction_of_overlapping_clauses():
    from petriplan.planners.teams.tapf import _disjoint_restriction

    clauses = [np.array([1, 2]), np.array([2, 3]), np.array([1, 2, 3]), np.array([5])]
    parts = _disjoint_restriction(clauses, 8)
    assert len(parts) == 3  # {1, 2, 3} contains {1, 2}: implied, dropped
    cells = np.concatenate(parts)
    assert len(cells) == len(set(cells.tolist()))  # disjoint
    originals = [set(c.tolist()) for c in clauses]
    assert all(any(set(p.tolist()) <= o for o in originals) for p in parts)
    pairs = [np.array([a, b]) for a in range(4) for b in range(a + 1, 4)]
    assert _disjoint_restriction(pairs, 4) is None  # six clauses on four cells


def test_a_stage_one_budget_overrun_solves_the_disjoint_restriction():
    g = grid(["......", "......"])
    clauses = [np.array([4, 5]), np.array([5, 11]), np.array([10, 11])]
    # two robots suffice (one on cell 5 or 11 serves two clauses); the restriction needs three
    pair = g.team_model([0, 6])
    assert plan_tapf(pair, clauses=clauses).status == PlanStatus.OPTIMAL
    short = plan_tapf(pair, clauses=clauses, options=TapfOptions(stage_one_budget_s=0))
    assert short.status == PlanStatus.LIMIT and "team can cover" in short.message
    model = g.team_model([0, 6, 1])
    exact = plan_tapf(model, clauses=clauses)
    assert exact.status == PlanStatus.OPTIMAL
    assert exact.stats.stage_one_milp.status is MilpStatus.OPTIMAL
    verify(model, exact, clauses=clauses)
    rushed = plan_tapf(model, clauses=clauses, options=TapfOptions(stage_one_budget_s=0))
    assert rushed.status == PlanStatus.FEASIBLE and "not proven" in rushed.message
    assert "disjoint restriction" in rushed.stats.clause_structure
    verify(model, rushed, clauses=clauses)
    assert rushed.stats.metrics.moves >= exact.stats.metrics.moves
