"""Target swapping (TSWAP) for anonymous teams on grids: every plan is checked by the conflict
checker, every robot arrives, the assignments are permutations, the bottleneck assignment is
optimal (against brute force) and a lower bound of the makespan-optimal plan (the
time-expanded flow), and the command line's ``--method tswap`` plans and refuses what it
cannot use."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from petriplan.cli import main
from petriplan.errors import InputError
from petriplan.petri.conflicts import check_runs
from petriplan.petri.grid import Grid
from petriplan.planners.teams.swap import csr_of, plan_swap, tswap
from petriplan.planners.teams.tapf import TapfOptions, plan_tapf

UNREACHABLE = 10**9


def distance_fields(indptr, indices, goals) -> np.ndarray:
    """(G, V): every cell's moves to every goal, by a plain breadth-first search here (the
    planner's own searches are lazy: this is their reference)."""
    n = len(indptr) - 1
    out = np.full((len(goals), n), UNREACHABLE, dtype=np.int64)
    for row, goal in zip(out, goals, strict=True):
        row[goal] = 0
        frontier = [int(goal)]
        while frontier:
            nxt = []
            for v in frontier:
                for m in indices[indptr[v] : indptr[v + 1]]:
                    if row[m] > row[v] + 1:
                        row[m] = row[v] + 1
                        nxt.append(int(m))
            frontier = nxt
    return out


def _room(rng: np.random.Generator, h: int, w: int, blocked: float) -> np.ndarray:
    """A random grid, its free cells kept to their largest connected part."""
    free = rng.random((h, w)) >= blocked
    grid = Grid(free)
    indptr, indices = csr_of(grid.team_model(np.array([0])))
    label = -np.ones(grid.n_cells, dtype=int)
    for v in range(grid.n_cells):
        if label[v] < 0:
            label[distance_fields(indptr, indices, np.array([v]))[0] < UNREACHABLE] = v
    biggest = np.bincount(label).argmax()
    keep = np.zeros_like(free)
    rc = grid.rows_cols[label == biggest]
    keep[rc[:, 0], rc[:, 1]] = True
    return keep


def _instance(seed: int, n: int, h: int = 12, w: int = 14, blocked: float = 0.2):
    rng = np.random.default_rng(seed)
    grid = Grid(_room(rng, h, w, blocked))
    n = min(n, grid.n_cells // 2)
    starts = rng.permutation(grid.n_cells)[:n]
    goals = rng.permutation(grid.n_cells)[:n]
    return grid, starts, goals


def _perfect(cost: np.ndarray, limit: int) -> np.ndarray | None:
    """A goal -> start matching using pairs of cost <= limit (Kuhn's augmenting paths), or
    None: the reference for the planner's sparse bottleneck search."""
    n = len(cost)
    owner = [-1] * n

    def reach(g: int, seen: set[int]) -> bool:
        for s in range(n):
            if cost[g, s] <= limit and s not in seen:
                seen.add(s)
                if owner[s] == -1 or reach(owner[s], seen):
                    owner[s] = g
                    return True
        return False

    if not all(reach(g, set()) for g in range(n)):
        return None
    start_of = np.empty(n, dtype=int)
    start_of[owner] = np.arange(n)
    return start_of


def assign_bottleneck(cost: np.ndarray) -> np.ndarray:
    """The bottleneck-optimal goal -> start assignment: the least limit with a perfect
    matching."""
    for limit in np.unique(cost):
        found = _perfect(cost, int(limit))
        if found is not None:
            return found
    raise AssertionError("no perfect matching at all")


def _check(grid: Grid, starts, goals, runs) -> None:
    model = grid.team_model(starts)
    verdict = check_runs(
        runs, n_cells=model.n_places, src=model.src, dst=model.dst, starts=starts, goals=goals
    )
    assert verdict.ok, verdict.summary()
    assert sorted(runs[:, -1]) == sorted(goals)  # every goal occupied at the end


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("n", [1, 5, 30, 60])
def test_every_robot_arrives_without_conflict(seed, n):
    grid, starts, goals = _instance(seed, n)
    indptr, indices = csr_of(grid.team_model(starts))
    res = tswap(indptr, indices, starts, goals, coords=grid.rows_cols)
    assert res.solved
    _check(grid, starts, goals, res.runs)
    assert res.runs.shape[1] - 1 >= res.bottleneck  # nobody arrives before its distance
    field = distance_fields(indptr, indices, goals)
    assert res.bottleneck <= field[:, starts].max()


def test_a_full_room_and_a_corridor():
    # every cell taken: nobody can move, and nobody needs to
    free = np.ones((3, 4), dtype=bool)
    grid = Grid(free)
    cells = np.arange(grid.n_cells)
    res = tswap(*csr_of(grid.team_model(cells)), cells, cells[::-1].copy())
    assert res.solved and res.runs.shape[1] == 1
    # two robots at the two ends of a corridor, the goals the other way round: they swap goals
    corridor = Grid(np.ones((1, 7), dtype=bool))
    starts, goals = np.array([0, 6]), np.array([6, 0])
    res = tswap(*csr_of(corridor.team_model(starts)), starts, goals)
    assert res.solved and res.runs.shape[1] - 1 == 0
    # a corridor with robots queued behind each other and goals beyond the far end
    starts, goals = np.array([0, 1, 2]), np.array([4, 5, 6])
    res = tswap(*csr_of(corridor.team_model(starts)), starts, goals)
    _check(corridor, starts, goals, res.runs)
    assert res.runs.shape[1] - 1 == 4  # the robots move as one train


def test_a_tiny_queue_finishes_searches_wholesale_with_the_same_plans():
    grid, starts, goals = _instance(3, 60, h=16, w=16)
    csr = csr_of(grid.team_model(starts))
    lazy = tswap(*csr, starts, goals, coords=grid.rows_cols, orders=1)
    whole = tswap(*csr, starts, goals, coords=grid.rows_cols, orders=1, queue_cells=16)
    _check(grid, starts, goals, whole.runs)
    assert whole.bottleneck == lazy.bottleneck and whole.assigned_sum == lazy.assigned_sum


@pytest.mark.parametrize("seed", range(20))
def test_the_reference_bottleneck_assignment_is_optimal(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 7))
    cost = rng.integers(0, 12, size=(n, n)).astype(np.int32)
    best = min(max(cost[g, p[g]] for g in range(n)) for p in itertools.permutations(range(n)))
    start_of = assign_bottleneck(cost)
    assert sorted(start_of) == list(range(n))  # a permutation
    assert cost[np.arange(n), start_of].max() == best


