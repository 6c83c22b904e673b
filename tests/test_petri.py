"""The team Petri net (Algorithm 1) and the token game."""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.errors import InternalError
from petriplan.petri import markings_of_runs, team_model, token_runs


def test_net_structure(seed_model):
    d, m = seed_model
    P, T = m.n_places, m.n_transitions
    assert d.n_cells == P and 2 * d.n_edges == T
    pre, post, C = m.pre.toarray(), m.post.toarray(), m.C.toarray()
    assert pre.shape == post.shape == (P, T)
    # every transition has one input and one output place, different and adjacent
    assert (pre.sum(axis=0) == 1).all() and (post.sum(axis=0) == 1).all()
    assert (m.src != m.dst).all()
    assert np.array_equal(C, post - pre)
    pairs = {tuple(e) for e in d.edges}
    for s, t in zip(m.src, m.dst, strict=True):
        assert (min(s, t), max(s, t)) in pairs
    # one transition per ordered adjacent pair
    assert len({(int(s), int(t)) for s, t in zip(m.src, m.dst, strict=True)}) == T
    # observation matrix = labels
    assert np.array_equal(m.V.toarray().astype(bool), d.labels.T)
    # costs: centroid -> edge midpoint -> centroid, symmetric, at least the centroid distance
    direct = np.linalg.norm(d.centroids[m.src] - d.centroids[m.dst], axis=1)
    assert (m.w >= direct - 1e-12).all()
    assert np.allclose(m.w[0::2], m.w[1::2])


def test_initial_marking_counts_robots(seed_scenario, seed_model):
    d, m = seed_model
    assert m.m0.sum() == seed_scenario.n_robots
    cells = d.locate(seed_scenario.robots)
    assert np.array_equal(m.robot_places, cells)
    assert np.array_equal(np.bincount(cells, minlength=m.n_places), m.m0)


def test_net_does_not_grow_with_the_team(seed_scenario, seed_model):
    d, m = seed_model
    big = team_model(d, np.repeat(seed_scenario.robots, 20, axis=0))
    assert big.n_places == m.n_places and big.n_transitions == m.n_transitions
    assert (big.pre != m.pre).nnz == 0 and (big.post != m.post).nnz == 0
    assert big.m0.sum() == 20 * m.m0.sum()
    again = m.with_robots(big.robot_places)
    assert np.array_equal(again.m0, big.m0)


def test_start_outside_every_cell_is_an_input_error(seed_model):
    from petriplan.errors import ScenarioError

    d, _ = seed_model
    with pytest.raises(ScenarioError, match="robots\\[0\\]"):
        team_model(d, np.array([[6.0, 5.0]]))  # inside an obstacle


def _random_firings(m, k, rng):
    """A random legal firing sequence on net ``m``."""
    marks = [m.m0.copy()]
    firings = []
    for _ in range(k):
        cur = marks[-1]
        s = np.zeros(m.n_transitions, dtype=np.int64)
        for p in np.flatnonzero(cur):
            out = np.flatnonzero(m.src == p)
            for _tok in range(cur[p]):
                if rng.random() < 0.7:
                    s[rng.choice(out)] += 1
        firings.append(s)
        marks.append(cur + (m.C @ s).astype(np.int64))
    return np.array(marks), np.array(firings)


@pytest.mark.parametrize("seed", range(5))
def test_runs_reproduce_markings(seed_scenario, seed_model, seed):
    d, m = seed_model
    rng = np.random.default_rng(seed)
    team = team_model(d, np.repeat(seed_scenario.robots, 3, axis=0))
    marks, firings = _random_firings(team, 12, rng)
    runs = token_runs(team, marks, firings)
    assert runs.shape == (team.n_robots, 13)
    assert np.array_equal(markings_of_runs(runs, team.n_places), marks)
    # every robot moves to an adjacent cell or stays, each step
    A = d.adjacency
    for r in range(runs.shape[0]):
        for a, b in zip(runs[r, :-1], runs[r, 1:], strict=True):
            assert a == b or A[a, b] > 0


def test_inconsistent_firings_are_caught(seed_model):
    _, m = seed_model
    marks, firings = _random_firings(m, 3, np.random.default_rng(0))
    bad = marks.copy()
    bad[2] = bad[1]
    if not np.array_equal(bad, marks):
        with pytest.raises(InternalError):
            token_runs(m, bad, firings)
    # firing from an empty place
    empty = np.flatnonzero(m.m0 == 0)[0]
    t = int(np.flatnonzero(m.src == empty)[0])
    s = np.zeros((1, m.n_transitions), dtype=np.int64)
    s[0, t] = 1
    mk = np.array([m.m0, m.m0 + m.C @ s[0]])
    with pytest.raises(InternalError, match="more transitions than tokens"):
        token_runs(m, mk, s)


@pytest.mark.parametrize("seed", range(4))
def test_flow_decomposition_realises_total_firings(seed_scenario, seed_model, seed):
    from petriplan.petri.flows import decompose_flow, empty_cycles, runs_from_walks

    d, m = seed_model
    rng = np.random.default_rng(seed)
    team = team_model(d, np.repeat(seed_scenario.robots, 2, axis=0))
    marks, firings = _random_firings(team, 10, rng)
    total = firings.sum(axis=0)
    walks = decompose_flow(team, total)
    assert walks is not None and empty_cycles(team, total) == []
    # every walk starts at its robot's start, moves between adjacent cells, ends where the
    # tokens end, and together the walks use every firing exactly once
    used = np.zeros(team.n_transitions, dtype=np.int64)
    for r, w in enumerate(walks):
        assert w[0] == team.robot_places[r]
        for a, b in zip(w[:-1], w[1:], strict=True):
            used[team.transition(a, b)] += 1
    assert np.array_equal(used, total)
    runs = runs_from_walks(walks)
    assert np.array_equal(markings_of_runs(runs, team.n_places)[-1], marks[-1])


def test_flow_decomposition_finds_empty_cycles(seed_model):
    from petriplan.petri.flows import decompose_flow, empty_cycles

    d, m = seed_model
    # a 2-cycle between two adjacent cells that hold no robot
    occupied = set(m.robot_places.tolist())
    t = next(
        t for t in range(m.n_transitions) if m.src[t] not in occupied and m.dst[t] not in occupied
    )
    back = m.transition(int(m.dst[t]), int(m.src[t]))
    sigma = np.zeros(m.n_transitions, dtype=np.int64)
    sigma[[t, back]] = 1
    assert decompose_flow(m, sigma) is None
    comps = empty_cycles(m, sigma)
    assert len(comps) == 1 and set(comps[0].tolist()) == {int(m.src[t]), int(m.dst[t])}
