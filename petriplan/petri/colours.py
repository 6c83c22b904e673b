"""Coloured team nets, by unfolding: one copy of the cells a token class may enter per class.

A heterogeneous team has token classes: a robot type (every robot of the type is an anonymous
token of its class), or one robot that the mission names (a class of its own).  A class may
enter only some cells (its type avoids water, a low wall blocks it).  The coloured net of the
team is the plain net unfolded: one place per class and cell the class may enter, one
transition per class and move between two such cells.  It is an ordinary Petri net, so every
planner runs on it unchanged; its size grows with the classes, never with the robots of a class
(adding robots of a type adds tokens only).

A class may also carry a *memory*: a deterministic automaton over the cells its tokens enter
(a bit a counted region: "this token has visited Y3").  Its places are then (cell, memory
state) pairs reachable from the class's starts, and "at least n distinct robots visit Y3"
becomes a count of tokens in the places whose memory has the bit.

The net's output map has a row per region for the whole team (``Y1``), per region and selector
(``Y1@ground``: the places of the classes of type ground; ``Y1@r1``: robot r1's class) and per
counted visit (``#visited:j``); :attr:`TeamModel.place_cell` maps the places back to cells.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InputError, InternalError
from petriplan.geometry.cells import CellComplex
from petriplan.petri.team import TeamModel, team_model
from petriplan.scenario.team import ZONE_PREFIX
from petriplan.spec.automata import Automaton, good_prefix_states, stay_states, step
from petriplan.spec.boolean import (
    And,
    Const,
    Count,
    Final,
    Formula,
    Visit,
    atoms,
    canonical_counts,
    format_formula,
    map_atoms,
    selectors_used,
)

__all__ = [
    "ColouredTeam",
    "Memory",
    "TokenClass",
    "colour_net",
    "coloured_team",
    "cell_letters",
    "place_runs",
    "task_region",
    "selector_net",
    "visited_region",
]


def visited_region(j: int) -> str:
    """The output row of the ``j``-th counted visit (places whose tokens have visited it)."""
    return f"#visited:{j}"


@dataclass(frozen=True, eq=False)
class Memory:
    """What a token remembers of the cells it entered: a deterministic automaton.

    Parameters
    ----------
    start : (cells,) int array
        The state of a token that starts in each cell.
    step : (states, cells) int array
        The state after entering each cell.
    bits : (states, counted) bool array
        Which counted visits every state has seen.
    """

    start: np.ndarray
    step: np.ndarray
    bits: np.ndarray

    @property
    def n_states(self) -> int:
        return int(self.step.shape[0])

    def first(self, cell: int) -> int | None:
        """The state of a token that starts in ``cell``."""
        return int(self.start[cell])

    def next(self, state: int, cell: int) -> int | None:
        """The state after entering ``cell``."""
        return int(self.step[state, cell])

    def seen(self, state: int) -> np.ndarray:
        """Which counted visits ``state`` has seen."""
        return np.asarray(self.bits[state])

    def done(self, state: int, cell: int) -> bool:
        """Whether the token's task is done if it stays in ``cell`` (no task: False)."""
        return False

    @classmethod
    def visits(cls, inside: np.ndarray) -> Memory:
        """One bit per column of ``inside`` ((cells, counted) bool: the cell lies in the j-th
        counted region): set once a token is, or has been, in it."""
        inside = np.asarray(inside, dtype=bool)
        n_cells, m = inside.shape
        if m > 12:
            raise InputError(f"{m} counted visits in one mission: at most 12 are supported")
        weights = 1 << np.arange(m, dtype=np.int64)
        cell_bits = inside.astype(np.int64) @ weights  # (cells,)
        states = np.arange(1 << m, dtype=np.int64)
        step = states[:, None] | cell_bits[None, :]
        bits = (states[:, None] & weights[None, :]) > 0
        return cls(cell_bits, step, bits)


