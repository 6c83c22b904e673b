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

from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InputError, InternalError
from petriplan.geometry.cells import CellComplex
from petriplan.petri.team import TeamModel, team_model
from petriplan.scenario.team import ZONE_PREFIX
from petriplan.spec.boolean import (
    And,
    Const,
    Count,
    Final,
    Formula,
    Iff,
    Implies,
    Not,
    Or,
    Visit,
    atoms,
    canonical_counts,
    format_formula,
    selectors_used,
)

__all__ = [
    "ColouredTeam",
    "Memory",
    "TokenClass",
    "colour_net",
    "coloured_team",
    "place_runs",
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
    """

    name: str
    type: str
    robots: tuple[int, ...]
    allowed: np.ndarray
    memory: Memory | None = None
    counted: tuple[int, ...] = ()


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
    frontier = [(c, int(mem.start[c])) for c in starts_cell.values()]
    while frontier:
        node = frontier.pop()
        if node in seen:
            continue
        seen[node] = len(order)
        order.append(node)
        c, q = node
        for d in out_edges.get(c, ()):
            nxt = (d, int(mem.step[q, d]))
            if nxt not in seen:
                frontier.append(nxt)
    arr = np.array(order, dtype=np.int64).reshape(-1, 2)
    starts = {r: seen[(c, int(mem.start[c]))] for r, c in starts_cell.items()}
    return _Copies(arr[:, 0], arr[:, 1], starts)


def _transitions(
    base: TeamModel, copies: _Copies, mem: Memory | None, offset: int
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
            q2 = q if mem is None else int(mem.step[q, b])
            target = index.get((b, q2))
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
    for k, cls_ in enumerate(classes):
        if cls_.memory is None:
            continue
        here = place_class == k
        bits = cls_.memory.bits[place_state[here]]  # (places of k, local counted)
        for local, j in enumerate(cls_.counted):
            visited[here, j] = bits[:, local]
    blocks.append(visited)
    names += [visited_region(j) for j in range(n_counted)]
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


def _classes(
    decomposition: CellComplex,
    names: Sequence[str],
    types: Sequence[str],
    named: set[str],
    counted: Sequence[Visit],
) -> list[TokenClass]:
    """One class a type (its robots the mission does not name) and one a named robot."""
    d = decomposition
    region = {n: g for g, n in enumerate(d.region_names)}
    groups: dict[tuple[str, str], list[int]] = {}
    for r, (name, t) in enumerate(zip(names, types, strict=True)):
        groups.setdefault((name, t) if name in named else (t, t), []).append(r)
    out = []
    for (cname, t), robots in groups.items():
        allowed = np.asarray(~d.labels[:, _zone_columns(d.region_names, t)].any(axis=1))
        mine = [j for j, v in enumerate(counted) if v.who is None or v.who == t or v.who == cname]
        memory = None
        if mine:
            inside = d.labels[:, [region[counted[j].region] for j in mine]]
            memory = Memory.visits(inside)
        out.append(TokenClass(cname, t, tuple(robots), allowed, memory, tuple(mine)))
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

    return _map_atoms(f, atom)


def _map_atoms(f: Formula, fn: Callable[[Formula], Formula]) -> Formula:
    """``f`` with every atom (a visit, an end, a count) replaced by ``fn(atom)``."""
    if isinstance(f, Not):
        return Not(_map_atoms(f.arg, fn))
    if isinstance(f, And | Or):
        return type(f)(tuple(_map_atoms(a, fn) for a in f.args))
    if isinstance(f, Implies | Iff):
        return type(f)(_map_atoms(f.left, fn), _map_atoms(f.right, fn))
    if isinstance(f, Const):
        return f
    return fn(f)


def coloured_team(
    decomposition: CellComplex,
    robots: np.ndarray,
    formula: Formula,
    *,
    names: Sequence[str],
    types: Sequence[str],
    source: str | None = None,
    per_robot: bool = False,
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

    Raises
    ------
    InputError
        When a count asks for more robots than the selector covers.
    """
    base = team_model(decomposition, robots, source=source)
    _check_counts(formula, names, types)
    formula = canonical_counts(formula)
    if _is_plain(formula, types, decomposition) and not per_robot:
        return ColouredTeam(base, formula)
    counted = _counted_visits(formula)
    selectors = set(selectors_used(formula)) | (set(names) if per_robot else set())
    model = selector_net(base, decomposition, selectors, names, types, counted)
    return ColouredTeam(model, _on_net(formula, counted))


def selector_net(
    base: TeamModel,
    decomposition: CellComplex,
    selectors: Collection[str],
    names: Sequence[str],
    types: Sequence[str],
    counted: Sequence[Visit] = (),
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
    """
    named = set(selectors) & set(names)
    classes = _classes(decomposition, names, types, named, counted)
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
