"""The analysis of an LTL mission against a team, shared by the Petri-net LTL planner's methods.

:func:`prepare` reads the automaton with the letters the team can show
(:mod:`petriplan.planners.temporal.common`) and returns a :class:`Prepared` mission:

* the automaton **pruned** to what the team can realise: the edge-cubes no achievable letter
  satisfies are dropped, and so are the cells no accepting run can enter (a robot there makes
  every remaining edge false), until nothing changes;
* its edge-cubes, the stay guards of its states (:func:`~petriplan.spec.automata.stay_guards`),
  the states after the initial marking's letter;
* the **horizon bounds** of the composed MILP (:mod:`petriplan.planners.temporal.composed`): a lower
  bound from the hop distances to the regions the automaton must see, and the automatic cap;
* a **structural proof** of infeasibility when the pruned automaton has no accepting run over
  the letters the team can show (``Prepared.proof``).

The stage MILPs (:mod:`petriplan.planners.temporal.stages`), the quotient check and the composed
MILP all start from it (:func:`petriplan.planners.temporal.petri.plan_ltl_petri`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import shortest_path

from petriplan.errors import InputError
from petriplan.petri.team import TeamModel
from petriplan.planners.temporal.common import TeamLetters, team_letters
from petriplan.spec.automata import (
    MAX_TABLE_PROPS,
    Automaton,
    Edge,
    Guard,
    stay_guards,
    step,
    trim,
)

__all__ = ["Prepared", "prepare", "replace_edges"]


@dataclass(frozen=True)
class Prepared:
    aut: Automaton
    tl: TeamLetters
    cubes: list  # (src, dst, pos, neg) per edge-cube
    stay: tuple[Guard, ...]
    S0: list[int]
    y0: int
    k_lower: int
    k_auto_max: int
    proof: str | None  # a reason the mission is infeasible, when structural


def _reachable(model: TeamModel, live: np.ndarray) -> np.ndarray:
    """Cells some robot can reach through ``live`` cells (starts count when live)."""
    P = model.n_places
    ok = live[model.src] & live[model.dst]
    g = sp.csr_matrix((np.ones(int(ok.sum())), (model.src[ok], model.dst[ok])), shape=(P, P))
    starts = np.unique(model.robot_places)
    starts = starts[live[starts]]
    if not len(starts):
        return np.zeros(P, dtype=bool)
    dist = shortest_path(g, unweighted=True, directed=True, indices=starts)
    return np.isfinite(dist).any(axis=0)


def _achievable_letters(model: TeamModel, tl: TeamLetters, reach: np.ndarray) -> np.ndarray:
    """(2**G,) bool: letters the team can possibly show with robots in the ``reach`` cells (an
    over-approximation: unions of N cell letters or crossing letters)."""
    G = len(tl.propositions)
    pool = set(tl.cell[reach].tolist())
    t_ok = reach[model.src] & reach[model.dst]
    pool |= set((tl.cell[model.src[t_ok]] & tl.cell[model.dst[t_ok]]).tolist())
    pool |= {int(tl.cell[p]) for p in model.robot_places}
    pool_arr = np.array(sorted(pool), dtype=np.int64)
    cur = pool_arr.copy()
    for _ in range(model.n_robots - 1):
        nxt = np.unique(np.bitwise_or.outer(cur, pool_arr).ravel())
        if len(nxt) == len(cur):
            break
        cur = nxt
    care = np.zeros(1 << G, dtype=bool)
    care[cur] = True
    if tl.counts:  # a count may fail while its robots are in its region: either value
        mask = sum(1 << bit for bit, _n in tl.counts)
        for sub in _sub_masks(mask):
            care[cur & ~np.int64(sub)] = True
    return care


def _sub_masks(mask: int) -> list[int]:
    """Every sub-mask of ``mask``."""
    out, sub = [0], mask
    while sub:
        out.append(sub)
        sub = (sub - 1) & mask
    return out


def _prune(model: TeamModel, tl: TeamLetters, aut: Automaton):
    """Drop the edge-cubes no achievable letter satisfies, and the cells no accepting run can
    enter (a robot there makes every remaining edge false), until nothing changes.  Returns
    the pruned automaton, the letters that can occur and the reachable live cells."""
    live = np.ones(model.n_places, dtype=bool)
    cur = aut
    for _ in range(2 * model.n_places + 2):
        reach = _reachable(model, live)
        care = _achievable_letters(model, tl, reach)
        letters = np.flatnonzero(care)
        edges = []
        for e in cur.edges:
            cubes = [
                (p, n)
                for p, n in e.guard.cubes
                if (((letters & p) == p) & ((letters & n) == 0)).any()
            ]
            if cubes:
                edges.append(Edge(e.src, e.dst, Guard(tuple(cubes))))
        nxt = trim(replace_edges(cur, edges))
        negs = np.array([n for e in nxt.edges for _, n in e.guard.cubes], dtype=np.int64)
        plain = tl.cell & ~np.int64(sum(1 << bit for bit, _n in tl.counts))  # a count may fail
        ok = (np.bitwise_and.outer(plain, negs) == 0).any(axis=1) if len(negs) else live & False
        new_live = live & ok
        same = nxt.n_edges == cur.n_edges and nxt.n_states == cur.n_states
        cur = nxt
        if same and np.array_equal(new_live, live):
            break
        live = new_live
    return cur, care, reach & live


def prepare(model: TeamModel, aut: Automaton, lasso: bool) -> Prepared:
    tl = team_letters(model, aut)
    G = len(tl.propositions)
    pruned, care, _live = _prune(model, tl, aut)
    y0 = tl.marking(model.m0)
    S0 = sorted(step(pruned, [pruned.initial], y0))
    proof = None
    if not S0:
        proof = "the team's first observation already violates the mission"
    stay = stay_guards(pruned, care) if G <= MAX_TABLE_PROPS else None
    if stay is None:  # pragma: no cover - guarded by the caller
        raise InputError(f"the Petri-net planner supports at most {MAX_TABLE_PROPS} regions")
    cubes = [(e.src, e.dst, p, n) for e in pruned.edges for p, n in e.guard.cubes]
    # hop distance from the team to every proposition (a letter holding g needs that many steps)
    P = model.n_places
    g = sp.csr_matrix((np.ones(model.n_transitions), (model.src, model.dst)), shape=(P, P))
    dist = shortest_path(g, unweighted=True, directed=True, indices=np.unique(model.robot_places))
    best = dist.min(axis=0)
    reach = np.isfinite(best)
    diameter = int(best[reach].max()) if reach.any() else 0
    d_prop = np.full(G, np.inf)
    for q in range(G):
        cells = np.flatnonzero((tl.cell >> q) & 1)
        if len(cells):
            d_prop[q] = best[cells].min()

    def need(pos: int) -> float:
        bits = [q for q in range(G) if pos >> q & 1]
        return max((d_prop[q] for q in bits), default=0.0)

    # earliest step (lower bound) at which each automaton state can be reached
    S = pruned.n_states
    early = np.full(S, np.inf)
    for s in S0:
        early[s] = 0.0
    for _ in range(S + 1):
        changed = False
        for src, dst, p, _n in cubes:
            if math.isfinite(early[src]):
                t = max(early[src] + 0.5, need(p))
                if t < early[dst] - 1e-12:
                    early[dst] = t
                    changed = True
        if not changed:
            break
    if proof is None:
        if lasso:
            useful = [s for s in range(S) if math.isfinite(early[s])]
            if not pruned.accepting or not useful:
                proof = "the automaton has no accepting run over the letters the team can show"
            k_lower = 1
        else:
            targets = [
                max(early[s], min(need(p) for p, _ in stay[s].cubes))
                for s in range(S)
                if math.isfinite(early[s]) and stay[s].cubes
            ]
            if not targets:
                proof = (
                    "no run of the automaton over the letters the team can show ends in a "
                    "state that accepts the robots stopping"
                )
                k_lower = 1
            else:
                k_lower = max(1, math.ceil(min(targets)))
    else:
        k_lower = 1
    k_auto_max = max(8, (S + 1) * max(diameter, 1))
    return Prepared(pruned, tl, cubes, stay, S0, y0, k_lower, k_auto_max, proof)


def replace_edges(aut: Automaton, edges) -> Automaton:
    return Automaton(
        aut.propositions,
        aut.n_states,
        aut.initial,
        aut.accepting,
        tuple(edges),
        aut.kind,
        aut.source,
        aut.stutter_invariant,
        aut.cosafe,
    )
