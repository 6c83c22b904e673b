"""From firing vectors to individual robot runs (the token game on the team net)."""

from __future__ import annotations

import numpy as np

from petriplan.errors import InternalError
from petriplan.petri.team import TeamModel

__all__ = ["check_firings", "firings_of_runs", "token_runs", "markings_of_runs"]


def check_firings(model: TeamModel, markings: np.ndarray, firings: np.ndarray) -> None:
    """Check that the firings reproduce the markings step by step.

    Checks ``m_i = m_{i-1} + C sigma_i``, ``m_{i-1} >= Pre sigma_i`` (every firing consumes a
    token present at the start of its step) and ``sigma_i >= 0``.

    Parameters
    ----------
    model : TeamModel
        The net.
    markings : (k+1, P) int array
        The markings, the first one ``model.m0``.
    firings : (k, T) int array
        The firing counts of every step.

    Raises
    ------
    InternalError
        When they do not (a planner produced them, so this is a bug).
    """
    m = np.asarray(markings)
    s = np.asarray(firings)
    k = s.shape[0]
    if m.shape != (k + 1, model.n_places) or s.shape != (k, model.n_transitions):
        raise InternalError(f"markings {m.shape} and firings {s.shape} do not fit the net")
    if not np.array_equal(m[0], model.m0):
        raise InternalError("the first marking is not the initial marking")
    if (s < 0).any():
        raise InternalError("negative firing count")
    C, pre = model.C, model.pre
    for i in range(k):
        if ((pre @ s[i]) > m[i]).any():
            raise InternalError(f"step {i + 1} fires more transitions than tokens present")
        if not np.array_equal(m[i] + C @ s[i], m[i + 1]):
            raise InternalError(f"step {i + 1}: markings do not follow the state equation")


def token_runs(model: TeamModel, markings: np.ndarray, firings: np.ndarray) -> np.ndarray:
    """One synchronised run of places per robot, consistent with the markings.

    Robots are the tokens of ``model.robot_places`` in order.  Tokens are identical, so at each
    step the robots in a place are given to the firings leaving it in robot order; the robots
    left over stay.

    Parameters
    ----------
    model : TeamModel
        The net.
    markings : (k+1, P) int array
        The markings.
    firings : (k, T) int array
        The firing counts of every step.

    Returns
    -------
    (N, k+1) int array
        The place of every robot at every step; it reproduces every marking exactly.

    Raises
    ------
    InternalError
        When the firings do not reproduce the markings (see :func:`check_firings`).
    """
    check_firings(model, markings, firings)
    s = np.asarray(firings)
    k = s.shape[0]
    n = model.n_robots
    runs = np.empty((n, k + 1), dtype=np.int64)
    runs[:, 0] = model.robot_places
    src, dst = model.src, model.dst
    for i in range(k):
        current = runs[:, i]
        nxt = current.copy()
        fired = np.flatnonzero(s[i])
        if len(fired):
            order = fired[np.lexsort((fired, src[fired]))]
            by_place: dict[int, list[int]] = {}
            for r in range(n):
                by_place.setdefault(int(current[r]), []).append(r)
            for t in order:
                pool = by_place.get(int(src[t]), [])
                count = int(s[i, t])
                if len(pool) < count:  # pragma: no cover - excluded by check_firings
                    raise InternalError("not enough robots for the firings")
                for r in pool[:count]:
                    nxt[r] = dst[t]
                del pool[:count]
        runs[:, i + 1] = nxt
    if not np.array_equal(markings_of_runs(runs, model.n_places), np.asarray(markings)):
        raise InternalError("robot runs do not reproduce the markings")
    return runs


def markings_of_runs(runs: np.ndarray, n_places: int) -> np.ndarray:
    """The markings that runs produce.

    Parameters
    ----------
    runs : (N, k+1) int array
        The place of every robot at every step.
    n_places : int
        Places of the net, ``P``.

    Returns
    -------
    (k+1, P) int array
        Robots per place at every step.
    """
    runs = np.asarray(runs)
    k1 = runs.shape[1]
    out = np.zeros((k1, n_places), dtype=np.int64)
    for i in range(k1):
        out[i] = np.bincount(runs[:, i], minlength=n_places)
    return out


def firings_of_runs(model: TeamModel, runs: np.ndarray) -> np.ndarray:
    """The firing vectors that unit-step runs make.

    Parameters
    ----------
    model : TeamModel
        The net.
    runs : (N, k+1) int array
        The place of every robot at every step; each step stays or moves to a neighbour.

    Returns
    -------
    (k, T) int array
        Firing counts of every step.

    Raises
    ------
    InternalError
        When a run moves between places that no transition joins.
    """
    runs = np.asarray(runs, dtype=np.int64)
    k = runs.shape[1] - 1
    firings = np.zeros((k, model.n_transitions), dtype=np.int64)
    r, t = np.nonzero(runs[:, 1:] != runs[:, :-1])
    if len(r):
        a, b = runs[r, t], runs[r, t + 1]
        tr = np.asarray(model.adjacency[a, b]).ravel().astype(np.int64) - 1
        if (tr < 0).any():
            raise InternalError("a run moves between cells that are not adjacent")
        np.add.at(firings, (t, tr), 1)
    return firings
