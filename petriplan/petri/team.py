"""The team model Q = <N, m0, Pi, h>: a Petri net with outputs (Algorithm 1 of the seed).

One place per cell, one transition per ordered pair of adjacent cells, one token per robot.  The
net depends only on the decomposition: adding a robot adds a token to ``m0``, nothing else.

``Pre``/``Post`` are |P| x |T| sparse 0/1 matrices, ``C = Post - Pre``; the observation matrix
``V`` is |Pi| x |P| with ``V[g, p] = 1`` when cell ``p`` lies in region ``g``; ``w[t]`` is the
distance a robot travels when ``t`` fires: centroid -> shared-edge midpoint -> centroid.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.sparse as sp

from petriplan.errors import ScenarioError
from petriplan.geometry.cells import CellComplex

__all__ = ["TeamModel", "team_model", "net_from_graph"]


@dataclass(frozen=True, eq=False)
class TeamModel:
    """The team's Petri net with outputs: places are cells, transitions moves, tokens robots.

    Parameters
    ----------
    n_places : int
        Places (cells), ``P``.
    src, dst : (T,) int arrays
        Input and output place of each transition.
    edge : (T,) int array
        The decomposition edge each transition crosses (-1 when not geometric).
    w : (T,) float array
        Cost of each transition.
    m0 : (P,) int array
        Initial marking (robots per place).
    robot_places : (N,) int array
        Start place of each robot, in robot order.
    V : scipy.sparse matrix, shape (regions, P)
        The output map: ``V[g, p]`` when place ``p`` lies in region ``g``.
    region_names : tuple of str
        The regions, in the rows' order.
    place_cell : (P,) int array, optional
        The cell of every place, when the net is a coloured (unfolded) one
        (:mod:`petriplan.petri.colours`): one copy of the cells a token class may enter per
        class.  None for the plain net, whose places are the cells.
    place_class : (P,) int array, optional
        The token class of every place (coloured nets).
    class_names : tuple of str
        The token classes (coloured nets; empty for the plain net).
    n_cells : int, optional
        The cells of the decomposition (coloured nets).
    """

    n_places: int
    src: np.ndarray  # (T,) input place of each transition
    dst: np.ndarray  # (T,) output place
    edge: np.ndarray  # (T,) index of the decomposition edge crossed (-1 when not geometric)
    w: np.ndarray  # (T,) cost
    m0: np.ndarray  # (P,) initial marking
    robot_places: np.ndarray  # (N,) start place of each robot, in robot order
    V: sp.csr_matrix  # (|Pi|, P)
    region_names: tuple[str, ...]
    place_cell: np.ndarray | None = None
    place_class: np.ndarray | None = None
    class_names: tuple[str, ...] = ()
    n_cells: int | None = None

    @property
    def coloured(self) -> bool:
        """Whether the places are copies of cells (a coloured net) rather than the cells."""
        return self.place_cell is not None

    @property
    def cells(self) -> int:
        """The cells the places stand for (``n_places`` for the plain net)."""
        return self.n_places if self.n_cells is None else self.n_cells

    def cell_of(self, places: np.ndarray) -> np.ndarray:
        """The cell of every place in ``places`` (any shape)."""
        places = np.asarray(places)
        return places if self.place_cell is None else self.place_cell[places]

    @cached_property
    def cell_map(self) -> sp.csr_matrix:
        """``cells x P`` 0/1: which places stand for each cell (the identity for a plain net);
        ``cell_map @ m`` counts the robots of every class in each cell."""
        if self.place_cell is None:
            return sp.identity(self.n_places, format="csr")
        P = self.n_places
        return sp.csr_matrix((np.ones(P), (self.place_cell, np.arange(P))), shape=(self.cells, P))

    @cached_property
    def cell_post(self) -> sp.csr_matrix:
        """``cells x T``: the transitions entering each cell, whatever the class."""
        return self.post if self.place_cell is None else (self.cell_map @ self.post).tocsr()

    @property
    def n_transitions(self) -> int:
        return int(self.src.shape[0])

    @property
    def n_regions(self) -> int:
        return len(self.region_names)

    @property
    def n_robots(self) -> int:
        return int(self.robot_places.shape[0])

    @cached_property
    def pre(self) -> sp.csr_matrix:
        t = np.arange(self.n_transitions)
        return sp.csr_matrix(
            (np.ones(len(t)), (self.src, t)), shape=(self.n_places, self.n_transitions)
        )

    @cached_property
    def post(self) -> sp.csr_matrix:
        t = np.arange(self.n_transitions)
        return sp.csr_matrix(
            (np.ones(len(t)), (self.dst, t)), shape=(self.n_places, self.n_transitions)
        )

    @cached_property
    def C(self) -> sp.csr_matrix:
        return (self.post - self.pre).tocsr()

    @cached_property
    def adjacency(self) -> sp.csr_matrix:
        """Place graph (P x P), entry = 1 + transition index."""
        return sp.csr_matrix(
            (np.arange(self.n_transitions) + 1, (self.src, self.dst)),
            shape=(self.n_places, self.n_places),
        )

    def transition(self, p: int, q: int) -> int:
        t = int(self.adjacency[p, q])
        if t == 0:
            raise KeyError(f"no transition from place {p} to place {q}")
        return t - 1

    def with_robots(self, robot_places: np.ndarray) -> TeamModel:
        """The same net with another team (the net does not change, only the tokens)."""
        rp = np.asarray(robot_places, dtype=np.int64)
        m0 = np.bincount(rp, minlength=self.n_places).astype(np.int64)
        return dataclasses.replace(self, m0=m0, robot_places=rp)


def net_from_graph(
    n_places: int,
    pairs: np.ndarray,
    costs: np.ndarray,
    labels: np.ndarray,
    region_names: tuple[str, ...],
    robot_places: np.ndarray,
    edge_ids: np.ndarray | None = None,
) -> TeamModel:
    """A team model from an undirected place graph.

    Parameters
    ----------
    n_places : int
        Places of the graph.
    pairs : (m, 2) int array
        Adjacent places; each pair gives two transitions, ``i -> j`` then ``j -> i``.
    costs : (m, 2) float array
        Cost of going ``pairs[:, 0] -> pairs[:, 1]``, and back.
    labels : (P, regions) bool array
        Which regions each place lies in.
    region_names : tuple of str
        The regions, in the columns' order.
    robot_places : (N,) int array
        Start place of each robot.
    edge_ids : (m,) int array, optional
        The decomposition edge of each pair (default: the pair's index).

    Returns
    -------
    TeamModel
        With read-only arrays.
    """
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    costs = np.asarray(costs, dtype=float).reshape(-1, 2)
    m = len(pairs)
    ids = np.arange(m) if edge_ids is None else np.asarray(edge_ids, dtype=np.int64)
    # transitions ordered by pair: (i -> j), then (j -> i)
    src = np.empty(2 * m, dtype=np.int64)
    dst = np.empty(2 * m, dtype=np.int64)
    src[0::2], dst[0::2] = pairs[:, 0], pairs[:, 1]
    src[1::2], dst[1::2] = pairs[:, 1], pairs[:, 0]
    w = np.empty(2 * m)
    w[0::2], w[1::2] = costs[:, 0], costs[:, 1]
    edge = np.repeat(ids, 2)
    lab = np.asarray(labels, dtype=bool)
    g, p = np.nonzero(lab.T)
    V = sp.csr_matrix((np.ones(len(g)), (g, p)), shape=(len(region_names), n_places))
    rp = np.asarray(robot_places, dtype=np.int64)
    m0 = np.bincount(rp, minlength=n_places).astype(np.int64)
    for arr in (src, dst, w, edge, m0, rp):
        arr.setflags(write=False)
    return TeamModel(n_places, src, dst, edge, w, m0, rp, V, tuple(region_names))


def team_model(
    decomposition: CellComplex, robots: np.ndarray, *, source: str | None = None
) -> TeamModel:
    """Algorithm 1 of the seed: the team's Petri net with outputs from a decomposition.

    Parameters
    ----------
    decomposition : CellComplex
        The cells, their adjacency and region labels; transition costs are centroid to edge
        midpoint to centroid.
    robots : (N, 2) float array
        Start points; each robot's token goes to the cell containing its start (the
        lowest-numbered one when the start lies on a shared boundary).
    source : str, optional
        The scenario file, for messages.

    Raises
    ------
    ScenarioError
        For a start in no cell (``field`` ``robots[i]``).
    """
    d = decomposition
    pts = np.asarray(robots, dtype=float)
    places = d.locate(pts)
    for r in np.flatnonzero(places < 0):
        raise ScenarioError(
            f"the start {tuple(pts[r])} is in no cell of the decomposition",
            source=source,
            field=f"robots[{r}]",
        )
    i, j = d.edges[:, 0], d.edges[:, 1]
    mid = d.edge_midpoints
    ci = np.linalg.norm(d.centroids[i] - mid, axis=1)
    cj = np.linalg.norm(d.centroids[j] - mid, axis=1)
    cost = np.stack([ci + cj, ci + cj], axis=1)
    return net_from_graph(d.n_cells, d.edges, cost, d.labels, d.region_names, places)