class TaskMemory:
    """A robot's own task as the memory of its token: the states of the task's automaton it
    may be in after the letters it read (a subset construction, built as the net is unfolded).

    A plan is finite and the robot stays in its last cell afterwards, so its task is done when
    the automaton accepts its word followed by its last cell's letter forever
    (:func:`~petriplan.spec.automata.stay_states`).  A token whose set of states is empty has
    failed its task: :meth:`next` says None and the move is not in the net.

    Parameters
    ----------
    automaton : Automaton
        The task's automaton, over the robot's own observations.
    letters : (cells,) int array
        The letter (a bit mask over the automaton's propositions) of every cell.
    good_prefix : bool
        The task is done once the robot's word is a good prefix (some state of the set accepts
        every continuation, :func:`~petriplan.spec.automata.good_prefix_states`), whatever the
        robot does afterwards: for a temporal plan, whose robots may go on moving (a co-safe
        task).
    crossings : bool
        Read the robot's word exactly as the verifier does
        (:func:`~petriplan.verify.team.robot_word`): a move from cell a to cell b reads the
        crossing letter ``a & b`` (the robot on the shared edge), then b's letter, each only when
        it changes the letter; a state then also remembers the robot's cell.
    """

    def __init__(
        self,
        automaton: Automaton,
        letters: np.ndarray,
        good_prefix: bool = False,
        crossings: bool = False,
    ):
        self.automaton = automaton
        self.letters = np.asarray(letters, dtype=np.int64)
        self._ids: dict[frozenset[int], int] = {}
        self._sets: list[frozenset[int]] = []
        self._stay: dict[int, np.ndarray] = {}
        self._good = good_prefix_states(automaton) if good_prefix else None
        self._crossings = crossings
        self._cell_ids: dict[tuple[frozenset[int], int], int] = {}
        self._cells: list[int] = []

    def _at(self, states: frozenset[int], cell: int) -> int | None:
        """The state of a token in ``cell`` with the automaton in ``states`` (crossings)."""
        if not states:
            return None
        key = (states, cell)
        if key not in self._cell_ids:
            self._cell_ids[key] = len(self._sets)
            self._sets.append(states)
            self._cells.append(cell)
        return self._cell_ids[key]

    def _id(self, states: frozenset[int]) -> int | None:
        if not states:
            return None
        if states not in self._ids:
            self._ids[states] = len(self._sets)
            self._sets.append(states)
        return self._ids[states]

    def first(self, cell: int) -> int | None:
        aut = self.automaton
        states = step(aut, [aut.initial], int(self.letters[cell]))
        return self._at(states, cell) if self._crossings else self._id(states)

    def next(self, state: int, cell: int) -> int | None:
        if not self._crossings:
            return self._id(step(self.automaton, self._sets[state], int(self.letters[cell])))
        a, b = int(self.letters[self._cells[state]]), int(self.letters[cell])
        states, x = self._sets[state], a & b
        if x != a:
            states = step(self.automaton, states, x)
        if b != x:
            states = step(self.automaton, states, b)
        return self._at(states, cell)

    def seen(self, state: int) -> np.ndarray:
        return np.zeros(0, dtype=bool)

    def done(self, state: int, cell: int) -> bool:
        if self._good is not None:
            good = self._good
            return any(bool(good[q]) for q in self._sets[state])
        letter = int(self.letters[cell])
        if letter not in self._stay:
            self._stay[letter] = stay_states(self.automaton, letter)
        stay = self._stay[letter]
        return any(bool(stay[q]) for q in self._sets[state])


class BothMemory:
    """Counted visits and a task, remembered together (pairs of the two memories' states)."""

    def __init__(self, visits: Memory, task: TaskMemory):
        self.visits, self.task = visits, task
        self._ids: dict[tuple[int, int], int] = {}
        self._pairs: list[tuple[int, int]] = []

    def _id(self, v: int | None, t: int | None) -> int | None:
        if v is None or t is None:
            return None
        if (v, t) not in self._ids:
            self._ids[(v, t)] = len(self._pairs)
            self._pairs.append((v, t))
        return self._ids[(v, t)]

    def first(self, cell: int) -> int | None:
        return self._id(self.visits.first(cell), self.task.first(cell))

    def next(self, state: int, cell: int) -> int | None:
        v, t = self._pairs[state]
        return self._id(self.visits.next(v, cell), self.task.next(t, cell))

    def seen(self, state: int) -> np.ndarray:
        return self.visits.seen(self._pairs[state][0])

    def done(self, state: int, cell: int) -> bool:
        return self.task.done(self._pairs[state][1], cell)


