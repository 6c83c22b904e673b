"""The Boolean planner against optima worked out by hand.

The other planner tests compare the planner with itself (across horizons, formulations, back-ends);
these compare it with plans and objectives computed on paper, on environments small enough to
enumerate every plan.  Each case is planned with both MILP formulations (``crossings`` and
``seed``), by the default path (the horizon-free relaxation realised as robot walks,
``flow_first=True``) and by the k-step MILP (``flow_first=False``); all four must give the hand
values exactly.

The objective is the seed's: ``lambda * distance + mu * congestion`` (lambda = 1, mu = 1000 by
default) where

* distance = sum over the fired transitions of the net's ``w``, and ``w`` of a move from cell p
  to an adjacent cell q is |centroid(p) - midpoint(shared edge)| + |midpoint - centroid(q)|
  (petriplan/petri/team.py);
* congestion = the largest number of entries into one cell over the whole plan, all robots
  together (the MILP's ``b`` with ``Post sum_i sigma_i <= b``; robots that start in a cell do not
  enter it).

Cells are named by their centroids (looked up in the decomposition, so the test does not depend
on the numbering); runs are compared as cell sequences with the stays removed (the horizon k may
add idle steps) and, for identical robots starting in one cell, as a multiset.
"""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

from petriplan.geometry import decompose
from petriplan.petri import team_model
from petriplan.planners.boolean import BooleanOptions, plan_boolean
from petriplan.planners.result import PlanStatus
from petriplan.scenario import scenario_from_dict
from petriplan.spec import parse

TOL = 1e-9
PATHS = [
    pytest.param(formulation, flow_first, id=f"{formulation}-{name}")
    for formulation in ("crossings", "seed")
    for flow_first, name in ((True, "default"), (False, "k-step-milp"))
]


def _model(workspace, regions, robots, cell_size):
    scenario = scenario_from_dict(
        {
            "workspace": workspace,
            "regions": {name: {"box": box} for name, box in regions.items()},
            "robots": robots,
        }
    )
    d = decompose(scenario, "rectangular", cell_size=cell_size)
    return d, team_model(d, np.asarray(scenario.robots, dtype=float))


def _cell_ids(d, centroids: dict[str, tuple[float, float]]) -> dict[str, int]:
    """The decomposition's index of each named cell, checked to have that centroid."""
    ids = {}
    for name, c in centroids.items():
        (i,) = d.locate(np.array([c], dtype=float))
        assert i >= 0, f"no cell at {c}"
        assert np.allclose(d.centroids[i], c, atol=TOL), (name, d.centroids[i])
        ids[name] = int(i)
    return ids


def _w(model, p: int, q: int) -> float:
    return float(model.w[model.transition(p, q)])


def _sequences(plan, names: dict[int, str]) -> Counter:
    """Each robot's run as a tuple of cell names without the stays, as a multiset."""
    out = []
    for run in plan.runs:
        seq = [names[int(run[0])]]
        for c in run[1:]:
            if names[int(c)] != seq[-1]:
                seq.append(names[int(c)])
        out.append(tuple(seq))
    return Counter(out)


def _plan(model, spec, formulation, flow_first):
    plan = plan_boolean(
        model, parse(spec), BooleanOptions(formulation=formulation, flow_first=flow_first)
    )
    assert plan.status == PlanStatus.OPTIMAL, plan.message
    assert plan.has_plan
    # the path asked for is the one that ran
    from_relaxation = plan.stats.solved_by.startswith("horizon-free relaxation")
    assert from_relaxation == flow_first, plan.stats.solved_by
    return plan


def _check(plan, objective, distance, congestion):
    assert abs(plan.objective - objective) <= TOL, plan.objective
    assert abs(plan.stats.metrics.objective - objective) <= TOL
    assert abs(plan.stats.metrics.distance - distance) <= TOL, plan.stats.metrics.distance
    assert plan.stats.metrics.congestion == congestion
    assert plan.stats.weights.lam == 1.0 and plan.stats.weights.mu == 1000.0


# ---------------------------------------------------------------------------------------------
# A corridor of three 2 x 1 cells (workspace [0, 6] x [0, 1], cells of side <= 2):
#
#     +-------+-------+-------+
#     |   L   |   M   |   R   |        L = region A, R = region B
#     +-------+-------+-------+
#     0       2       4       6
#
# Centroids L (1, .5), M (3, .5), R (5, .5); shared edges x = 2 and x = 4, midpoints (2, .5) and
# (4, .5).  w(L<->M) = |(1,.5)-(2,.5)| + |(2,.5)-(3,.5)| = 1 + 1 = 2, and w(M<->R) = 2 alike.

CORRIDOR = {
    "workspace": [0, 0, 6, 1],
    "regions": {"A": [0, 0, 2, 1], "B": [4, 0, 6, 1]},
    "cell_size": 2.0,
}
CORRIDOR_CELLS = {"L": (1.0, 0.5), "M": (3.0, 0.5), "R": (5.0, 0.5)}


