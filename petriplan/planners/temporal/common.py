"""What both LTL planners share: the team's word of a discrete plan, and the plan type.

**The team's word of a plan.**  A cell's *letter* is the set of the automaton's propositions
(regions) that contain it; a team's letter at a marking is the union of its robots' letters.  In
one step every robot stays or moves to an adjacent cell, and **at most one robot changes its
letter** (enters or leaves a region the mission names).  The continuous motion of the step
(:mod:`petriplan.pipeline.temporal`: every robot goes from the centroid of its cell through the
midpoint of the shared edge to the centroid of the next cell) then shows exactly two letters:
the *crossing letter*, while the robot that changes is on the shared edge (it observes only the
regions containing both cells), then the new marking's letter.  The word is the sequence of
these letters with every repetition removed (a letter counts once while it lasts), starting
with the letter of the initial marking and, for a plan that stops, ending with its last letter
repeated forever; a plan with a suffix cycle gives the lasso ``prefix . cycle^omega``.  This is
exactly the word the verifier reads off the continuous trajectories, so a plan accepted here is
accepted there.

Restricting steps to one letter change loses nothing: continuous robots cross region boundaries
at distinct instants, and any plan can be serialised so (it only takes more steps).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal, get_args

import numpy as np

from petriplan.errors import InputError, InternalError
from petriplan.petri.runs import firings_of_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.result import Plan
from petriplan.planners.temporal.stats import Cycle
from petriplan.spec.automata import Automaton, accepts_lasso, count_proposition

__all__ = [
    "Suffix",
    "SUFFIXES",
    "suffix_lasso",
    "LtlPlan",
    "TeamLetters",
    "team_letters",
    "plan_word",
    "check_plan",
    "close_cycle",
    "cycle_fields",
    "Quotient",
    "quotient",
    "realise_quotient",
]


#: how a temporal plan may end: "auto" (the robots stop if they can, else, for a formula that is
#: not co-safe, a suffix cycle), "never" (they stop), "always" (a suffix cycle)
Suffix = Literal["auto", "never", "always"]
SUFFIXES: tuple[Suffix, ...] = get_args(Suffix)


def suffix_lasso(suffix: Suffix) -> bool | None:
    """The product planner's ``lasso`` for a ``suffix`` mode: None (its own choice, from the
    automaton), False or True."""
    return {"auto": None, "never": False, "always": True}[suffix]


@dataclass(frozen=True, eq=False)
class LtlPlan(Plan):
    """A :class:`Plan` whose word may end in a suffix cycle.

    ``runs`` (N, k+1) is the prefix.

    Attributes
    ----------
    cycle_runs : (N, c+1) int array or None
        For a lasso, the suffix cycle, repeated forever: it starts and ends where the prefix
        ends (``cycle_runs[:, 0] == cycle_runs[:, -1] == runs[:, -1]``).
    cycle_markings, cycle_firings : array or None
        The cycle's markings and firings.
    propositions : tuple of str
        The automaton's propositions (regions), the bits of the letters.
    word : tuple of int
        The plan's word, letters as bit masks over ``propositions``.
    cycle_word : tuple of int
        The letters of one period of the cycle (empty for a plan that stops).
    """

    cycle_runs: np.ndarray | None = None
    cycle_markings: np.ndarray | None = None
    cycle_firings: np.ndarray | None = None
    propositions: tuple[str, ...] = ()
    word: tuple[int, ...] = ()
    cycle_word: tuple[int, ...] = ()

    @property
    def is_lasso(self) -> bool:
        """Whether the plan ends in a suffix cycle."""
        return self.cycle_runs is not None


@dataclass(frozen=True, eq=False)
class TeamLetters:
    """Letters of the cells of a team model for an automaton's propositions.

    Attributes
    ----------
    propositions : tuple of str
        The automaton's propositions: bit g of a letter is ``propositions[g]``.
    cell : (P,) int64 array
        The letter of each cell (the regions containing it).
    changes : (T,) bool array
        Whether firing the transition changes its robot's letter.
    counts : tuple of (int, int)
        The count propositions ``count(Y)>=n`` (:func:`~petriplan.spec.automata.count_name`):
        ``(bit, n)``.  A cell's bit is set when it lies in Y; the team's bit when at least
        ``n`` robots are in such cells (the other bits: when some robot is).
    """

    propositions: tuple[str, ...]
    cell: np.ndarray
    changes: np.ndarray
    counts: tuple[tuple[int, int], ...] = ()

    def team(self, letters: np.ndarray) -> Any:
        """The team's letter(s) of the robots' ``letters`` (the last axis: the robots)."""
        letters = np.asarray(letters, dtype=np.int64)
        out = np.bitwise_or.reduce(letters, axis=-1, initial=0)
        for bit, n in self.counts:
            mask = np.int64(1) << bit
            many = ((letters & mask) != 0).sum(axis=-1) >= n
            out = np.where(many, out | mask, out & ~mask)
        return out

    def marking(self, m: np.ndarray) -> int:
        """The team's letter at marking ``m``: the union of its occupied cells' letters (and
        the counts of its tokens)."""
        m = np.asarray(m)
        occupied = np.flatnonzero(m > 0)
        return int(self.team(np.repeat(self.cell[occupied], m[occupied].astype(np.int64))))

    def of_cells(self, cells: np.ndarray) -> int:
        """The team's letter with robots in ``cells``."""
        return int(self.team(self.cell[np.asarray(cells, dtype=np.int64)]))


