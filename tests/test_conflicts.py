"""The independent conflict checker catches every planted problem, and only those."""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.petri.conflicts import check_grid_paths, check_runs

# a 3 x 3 grid of cells 0..8 (row-major), 4-neighbour edges in both directions
_E = [
    (0, 1),
    (1, 2),
    (3, 4),
    (4, 5),
    (6, 7),
    (7, 8),
    (0, 3),
    (3, 6),
    (1, 4),
    (4, 7),
    (2, 5),
    (5, 8),
]
SRC = np.array([a for a, b in _E] + [b for a, b in _E])
DST = np.array([b for a, b in _E] + [a for a, b in _E])


def check(runs, **kw):
    return check_runs(np.asarray(runs), n_cells=9, src=SRC, dst=DST, **kw)


def kinds(verdict):
    return sorted(verdict.counts)


def test_a_clean_plan_passes_with_starts_and_goals():
    runs = [[0, 1, 2, 2], [6, 7, 8, 5]]
    v = check(runs, starts=[0, 6], goals=[5, 2])  # anonymous goals: any order
    assert v.ok and v.problems == () and v.counts == {}
    assert v.n_robots == 2 and v.n_steps == 3
    assert "no conflict" in v.summary()
    assert not check(runs, goals=[5, 2], ordered_goals=True).ok
    assert check(runs, goals=[2, 5], ordered_goals=True).ok


def test_vertex_conflict_is_caught_with_step_robots_and_cell():
    v = check([[0, 1, 2], [4, 1, 0]])
    assert not v.ok and kinds(v) == ["vertex"]
    (p,) = v.problems
    assert (p.step, set(p.robots), p.cells) == (1, {0, 1}, (1,))
    assert "step 1" in p.message and "cell 1" in p.message


def test_three_robots_in_one_cell_are_two_conflicts():
    v = check([[0, 1], [2, 1], [4, 1]])
    assert v.counts == {"vertex": 2}


def test_swap_is_caught_but_following_and_rotation_are_allowed():
    v = check([[0, 1], [1, 0]])
    assert kinds(v) == ["swap"] and v.counts["swap"] == 1
    assert v.problems[0].step == 1 and set(v.problems[0].robots) == {0, 1}
    # following: robot 1 enters cell 1 in the step robot 0 leaves it
    assert check([[1, 2], [0, 1]]).ok
    # rotation around the 2 x 2 block 0-1-4-3
    assert check([[0, 1], [1, 4], [4, 3], [3, 0]]).ok


def test_a_swap_later_in_the_plan_names_its_step():
    v = check([[0, 0, 1, 2], [2, 1, 0, 0]])
    assert kinds(v) == ["swap"] and v.problems[0].step == 2


def test_non_neighbour_moves_are_jumps():
    v = check([[0, 4]])  # diagonal
    assert kinds(v) == ["move"] and v.problems[0].cells == (0, 4)
    assert kinds(check([[0, 2]])) == ["move"]  # two cells at once


def test_wrong_starts_and_goals():
    v = check([[0, 1], [6, 7]], starts=[0, 3])
    assert kinds(v) == ["start"] and v.problems[0].robots == (1,)
    v = check([[0, 1], [6, 7]], goals=[1, 8])
    assert kinds(v) == ["goal"] and v.counts["goal"] == 2  # 8 unreached, 7 not a goal
    v = check([[0, 1], [6, 7]], goal_clauses=[[1, 2], [8, 5]])
    assert kinds(v) == ["goal"] and "clause 1" in v.problems[0].message
    assert check([[0, 1], [6, 7]], goal_clauses=[[1, 2], [7]]).ok


def test_bad_cells_and_shapes():
    assert kinds(check([[0, 9]])) == ["cell"]
    assert kinds(check([[-1, 0]])) == ["cell"]
    assert kinds(check(np.array([[0.0, 1.0]]))) == ["shape"]
    assert kinds(check(np.array([0, 1]))) == ["shape"]
    assert kinds(check([[0, 1]], starts=[0, 1])) == ["shape"]
    assert kinds(check([[0, 1]], goals=[1, 2])) == ["shape"]


def test_counts_stay_complete_beyond_the_detail_cap():
    n = 30
    runs = np.zeros((n, 2), dtype=np.int64)  # 30 robots in cell 0 at steps 0 and 1
    v = check_runs(runs, n_cells=9, src=SRC, dst=DST, max_problems=5)
    assert len(v.problems) == 5 and v.counts == {"vertex": 2 * (n - 1)}
    assert "(and 53 more)" in v.summary(limit=5)


# grid paths: a 3 x 4 map whose cell (x=1, y=1) is blocked
FREE = np.array(
    [
        [True, True, True, True],
        [True, False, True, True],
        [True, True, True, True],
    ]
)


def centre(x, y):
    return [x + 0.5, y + 0.5]


def test_grid_paths_clean_plan():
    paths = [[centre(0, 0), centre(1, 0), centre(2, 0)], [centre(0, 2), centre(0, 1), centre(0, 1)]]
    v = check_grid_paths(FREE, paths, starts_xy=[[0, 0], [0, 2]], goals_xy=[[0, 1], [2, 0]])
    assert v.ok, v.summary()


@pytest.mark.parametrize(
    ("paths", "kind", "needle"),
    [
        ([[centre(0, 0), centre(1, 1)]], "cell", "blocked"),
        ([[centre(3, 2), centre(4, 2)]], "cell", "outside"),
        ([[centre(0, 0), [1.2, 0.5]]], "cell", "not a cell centre"),
        ([[centre(0, 0), centre(2, 0)]], "move", "not neighbours"),
        ([[centre(0, 2), centre(1, 1.0 + 0)]], "cell", "blocked"),
        ([[centre(2, 1), centre(3, 2)]], "move", "not neighbours"),  # diagonal
        ([[centre(0, 0), centre(1, 0)], [centre(2, 0), centre(1, 0)]], "vertex", "both in"),
        ([[centre(0, 0), centre(1, 0)], [centre(1, 0), centre(0, 0)]], "swap", "swap"),
    ],
)
def test_grid_paths_planted_problems(paths, kind, needle):
    v = check_grid_paths(FREE, paths)
    assert not v.ok and kind in v.counts, v.summary()
    assert needle in v.summary()


def test_grid_paths_shapes_starts_and_goals():
    v = check_grid_paths(FREE, [[centre(0, 0)], [centre(2, 0), centre(3, 0)]])
    assert kinds(v) == ["shape"] and "different lengths" in v.summary()
    assert kinds(check_grid_paths(FREE, [])) == ["shape"]
    assert kinds(check_grid_paths(FREE, [[[0.5, 0.5, 0.5]]])) == ["shape"]
    paths = [[centre(0, 0), centre(1, 0)]]
    assert kinds(check_grid_paths(FREE, paths, starts_xy=[[2, 0]])) == ["start"]
    assert kinds(check_grid_paths(FREE, paths, goals_xy=[[2, 0]])) == ["goal"]
    assert check_grid_paths(FREE, paths, goal_clauses_xy=[[[3, 2], [1, 0]]]).ok
    assert kinds(check_grid_paths(FREE, paths, goal_clauses_xy=[[[3, 2]]])) == ["goal"]