@pytest.mark.parametrize("seed", range(6))
def test_the_bottleneck_bound_is_below_the_optimal_makespan(seed):
    grid, starts, goals = _instance(seed, 12, h=8, w=9)
    model = grid.team_model(starts)
    optimal = plan_tapf(model, goals, options=TapfOptions(method="time-expanded"))
    assert optimal.has_plan
    best = tswap(*csr_of(model), starts, goals, coords=grid.rows_cols, assignment="bottleneck")
    greedy = tswap(*csr_of(model), starts, goals, coords=grid.rows_cols)
    cost = distance_fields(*csr_of(model), goals)[:, starts]
    exact = cost[np.arange(len(goals)), assign_bottleneck(cost)].max()
    assert best.bottleneck == exact  # reported from the fields, as assigned
    assert best.bottleneck <= optimal.k <= best.runs.shape[1] - 1
    assert best.bottleneck <= greedy.bottleneck
    _check(grid, starts, goals, best.runs)


def test_bad_input_is_refused():
    grid = Grid(np.array([[True, True, False, True]]))  # two parts
    starts, goals = np.array([0, 1]), np.array([0, 2])
    with pytest.raises(InputError, match="not connected"):
        tswap(*csr_of(grid.team_model(starts)), starts, goals)
    with pytest.raises(InputError, match="distinct"):
        tswap(*csr_of(grid.team_model(starts)), np.array([0, 0]), goals)
    with pytest.raises(InputError, match="assignment"):
        tswap(*csr_of(grid.team_model(starts)), starts, np.array([1, 0]), assignment="best")


def test_plan_swap_checks_and_reports():
    grid, starts, goals = _instance(5, 40)
    plan = plan_swap(grid.team_model(starts), goals, coords=grid.rows_cols)
    assert plan.status.value == "feasible" and plan.method == "tswap"
    st = plan.stats
    assert st.verified and st.metrics.makespan == plan.k >= st.assigned_bottleneck
    assert st.sum_of_costs >= st.assigned_sum and st.kernels_seconds >= 0
    _check(grid, starts, goals, plan.runs)


MAP = (
    "type octile\nheight 6\nwidth 8\nmap\n"
    + "\n".join(["........", ".@@..@..", ".@@..@..", "........", "..@@....", "........"])
    + "\n"
)


def _scen(grid_text: str, pairs) -> str:
    lines = ["version 1"]
    for (sx, sy), (gx, gy) in pairs:
        lines.append(f"0\tm.map\t8\t6\t{sx}\t{sy}\t{gx}\t{gy}\t1")
    return "\n".join(lines) + "\n"


def test_the_command_line_plans_with_tswap_and_refuses_flags(tmp_path: Path, capsys):
    (tmp_path / "m.map").write_text(MAP)
    pairs = [((0, 0), (7, 5)), ((7, 0), (0, 5)), ((3, 3), (4, 0)), ((0, 3), (6, 3))]
    (tmp_path / "m.scen").write_text(_scen(MAP, pairs))
    out = tmp_path / "plan.json"
    base = ["movingai", str(tmp_path / "m.map"), str(tmp_path / "m.scen"), "--agents", "4"]
    assert main([*base, "--method", "tswap", "--out", str(out)]) == 0
    said = capsys.readouterr().out
    assert "TSWAP plan" in said and "no conflict" in said
    doc = json.loads(out.read_text())
    assert doc["status"] == "feasible" and len(doc["robots"]) == 4
    assert doc["stats"]["verified"] is True and doc["stats"]["assignment"] == "bottleneck"
    for flag in (["--time-limit", "3"], ["--no-retime"], ["--solver", "highs"]):
        assert main([*base, "--method", "tswap", *flag]) == 2
        assert "does not apply to --method tswap" in capsys.readouterr().err