def team_letters(model: TeamModel, aut: Automaton) -> TeamLetters:
    """Cell letters of ``model`` for ``aut``; raises :class:`InputError` when the automaton
    names a region the model does not have.  A count ``count(Y)>=n`` reads row ``Y``."""
    names = model.region_names
    counted = {g: count_proposition(p) for g, p in enumerate(aut.propositions)}
    rows = [p if (c := counted[g]) is None else c[0] for g, p in enumerate(aut.propositions)]
    missing = [p for p, row in zip(aut.propositions, rows, strict=True) if row not in names]
    if missing:
        raise InputError(
            f"the mission names region(s) {', '.join(missing)} that the scenario does not have "
            f"(its regions: {', '.join(names) or 'none'})"
        )
    if len(aut.propositions) > 62:
        raise InputError("a temporal mission may name at most 62 regions")
    V = model.V.tocsr()
    cell = np.zeros(model.n_places, dtype=np.int64)
    for g, p in enumerate(rows):
        row = V.getrow(names.index(p))
        cell[row.indices[row.data > 0]] |= np.int64(1) << g
    changes = cell[model.src] != cell[model.dst]
    for arr in (cell, changes):
        arr.setflags(write=False)
    counts = tuple((g, c[1]) for g, c in counted.items() if c is not None)
    return TeamLetters(tuple(aut.propositions), cell, changes, counts)


def _step_letters(tl: TeamLetters, before: np.ndarray, after: np.ndarray) -> tuple[int, int, int]:
    """(crossing letter, arrival letter, number of robots that change letter) of one step."""
    lb, la = tl.cell[before], tl.cell[after]
    changed = lb != la
    cross = np.where(changed, lb & la, lb)
    return int(tl.team(cross)), int(tl.team(la)), int(changed.sum())


def _extend(word: list[int], letters: tuple[int, ...]) -> None:
    for x in letters:
        if not word or word[-1] != x:
            word.append(x)


def plan_word(
    tl: TeamLetters, runs: np.ndarray, cycle_runs: np.ndarray | None = None
) -> tuple[list[int], list[int]]:
    """``(prefix, cycle)``: the reduced word of a plan (see the module docstring).  ``cycle`` is
    empty for a plan that stops (its last letter repeats).  Raises :class:`InternalError` when
    a step changes the letters of more than one robot."""
    runs = np.asarray(runs)
    word: list[int] = [tl.of_cells(runs[:, 0])]
    for i in range(1, runs.shape[1]):
        x, y, n = _step_letters(tl, runs[:, i - 1], runs[:, i])
        if n > 1:
            raise InternalError(f"step {i} changes the letters of {n} robots at once")
        _extend(word, (x, y))
    cycle: list[int] = []
    if cycle_runs is not None:
        cyc = [word[-1]]
        for i in range(1, cycle_runs.shape[1]):
            x, y, n = _step_letters(tl, cycle_runs[:, i - 1], cycle_runs[:, i])
            if n > 1:
                raise InternalError(f"cycle step {i} changes the letters of {n} robots at once")
            _extend(cyc, (x, y))
        cycle = cyc[1:]
    return word, cycle


def check_plan(aut: Automaton, tl: TeamLetters, runs, cycle_runs=None) -> tuple[list, list]:
    """The plan's word, after checking that the automaton accepts it (a planner's self-check:
    a failure is a bug, :class:`InternalError`)."""
    word, cycle = plan_word(tl, runs, cycle_runs)
    if not accepts_lasso(aut, word, cycle):
        raise InternalError("the planner's plan does not satisfy the mission on its own word")
    return word, cycle


def cycle_fields(model: TeamModel, cycle_runs: np.ndarray) -> tuple[dict[str, Any], Cycle]:
    """The :class:`LtlPlan` fields of a suffix cycle (``cycle_runs``, ``cycle_markings``,
    ``cycle_firings``) and its statistics (steps and distance of one period)."""
    from petriplan.petri.runs import markings_of_runs

    cf = firings_of_runs(model, cycle_runs)
    cycle = Cycle(steps=int(cycle_runs.shape[1] - 1), distance=float(model.w @ cf.sum(axis=0)))
    fields = dict(
        cycle_runs=cycle_runs,
        cycle_markings=markings_of_runs(cycle_runs, model.n_places),
        cycle_firings=cf,
    )
    return fields, cycle


