"""A constructive plan for conjunctions of literals, when HiGHS finds nothing in its time.

On large decompositions (thousands of cells) HiGHS can spend the whole time limit on the
horizon-free relaxation and on the first k-step MILP without finding any solution, although the
mission is easy: the seed's missions, and most in practice, are conjunctions of literals
(``R``, ``!R``, ``final(R)``, ``!final(R)``).  For those, :func:`greedy_walks` builds robot walks
directly on the cell graph, avoiding the cells of every region whose visit is forbidden:

1. every ``final(R)`` gets a robot ending in a cell of ``R`` (and outside every region of a
   ``!final``): robots are assigned to the regions by a minimum-cost assignment on shortest-path
   lengths, and walk there;
2. every other robot stays, unless its start lies in a region of a ``!final``: then it walks to
   the nearest cell outside all of them;
3. every ``R`` still unvisited gets a detour (go and come back) of the robot passing nearest to
   it (:func:`petriplan.planners.boolean.relax.detour_plan`).

The walks are returned only when they satisfy the mission (checked), as a plan that
:func:`petriplan.planners.boolean.plan_boolean` keeps as its incumbent: feasible, not optimal.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from petriplan.errors import InternalError
from petriplan.petri.flows import runs_from_walks
from petriplan.petri.runs import firings_of_runs, markings_of_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.relax import Walks, detour_plan
from petriplan.spec.boolean import Final, Formula, Visit, evaluate
from petriplan.spec.clauses import ClauseForm

__all__ = ["greedy_walks"]


def _literals(cf: ClauseForm) -> tuple[set[str], set[str], set[str], set[str]] | None:
    """``(visit, no_visit, final, no_final)`` region names when ``cf`` is a conjunction of
    literals over atoms, else ``None``."""
    if cf.n_aux or any(len(c) != 1 for c in cf.clauses):
        return None
    sets: tuple[set[str], set[str], set[str], set[str]] = (set(), set(), set(), set())
    for (lit,) in cf.clauses:
        atom = cf.atoms[abs(lit) - 1]
        if isinstance(atom, Visit):
            sets[0 if lit > 0 else 1].add(atom.region)
        elif isinstance(atom, Final):
            sets[2 if lit > 0 else 3].add(atom.region)
        else:  # pragma: no cover - atoms are visits and finals
            return None
    return sets


def _path(pred: np.ndarray, source: int, target: int) -> list[int]:
    """The cells from ``source`` to ``target`` in a predecessor row of a search from
    ``source`` (the caller knows ``target`` is reachable)."""
    out = [target]
    while out[-1] != source:
        p = int(pred[out[-1]])
        if p < 0:
            raise InternalError(f"cell {target} is not reachable from cell {source}")
        out.append(p)
    return out[::-1]


def greedy_walks(
    model: TeamModel,
    spec: Formula,
    cf: ClauseForm,
    forbidden: np.ndarray | None,
    k_fixed: int | None = None,
) -> Walks | None:
    """Robot walks that satisfy ``spec`` (see the module), or ``None`` when ``spec`` is not a
    conjunction of literals or the construction fails."""
    lits = _literals(cf)
    if lits is None:
        return None
    visit, _no_visit, final, no_final = lits
    names = list(model.region_names)
    V = model.V.toarray().astype(bool)
    allowed = np.ones(model.n_places, dtype=bool)
    if forbidden is not None:
        allowed[np.asarray(forbidden, dtype=np.int64)] = False
    keep = allowed[model.src] & allowed[model.dst]
    graph = sp.csr_matrix(
        (np.maximum(model.w[keep], 1e-12), (model.src[keep], model.dst[keep])),
        shape=(model.n_places, model.n_places),
    )
    starts = [int(p) for p in model.robot_places]
    if not all(allowed[p] for p in starts):
        return None
    dist, pred = dijkstra(graph, indices=starts, return_predecessors=True)
    end_ok = allowed.copy()
    for name in no_final:
        end_ok &= ~V[names.index(name)]
    goals = sorted(final)
    n = len(starts)
    if len(goals) > n:
        return None
    walks = [[s] for s in starts]
    if goals:
        # cost[r, g]: the nearest admissible cell of goal region g for robot r
        cost = np.full((n, len(goals)), np.inf)
        target = np.full((n, len(goals)), -1, dtype=np.int64)
        for g, name in enumerate(goals):
            cells = np.flatnonzero(V[names.index(name)] & end_ok)
            if len(cells) == 0:
                return None
            d = dist[:, cells]
            best = np.argmin(d, axis=1)
            cost[:, g] = d[np.arange(n), best]
            target[:, g] = cells[best]
        big = 1e6 * (1.0 + np.nanmax(np.where(np.isfinite(cost), cost, 0.0)))
        from scipy.optimize import linear_sum_assignment  # scipy.optimize is slow to import

        rows, cols = linear_sum_assignment(np.where(np.isfinite(cost), cost, big))
        for r, g in zip(rows, cols, strict=True):
            if not np.isfinite(cost[r, g]):
                return None
            walks[r] = _path(pred[r], starts[r], int(target[r, g]))
    moved = {int(r) for r in (rows if goals else [])}
    for r in range(n):
        if r in moved or end_ok[starts[r]]:
            continue
        cells = np.flatnonzero(end_ok)
        if len(cells) == 0 or not np.isfinite(dist[r, cells]).any():
            return None
        walks[r] = _path(pred[r], starts[r], int(cells[np.argmin(dist[r, cells])]))
    runs = runs_from_walks(walks)
    markings = markings_of_runs(runs, model.n_places)
    seen = {names[g] for g in np.flatnonzero(V @ markings.sum(axis=0) > 0)}
    missing = [names.index(name) for name in sorted(visit - seen)]
    if missing:
        return detour_plan(model, spec, walks, missing, forbidden, k_fixed)
    if k_fixed is not None:
        if runs.shape[1] - 1 > k_fixed:
            return None
        runs = runs_from_walks(walks, k_fixed)
        markings = markings_of_runs(runs, model.n_places)
    ended = {names[g] for g in np.flatnonzero(V @ markings[-1] > 0)}
    if not evaluate(spec, seen, ended):
        return None
    return Walks(runs, markings, firings_of_runs(model, runs))