AnyMemory = Memory | TaskMemory | BothMemory


def task_region(robot: str) -> str:
    """The output row of robot ``robot``'s task: its places where the task is done."""
    return f"#task:{robot}"


@dataclass(frozen=True, eq=False)
class TokenClass:
    """Robots that move alike and that the mission does not tell apart.

    Parameters
    ----------
    name : str
        The class: a type's name, or a robot's name for a robot of its own.
    type : str
        The robots' type.
    robots : tuple of int
        The robots (indices into the team) of the class.
    allowed : (cells,) bool array
        The cells the class may enter.
    memory : Memory, optional
        What its tokens remember of the cells they enter.
    counted : tuple of int
        The counted visits (indices into the mission's) that the memory's bits stand for.
    task : bool
        Whether the memory carries the (one) robot's own task (row ``#task:<name>``).
    """

    name: str
    type: str
    robots: tuple[int, ...]
    allowed: np.ndarray
    memory: AnyMemory | None = None
    counted: tuple[int, ...] = ()
    task: bool = False


@dataclass(frozen=True)
class _Copies:
    """The places of one class: their cells and memory states, and where its robots start."""

    cell: np.ndarray
    state: np.ndarray
    starts: dict[int, int]  # robot -> place (local index)


def _copies(base: TeamModel, cls_: TokenClass) -> _Copies:
    allowed = np.asarray(cls_.allowed, dtype=bool)
    starts_cell = {r: int(base.robot_places[r]) for r in cls_.robots}
    for r, c in starts_cell.items():
        if not allowed[c]:
            raise InternalError(f"robot {r} starts in cell {c}, which its class may not enter")
    mem = cls_.memory
    if mem is None:
        cells = np.flatnonzero(allowed)
        local = {int(c): i for i, c in enumerate(cells)}
        starts = {r: local[c] for r, c in starts_cell.items()}
        return _Copies(cells, np.zeros(len(cells), dtype=np.int64), starts)
    # (cell, state) pairs reachable from the class's starts
    out_edges: dict[int, list[int]] = {}
    for s_, d_ in zip(base.src.tolist(), base.dst.tolist(), strict=True):
        if allowed[s_] and allowed[d_]:
            out_edges.setdefault(s_, []).append(d_)
    seen: dict[tuple[int, int], int] = {}
    order: list[tuple[int, int]] = []
    first: dict[int, tuple[int, int]] = {}
    for r, c in starts_cell.items():
        q0 = mem.first(c)
        if q0 is None:
            raise InputError(
                f"the task of robot {cls_.name} fails where it starts (cell {c})", field="tasks"
            )
        first[r] = (c, q0)
    frontier = list(first.values())
    while frontier:
        node = frontier.pop()
        if node in seen:
            continue
        seen[node] = len(order)
        order.append(node)
        c, q = node
        for d in out_edges.get(c, ()):
            q2 = mem.next(q, d)
            if q2 is not None and (d, q2) not in seen:
                frontier.append((d, q2))
    arr = np.array(order, dtype=np.int64).reshape(-1, 2)
    starts = {r: seen[node] for r, node in first.items()}
    return _Copies(arr[:, 0], arr[:, 1], starts)