def close_cycle(model: TeamModel, start: np.ndarray, cycle_firings: np.ndarray) -> np.ndarray:
    """Robot runs of a cycle given by its firings from the robots' cells ``start``: the firings
    return the marking, but identical robots may come back permuted; the cycle is repeated
    until every robot is back in its own cell (at most the order of the permutation)."""
    from petriplan.petri.runs import markings_of_runs, token_runs

    start = np.asarray(start, dtype=np.int64)
    parts: list[np.ndarray] = []
    here = start
    for _ in range(max(1, len(start)) * 8 + 1):
        sub = model.with_robots(here)
        m = np.empty((cycle_firings.shape[0] + 1, model.n_places), dtype=np.int64)
        m[0] = sub.m0
        for i in range(cycle_firings.shape[0]):
            m[i + 1] = m[i] + (model.C @ cycle_firings[i]).astype(np.int64)
        runs = token_runs(sub, m, cycle_firings)
        parts.append(runs if not parts else runs[:, 1:])
        here = runs[:, -1]
        if np.array_equal(here, start):
            out = np.concatenate(parts, axis=1)
            markings_of_runs(out, model.n_places)
            return out
    raise InternalError("the cycle does not bring the robots back")  # pragma: no cover


@dataclass(frozen=True, eq=False)
class Quotient:
    """The team net with every connected set of cells of one letter merged into one place
    (RMTool's "reduced system").  Moves inside a merged place keep the robot's letter, so
    every plan of the full net maps to a plan of the quotient with the same word, and every
    quotient plan is realised in the full net by walking inside the merged places: the two
    have the same feasible missions (with soft collisions)."""

    model: TeamModel
    #: (P,) the quotient place of every cell
    component: np.ndarray


def quotient(model: TeamModel, tl: TeamLetters) -> Quotient:
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    from petriplan.petri.team import net_from_graph

    P = model.n_places
    keep = ~tl.changes
    g = sp.csr_matrix((np.ones(int(keep.sum())), (model.src[keep], model.dst[keep])), shape=(P, P))
    n, comp = connected_components(g, directed=False)
    pairs: set[tuple[int, int]] = set()
    for t in np.flatnonzero(tl.changes):
        a, b = int(comp[model.src[t]]), int(comp[model.dst[t]])
        pairs.add((min(a, b), max(a, b)))
    keys = sorted(pairs)
    edges = np.array(keys, dtype=np.int64).reshape(-1, 2)
    costs = np.ones((len(keys), 2))
    labels = np.zeros((n, len(tl.propositions)), dtype=bool)
    for c in range(n):
        letter = int(tl.cell[np.flatnonzero(comp == c)[0]])
        for q in range(len(tl.propositions)):
            labels[c, q] = bool(letter >> q & 1)
    qm = net_from_graph(n, edges, costs, labels, tuple(tl.propositions), comp[model.robot_places])
    return Quotient(qm, comp.astype(np.int64))


def realise_quotient(
    model: TeamModel, q: Quotient, runs: np.ndarray, cycle_runs: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray | None]:
    """Full-net runs of a quotient plan: for every quotient move (one robot a step), the robot
    walks inside its merged place to the cheapest crossing and crosses; the others wait.  A
    cycle ends with the robots walking back (inside their places) to where it began."""
    import scipy.sparse as sp
    from scipy.sparse.csgraph import dijkstra

    comp = q.component
    P = model.n_places
    inside = comp[model.src] == comp[model.dst]
    G = sp.csr_matrix((model.w[inside], (model.src[inside], model.dst[inside])), shape=(P, P))

    def walk(a: int, targets: np.ndarray, extra: np.ndarray) -> tuple[list[int], int]:
        """Cheapest walk inside a's place from a to one of ``targets`` (+ its extra cost), and
        the index of the target reached."""
        d, pred = dijkstra(G, directed=True, indices=a, return_predecessors=True)
        j = int(np.argmin(d[targets] + extra))
        t = int(targets[j])
        path = [t]
        while path[-1] != a:
            path.append(int(pred[path[-1]]))
        return path[::-1], j

    def run(qr: np.ndarray, here: np.ndarray) -> list[np.ndarray]:
        cols = [here.copy()]
        for i in range(1, qr.shape[1]):
            moved = np.flatnonzero(qr[:, i] != qr[:, i - 1])
            if len(moved) > 1:
                raise InternalError("a quotient step moves more than one robot")
            for r in moved:
                A, B = int(qr[r, i - 1]), int(qr[r, i])
                ts = np.flatnonzero((comp[model.src] == A) & (comp[model.dst] == B))
                path, j = walk(int(cols[-1][r]), model.src[ts], model.w[ts])
                for c in [*path[1:], int(model.dst[ts[j]])]:
                    nxt = cols[-1].copy()
                    nxt[r] = c
                    cols.append(nxt)
        return cols

    start = np.asarray(model.robot_places, dtype=np.int64)
    pre = run(runs, start)
    if len(pre) < 2:
        pre.append(pre[0].copy())
    prefix = np.stack(pre, axis=1)
    if cycle_runs is None:
        return prefix, None
    cyc = run(cycle_runs, prefix[:, -1])
    for r in range(model.n_robots):  # back to the cycle's first cells, inside the places
        here, goal = int(cyc[-1][r]), int(prefix[r, -1])
        if here != goal:
            path, _ = walk(here, np.array([goal]), np.zeros(1))
            for c in path[1:]:
                nxt = cyc[-1].copy()
                nxt[r] = c
                cyc.append(nxt)
    return prefix, np.stack(cyc, axis=1)