def _corridor(robots):
    d, model = _model(CORRIDOR["workspace"], CORRIDOR["regions"], robots, CORRIDOR["cell_size"])
    assert d.n_cells == 3
    ids = _cell_ids(d, CORRIDOR_CELLS)
    for p, q in (("L", "M"), ("M", "L"), ("M", "R"), ("R", "M")):
        assert abs(_w(model, ids[p], ids[q]) - 2.0) <= TOL
    assert model.n_transitions == 4  # L and R are not adjacent
    return model, {i: name for name, i in ids.items()}


@pytest.mark.parametrize(("formulation", "flow_first"), PATHS)
def test_one_robot_visits_a_then_ends_in_b(formulation, flow_first):
    # One robot starts in M; mission A & final(B): visit L at some time, end in R.
    # It must go to L (the only cell of A) and then to R (the only cell of B); the shortest walk
    # is M -> L -> M -> R: three moves of w = 2, distance 6.  Entries: L once, M once, R once
    # (the start in M is no entry), so congestion 1.  Any other plan that meets the mission
    # contains this walk (L before R, and R is reached from L only through M), so it is at least
    # as long and enters at least one cell at least once.
    # Optimum: 1 * 6 + 1000 * 1 = 1006.
    model, names = _corridor([[3.0, 0.5]])
    plan = _plan(model, "A & final(B)", formulation, flow_first)
    _check(plan, objective=1006.0, distance=6.0, congestion=1)
    assert _sequences(plan, names) == Counter({("M", "L", "M", "R"): 1})


@pytest.mark.parametrize(("formulation", "flow_first"), PATHS)
def test_two_robots_leave_a_through_one_cell(formulation, flow_first):
    # Two robots start in L; mission final(B) & !final(A): someone ends in R, nobody ends in L.
    # Both must leave L, and L's only neighbour is M, so M is entered twice: congestion >= 2.
    # One robot must reach R: L -> M -> R (distance 4); the other must at least leave L:
    # L -> M (distance 2).  Distance 6, congestion 2 (M twice, R once); sending the second robot
    # on to R too would cost 2 more and enter R twice.
    # Optimum: 1 * 6 + 1000 * 2 = 2006; runs {L M R, L M} (the robots are interchangeable).
    model, names = _corridor([[1.0, 0.5], [1.0, 0.5]])
    plan = _plan(model, "final(B) & !final(A)", formulation, flow_first)
    _check(plan, objective=2006.0, distance=6.0, congestion=2)
    assert _sequences(plan, names) == Counter({("L", "M", "R"): 1, ("L", "M"): 1})


# ---------------------------------------------------------------------------------------------
# A 2 x 2 block of unit cells (workspace [0, 2] x [0, 2], cells of side <= 1):
#
#     +-----+-----+
#     | NW  | NE  |        SW = region A, NE = region B
#     +-----+-----+
#     | SW  | SE  |
#     +-----+-----+
#
# Centroids SW (.5,.5), SE (1.5,.5), NW (.5,1.5), NE (1.5,1.5).  Cells that share an edge are
# adjacent, w = .5 + .5 = 1 for each such move; SW and NE (and SE and NW) touch at a corner only
# and are not adjacent.

BLOCK_CELLS = {"SW": (0.5, 0.5), "SE": (1.5, 0.5), "NW": (0.5, 1.5), "NE": (1.5, 1.5)}


@pytest.mark.parametrize(("formulation", "flow_first"), PATHS)
def test_two_robots_spread_out_to_avoid_congestion(formulation, flow_first):
    # Two robots start in SW; mission final(B) & !final(A): someone ends in NE, nobody in SW.
    # One robot goes SW -> SE -> NE or SW -> NW -> NE (distance 2, the fewest moves to NE); the
    # other must leave SW, at least one move (distance 1), total distance >= 3.  With distance 3
    # the second robot makes one move, into SE or NW: into the cell the first robot did not
    # cross, every cell is entered once, congestion 1 (into the same one: congestion 2, 1000
    # more).  Congestion 0 is impossible (someone must move).
    # Optimum: 1 * 3 + 1000 * 1 = 1003, runs {SW SE NE, SW NW} or {SW NW NE, SW SE}.
    d, model = _model([0, 0, 2, 2], {"A": [0, 0, 1, 1], "B": [1, 1, 2, 2]}, [[0.5, 0.5]] * 2, 1.0)
    assert d.n_cells == 4
    ids = _cell_ids(d, BLOCK_CELLS)
    names = {i: name for name, i in ids.items()}
    for p, q in (("SW", "SE"), ("SW", "NW"), ("SE", "NE"), ("NW", "NE")):
        assert abs(_w(model, ids[p], ids[q]) - 1.0) <= TOL
        assert abs(_w(model, ids[q], ids[p]) - 1.0) <= TOL
    assert model.n_transitions == 8  # four edges, both ways; no diagonal moves
    plan = _plan(model, "final(B) & !final(A)", formulation, flow_first)
    _check(plan, objective=1003.0, distance=3.0, congestion=1)
    assert _sequences(plan, names) in (
        Counter({("SW", "SE", "NE"): 1, ("SW", "NW"): 1}),
        Counter({("SW", "NW", "NE"): 1, ("SW", "SE"): 1}),
    )