def _transitions(
    base: TeamModel, copies: _Copies, mem: AnyMemory | None, offset: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(src, dst, base transition)`` of one class's copy (global place numbers)."""
    index = {
        (int(c), int(q)): offset + i
        for i, (c, q) in enumerate(zip(copies.cell, copies.state, strict=True))
    }
    by_cell: dict[int, list[tuple[int, int]]] = {}
    for c, q in index:
        by_cell.setdefault(c, []).append((c, q))
    src, dst, tr = [], [], []
    for t, (a, b) in enumerate(zip(base.src.tolist(), base.dst.tolist(), strict=True)):
        for c, q in by_cell.get(a, ()):
            q2 = q if mem is None else mem.next(q, b)
            target = None if q2 is None else index.get((b, q2))
            if target is not None:
                src.append(index[(c, q)])
                dst.append(target)
                tr.append(t)
    as_int = np.asarray
    return (
        as_int(src, dtype=np.int64),
        as_int(dst, dtype=np.int64),
        as_int(tr, dtype=np.int64),
    )


def _output_rows(
    base: TeamModel,
    classes: Sequence[TokenClass],
    place_cell: np.ndarray,
    place_class: np.ndarray,
    place_state: np.ndarray,
    selectors: Mapping[str, Sequence[int]],
    n_counted: int,
) -> tuple[sp.csr_matrix, tuple[str, ...]]:
    """The output map: the regions for the team, per selector, and the counted visits."""
    labels = base.V.T.tocsr()[place_cell].toarray().astype(bool)  # (P, G) base regions
    names = list(base.region_names)
    blocks = [labels]
    for sel, members in selectors.items():
        mask = np.isin(place_class, np.asarray(list(members), dtype=np.int64))
        blocks.append(labels & mask[:, None])
        names += [f"{g}@{sel}" for g in base.region_names]
    visited = np.zeros((len(place_cell), n_counted), dtype=bool)
    tasks, task_names = [], []
    for k, cls_ in enumerate(classes):
        mem = cls_.memory
        if mem is None:
            continue
        here = np.flatnonzero(place_class == k)
        if cls_.counted:
            bits = np.array([mem.seen(int(q)) for q in place_state[here]], dtype=bool)
            for local, j in enumerate(cls_.counted):
                visited[here, j] = bits[:, local]
        if cls_.task:
            done = np.zeros(len(place_cell), dtype=bool)
            done[here] = [
                mem.done(int(q), int(c))
                for q, c in zip(place_state[here], place_cell[here], strict=True)
            ]
            tasks.append(done[:, None])
            task_names.append(task_region(cls_.name))
    blocks += [visited, *tasks]
    names += [visited_region(j) for j in range(n_counted)] + task_names
    full = np.concatenate(blocks, axis=1)
    g, p = np.nonzero(full.T)
    V = sp.csr_matrix((np.ones(len(g)), (g, p)), shape=(full.shape[1], len(place_cell)))
    return V, tuple(names)


def colour_net(
    base: TeamModel,
    classes: Sequence[TokenClass],
    selectors: Mapping[str, Sequence[int]] | None = None,
    n_counted: int = 0,
) -> TeamModel:
    """The coloured net of a team: ``base`` (the plain net of the decomposition) unfolded.

    Parameters
    ----------
    base : TeamModel
        The plain net (places are cells) with every robot's start.
    classes : sequence of TokenClass
        The token classes; every robot in exactly one.
    selectors : mapping, optional
        Selector name (a type or a robot) -> the classes it covers: the output map gets a row
        ``Y@name`` for every region ``Y``.
    n_counted : int
        The counted visits of the mission (rows ``#visited:j``, see :func:`visited_region`).

    Returns
    -------
    TeamModel
        A net whose places are (class, cell[, memory]) copies, with ``place_cell``,
        ``place_class``, ``class_names`` and ``n_cells`` set and the robots' tokens in their
        classes' copies of their start cells.

    Raises
    ------
    InternalError
        When a robot is in no class or in two, or starts in a cell its class may not enter.
    """
    N = base.n_robots
    owner = np.full(N, -1, dtype=np.int64)
    for k, cls_ in enumerate(classes):
        for r in cls_.robots:
            if owner[r] >= 0:
                raise InternalError(f"robot {r} is in two token classes")
            owner[r] = k
    if (owner < 0).any():
        raise InternalError(f"robot {int(np.flatnonzero(owner < 0)[0])} is in no token class")
    cells, states, kinds, srcs, dsts, trs = [], [], [], [], [], []
    robot_places = np.empty(N, dtype=np.int64)
    offset = 0
    for k, cls_ in enumerate(classes):
        copies = _copies(base, cls_)
        src, dst, tr = _transitions(base, copies, cls_.memory, offset)
        for r, local in copies.starts.items():
            robot_places[r] = offset + local
        cells.append(copies.cell)
        states.append(copies.state)
        kinds.append(np.full(len(copies.cell), k, dtype=np.int64))
        srcs.append(src)
        dsts.append(dst)
        trs.append(tr)
        offset += len(copies.cell)
    place_cell = np.concatenate(cells)
    place_class = np.concatenate(kinds)
    tr_all = np.concatenate(trs)
    V, names = _output_rows(
        base, classes, place_cell, place_class, np.concatenate(states), selectors or {}, n_counted
    )
    m0 = np.bincount(robot_places, minlength=offset).astype(np.int64)
    arrays = (np.concatenate(srcs), np.concatenate(dsts), base.edge[tr_all], base.w[tr_all])
    for arr in (*arrays, m0, robot_places, place_cell, place_class):
        arr.setflags(write=False)
    return TeamModel(
        offset,
        arrays[0],
        arrays[1],
        arrays[2],
        arrays[3],
        m0,
        robot_places,
        V,
        names,
        place_cell=place_cell,
        place_class=place_class,
        class_names=tuple(c.name for c in classes),
        n_cells=base.n_places,
    )


# --------------------------------------------------------------------------------------------
# A team and its mission on the coloured net


@dataclass(frozen=True, eq=False)
class ColouredTeam:
    """A team's net for a mission, and the mission as the planners read it on that net.

    Attributes
    ----------
    model : TeamModel
        The plain net when the team is one type and the mission names no robot, type or
        count; else the coloured net (:func:`colour_net`).
    formula : Formula
        The mission on the model's regions: ``Y1@ground`` atoms read the selector's row,
        counts are ``>=`` counts of final places (a counted visit reads ``#visited:j``).
    """

    model: TeamModel
    formula: Formula


def _is_plain(formula: Formula, types: Sequence[str], decomposition: CellComplex) -> bool:
    zones = [n for n in decomposition.region_names if n.startswith(ZONE_PREFIX)]
    if zones or len(set(types)) > 1:
        return False
    return not selectors_used(formula) and not any(isinstance(a, Count) for a in atoms(formula))


def _zone_columns(region_names: Sequence[str], type_name: str) -> list[int]:
    """The hidden regions of the cells a type may not enter (``~zone:<type>``, in 3D one per
    prism: ``~zone:<type>:<k>``)."""
    mine = ZONE_PREFIX + type_name
    return [g for g, n in enumerate(region_names) if n == mine or n.startswith(mine + ":")]


def _counted_visits(formula: Formula) -> list[Visit]:
    """The visits the mission counts, each once, in a fixed order."""
    found = {a.atom for a in atoms(formula) if isinstance(a, Count) and isinstance(a.atom, Visit)}
    return sorted(found, key=lambda v: (v.region, v.who or ""))


def cell_letters(decomposition: CellComplex, automaton: Automaton) -> np.ndarray:
    """(cells,) the letter of every cell over ``automaton``'s propositions (the regions the
    cell lies in, as a bit mask)."""
    d = decomposition
    region = {n: g for g, n in enumerate(d.region_names)}
    letters = np.zeros(d.n_cells, dtype=np.int64)
    for bit, prop in enumerate(automaton.propositions):
        if prop not in region:
            raise InputError(f"a task names the unknown region {prop!r}", field="tasks")
        letters |= d.labels[:, region[prop]].astype(np.int64) << bit
    return letters


def _classes(
    decomposition: CellComplex,
    names: Sequence[str],
    types: Sequence[str],
    named: set[str],
    counted: Sequence[Visit],
    tasks: Mapping[str, Automaton] | None = None,
    good_prefix: bool = False,
) -> list[TokenClass]:
    """One class a type (its robots the mission does not name) and one a named robot (or a
    robot with a task of its own; ``good_prefix``: see :class:`TaskMemory`, whose memory then
    also reads the crossings)."""
    d = decomposition
    tasks = tasks or {}
    region = {n: g for g, n in enumerate(d.region_names)}
    groups: dict[tuple[str, str], list[int]] = {}
    for r, (name, t) in enumerate(zip(names, types, strict=True)):
        own = name in named or name in tasks
        groups.setdefault((name, t) if own else (t, t), []).append(r)
    out = []
    for (cname, t), robots in groups.items():
        allowed = np.asarray(~d.labels[:, _zone_columns(d.region_names, t)].any(axis=1))
        mine = [j for j, v in enumerate(counted) if v.who is None or v.who == t or v.who == cname]
        visits = None
        if mine:
            visits = Memory.visits(d.labels[:, [region[counted[j].region] for j in mine]])
        memory: AnyMemory | None = visits
        task = tasks.get(cname) if len(robots) == 1 and names[robots[0]] == cname else None
        if task is not None:
            # the memory reads the crossings as the verifiers read a robot's word
            own_task = TaskMemory(task, cell_letters(d, task), good_prefix, crossings=True)
            memory = own_task if visits is None else BothMemory(visits, own_task)
        cls_ = TokenClass(cname, t, tuple(robots), allowed, memory, tuple(mine), task is not None)
        out.append(cls_)
    return out


def _on_net(f: Formula, counted: Sequence[Visit]) -> Formula:
    """The mission on the coloured net's rows (see :class:`ColouredTeam`)."""

    def key(region: str, who: str | None) -> str:
        return region if who is None else f"{region}@{who}"

    def atom(a: Formula) -> Formula:
        if isinstance(a, Count):
            inner = a.atom
            if isinstance(inner, Visit):
                return Count(Final(visited_region(list(counted).index(inner))), a.op, a.n)
            if isinstance(inner, Final):
                return Count(Final(key(inner.region, inner.who)), a.op, a.n)
            raise InternalError(f"a count of {inner!r}")
        if isinstance(a, Visit):
            return Visit(key(a.region, a.who))
        if isinstance(a, Final):
            return Final(key(a.region, a.who))
        return a

    return map_atoms(f, atom)


def coloured_team(
    decomposition: CellComplex,
    robots: np.ndarray,
    formula: Formula,
    *,
    names: Sequence[str],
    types: Sequence[str],
    source: str | None = None,
    per_robot: bool = False,
    tasks: Mapping[str, Automaton] | None = None,
) -> ColouredTeam:
    """The team's net for ``formula``: the plain net when nothing tells robots apart, else the
    coloured net, with the formula rewritten onto its rows.

    Parameters
    ----------
    decomposition : CellComplex
        The cells; hidden regions ``~zone:<type>`` mark the cells a type may not enter.
    robots : (N, d) float array
        The starts.
    formula : Formula
        The mission (selectors and counts allowed).
    names, types : sequence of str
        Every robot's name and type.
    source : str, optional
        The scenario file, for messages.
    per_robot : bool
        One class a robot (every robot labelled, as a product of robots' transition systems
        would have it): the net grows with the team.  For comparison (``bench/hetero.py``).
    tasks : mapping, optional
        Robot name -> the automaton of its own task, over its own observations (a plan is
        finite: the task must be accepted with the robot staying in its last cell).  Each such
        robot is a class of its own whose places remember the task's states; the mission gets
        ``final(#task:<name>)`` for each.

    Raises
    ------
    InputError
        When a count asks for more robots than the selector covers.
    """
    base = team_model(decomposition, robots, source=source)
    _check_counts(formula, names, types)
    formula = canonical_counts(formula)
    tasks = dict(tasks or {})
    unknown = sorted(set(tasks) - set(names))
    if unknown:
        raise InputError(
            f"a task for {unknown[0]!r}, which is no robot (robots: {', '.join(names)})",
            field="tasks",
        )
    if _is_plain(formula, types, decomposition) and not per_robot and not tasks:
        return ColouredTeam(base, formula)
    counted = _counted_visits(formula)
    selectors = set(selectors_used(formula)) | (set(names) if per_robot else set())
    model = selector_net(base, decomposition, selectors, names, types, counted, tasks)
    on_net = _on_net(formula, counted)
    if tasks:
        done = tuple(Final(task_region(n)) for n in names if n in tasks)
        on_net = (
            And((on_net, *done))
            if not (isinstance(on_net, Const) and on_net.value)
            else (And(done) if len(done) > 1 else done[0])
        )
    return ColouredTeam(model, on_net)


def selector_net(
    base: TeamModel,
    decomposition: CellComplex,
    selectors: Collection[str],
    names: Sequence[str],
    types: Sequence[str],
    counted: Sequence[Visit] = (),
    tasks: Mapping[str, Automaton] | None = None,
    good_prefix: bool = False,
) -> TeamModel:
    """The coloured net of a team for missions that name ``selectors`` (robot or type names):
    one class a type, one a named robot; rows ``Y@sel`` for every region and selector, and
    ``#visited:j`` for the ``counted`` visits.  For missions of any kind (temporal ones read
    ``Y@sel`` as an atomic proposition).

    Parameters
    ----------
    base : TeamModel
        The plain net of ``decomposition`` with the team's starts.
    decomposition : CellComplex
        The cells, with the hidden regions ``~zone:<type>``.
    selectors : collection of str
        The robot and type names the mission uses.
    names, types : sequence of str
        Every robot's name and type.
    counted : sequence of Visit
        The visits the mission counts (distinct robots), if any.
    tasks : mapping, optional
        Robot name -> its own task's automaton (see :func:`coloured_team`).
    good_prefix : bool
        A task's row ``#task:<name>`` holds once the robot has read a good prefix of it
        (temporal missions), not where it is done if the robot stays (Boolean missions), and
        the task reads the crossing letters too; see :class:`TaskMemory`.
    """
    named = set(selectors) & set(names)
    classes = _classes(decomposition, names, types, named, counted, tasks, good_prefix)
    rows = {
        sel: [k for k, c in enumerate(classes) if c.name == sel or c.type == sel]
        for sel in sorted(selectors)
    }
    return colour_net(base, classes, rows, len(counted))


def _check_counts(formula: Formula, names: Sequence[str], types: Sequence[str]) -> None:
    """A count beyond the whole team is a mistake in the mission (one beyond the robots its
    selector covers is a mission no plan meets: the planner says so)."""
    for a in atoms(formula):
        if isinstance(a, Count) and a.n > len(names):
            raise InputError(
                f"'{format_formula(a)}' counts up to {a.n} robots, but the team has {len(names)}",
                field="spec",
            )


def place_runs(model: TeamModel, cell_runs: np.ndarray) -> np.ndarray:
    """The runs over ``model``'s places that follow ``cell_runs`` (N, k+1) cell by cell (every
    robot from its start place, each change of cell by the transition of its class into that
    cell; the memory is deterministic, so the place is unique).  The plain net's runs are the
    cell runs.

    Raises
    ------
    InternalError
        When a run changes to a cell its class cannot enter from where it is.
    """
    cell_runs = np.asarray(cell_runs, dtype=np.int64)
    if not model.coloured:
        return cell_runs
    into = {
        (int(p), int(c)): int(q)
        for p, q, c in zip(model.src, model.dst, model.cell_of(model.dst), strict=True)
    }
    runs = np.empty_like(cell_runs)
    runs[:, 0] = model.robot_places
    for r in range(cell_runs.shape[0]):
        for i in range(1, cell_runs.shape[1]):
            here, cell = int(runs[r, i - 1]), int(cell_runs[r, i])
            if cell == cell_runs[r, i - 1]:
                runs[r, i] = here
                continue
            nxt = into.get((here, cell))
            if nxt is None:
                raise InternalError(f"robot {r} cannot move from place {here} into cell {cell}")
            runs[r, i] = nxt
    return runs
