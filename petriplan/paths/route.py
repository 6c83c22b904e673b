"""Single-robot navigation, the classic problem of cell decompositions: from a start point to a
goal point through the cells' adjacency graph (Dijkstra), then a path that starts and ends
exactly at the given points, its crossings optimised like any plan's (:mod:`.optimize`).

Graph costs (``cost``):

* ``hops``: every move between adjacent cells costs 1 (fewest cells);
* ``centroid``: the distance between the two cells' centroids;
* ``edge-midpoint``: centroid -> shared-edge midpoint -> centroid, the cost of the team net's
  transitions;
* ``portals`` (default): Dijkstra over points sampled along every shared edge (ends and midpoint
  included, kept ``margin`` from the ends; 3 to 9 a edge, so that the typical edge has a point
  every hundredth of the workspace's diameter), joined when they lie on two edges of one cell,
  with their Euclidean distance; the cells follow from the edges the
  cheapest chain crosses.  Its distances are within a few percent of the true ones, so it
  picks the right way around the obstacles far more often than the cell-to-cell costs, and the
  ``euclid`` optimisation then finds the shortest path of that way exactly.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, Literal, get_args

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from petriplan.errors import InputError
from petriplan.paths.optimize import SmoothingResult, check_objective, smooth_run
from petriplan.paths.trajectories import Trajectory

if TYPE_CHECKING:
    from petriplan.geometry import Decomposition
    from petriplan.geometry.prisms import Decomposition3D
    from petriplan.scenario import Scenario, Scenario3D

__all__ = [
    "ROUTE_COSTS",
    "RouteCost",
    "RouteStatus",
    "Route",
    "edge_costs",
    "cell_path",
    "portal_path",
    "route",
    "route_scenario",
]

#: what a route minimises (see the module)
RouteCost = Literal["hops", "centroid", "edge-midpoint", "portals"]
ROUTE_COSTS: tuple[RouteCost, ...] = get_args(RouteCost)
PORTAL_SAMPLES = (3, 9)  # fewest and most points a shared edge
PORTAL_SPACING = 0.01  # wanted spacing of the points, relative to the diameter


class RouteStatus(enum.Enum):
    """Whether a route was found."""

    #: the cheapest cell sequence in the route's cost over the cell graph, then smoothed: a
    #: plan, not a proven shortest path (``hops`` minimises the number of cells, not the length)
    FOUND = "feasible"
    UNREACHABLE = "infeasible"  # the goal lies in another connected part of the free space


@dataclass(frozen=True, eq=False)
class Route:
    """One robot's route.

    Attributes
    ----------
    status
        Found, or the goal is unreachable.
    start, goal
        The end points.
    cells
        The cells it passes, start cell ... goal cell, one per step (empty when unreachable).
    graph_cost
        The cell sequence's cost in the route's graph cost (inf when unreachable).
    smoothing
        The optimised path (None when unreachable).
    decomposition
        The decomposition routed through.
    """

    status: RouteStatus
    start: np.ndarray
    goal: np.ndarray
    cells: np.ndarray
    graph_cost: float
    smoothing: SmoothingResult | None
    decomposition: Decomposition | Decomposition3D

    @property
    def found(self) -> bool:
        """The goal is reached."""
        return self.status == RouteStatus.FOUND

    @property
    def trajectory(self) -> Trajectory | None:
        """The optimised path (None when unreachable)."""
        return self.smoothing.trajectory if self.smoothing is not None else None

    @property
    def length(self) -> float:
        """The path's Euclidean length (inf when unreachable)."""
        return self.smoothing.length if self.smoothing is not None else float("inf")


def check_cost(cost: str) -> str:
    """``cost``, or an :class:`~petriplan.errors.InputError` when it is no route cost."""
    if cost not in ROUTE_COSTS:
        raise InputError(
            f"unknown route cost '{cost}' (choose one of {', '.join(ROUTE_COSTS)})", field="cost"
        )
    return cost


def edge_costs(
    decomposition: Decomposition | Decomposition3D, cost: str = "edge-midpoint"
) -> np.ndarray:
    """The cost of every adjacent pair ``decomposition.edges`` (m,) (not for ``portals``)."""
    check_cost(cost)
    if cost == "portals":
        raise InputError("the portals cost is not a cost per pair of cells", field="cost")
    d = decomposition
    a, b = d.edges[:, 0], d.edges[:, 1]
    if cost == "hops":
        return np.ones(len(a))
    if cost == "centroid":
        return np.linalg.norm(d.centroids[a] - d.centroids[b], axis=1)
    mid = d.edge_midpoints
    return np.linalg.norm(d.centroids[a] - mid, axis=1) + np.linalg.norm(
        d.centroids[b] - mid, axis=1
    )


def cell_path(
    decomposition: Decomposition | Decomposition3D,
    source: int,
    target: int,
    cost: str = "edge-midpoint",
) -> tuple[np.ndarray | None, float]:
    """The cheapest cell sequence from cell ``source`` to cell ``target`` (Dijkstra), and its
    cost; ``(None, inf)`` when the target cannot be reached."""
    d = decomposition
    w = edge_costs(d, cost)
    # a tiny floor keeps zero-cost pairs (coincident centroids cannot happen, but be safe)
    w = np.maximum(w, 1e-12 * d.scale)
    a, b = d.edges[:, 0], d.edges[:, 1]
    graph = sp.csr_matrix((np.r_[w, w], (np.r_[a, b], np.r_[b, a])), shape=(d.n_cells, d.n_cells))
    dist, pred = dijkstra(graph, directed=True, indices=int(source), return_predecessors=True)
    if not np.isfinite(dist[target]):
        return None, float("inf")
    path = [int(target)]
    while path[-1] != source:
        path.append(int(pred[path[-1]]))
    return np.array(path[::-1], dtype=np.int64), float(dist[target])


def portal_path(
    decomposition: Decomposition,
    start: np.ndarray,
    goal: np.ndarray,
    source: int,
    target: int,
    *,
    samples: int | None = None,
    margin: float = 0.0,
) -> tuple[np.ndarray | None, float]:
    """The cell sequence of the shortest chain start -> points on shared edges -> goal, each
    link inside one cell (see the module's docstring), and its length; ``(None, inf)`` when
    the goal cannot be reached.  2D decompositions."""
    d = decomposition
    if source == target:
        return np.array([source], dtype=np.int64), float(np.linalg.norm(goal - start))
    m = d.n_edges
    seg = d.edge_segments
    length = np.linalg.norm(seg[:, 1] - seg[:, 0], axis=1)
    if samples is None:
        want = np.median(length) / (PORTAL_SPACING * d.scale) + 1 if m else 1
        samples = int(np.clip(2 * round(want / 2) + 1, *PORTAL_SAMPLES))
    lo = np.minimum(margin / np.maximum(length, 1e-300), 0.5)
    t = lo[:, None] + (1 - 2 * lo)[:, None] * np.linspace(0.0, 1.0, samples)[None, :]
    pts = seg[:, None, 0] + t[..., None] * (seg[:, 1] - seg[:, 0])[:, None, :]
    pts = pts.reshape(m * samples, 2)
    n_nodes = m * samples + 2
    S, G = m * samples, m * samples + 1
    nodes = np.concatenate([pts, start[None], goal[None]])
    # the edges of every cell
    inc = np.concatenate([d.edges[:, 0], d.edges[:, 1]])
    eid = np.concatenate([np.arange(m), np.arange(m)])
    order = np.argsort(inc, kind="stable")
    inc, eid = inc[order], eid[order]
    bounds = np.searchsorted(inc, np.arange(d.n_cells + 1))
    rows: list[np.ndarray] = []
    cols: list[np.ndarray] = []
    local = np.arange(samples)
    for c, attach in ((source, True), (target, False)):
        own = (eid[bounds[c] : bounds[c + 1]][:, None] * samples + local).ravel()
        end = np.full(len(own), S if attach else G)
        rows.append(end if attach else own)
        cols.append(own if attach else end)
    # links between the points of two different edges of one cell, cells grouped by their
    # number of edges so that each group is one array operation
    degree = np.diff(bounds)
    for q in np.unique(degree[degree >= 2]):
        group = np.flatnonzero(degree == q)
        es = eid[bounds[group][:, None] + np.arange(q)[None, :]]  # (g, q)
        ids = (es[:, :, None] * samples + local).reshape(len(group), q * samples)
        owner = np.repeat(np.arange(q), samples)
        a, b = np.nonzero(owner[:, None] != owner[None, :])
        rows.append(ids[:, a].ravel())
        cols.append(ids[:, b].ravel())
    r = np.concatenate(rows)
    col = np.concatenate(cols)
    w = np.maximum(np.linalg.norm(nodes[r] - nodes[col], axis=1), 1e-12 * d.scale)
    graph = sp.csr_matrix((w, (r, col)), shape=(n_nodes, n_nodes))
    dist, pred = dijkstra(graph, directed=True, indices=S, return_predecessors=True)
    if not np.isfinite(dist[G]):
        return None, float("inf")
    chain = [G]
    while chain[-1] != S:
        chain.append(int(pred[chain[-1]]))
    crossed = [node // samples for node in chain[::-1][1:-1]]
    # every link lies in one cell: the source, the target, or the one cell two edges share
    link_cells = [int(source)]
    for e1, e2 in zip(crossed[:-1], crossed[1:], strict=True):
        common = set(d.edges[e1].tolist()) & set(d.edges[e2].tolist())
        link_cells.append(common.pop() if len(common) == 1 else link_cells[-1])
    link_cells.append(int(target))
    # consecutive link cells share the edge between the links (or are the same cell)
    cells = [c for i, c in enumerate(link_cells) if i == 0 or c != link_cells[i - 1]]
    return np.array(cells, dtype=np.int64), float(dist[G])


def route(
    decomposition: Decomposition | Decomposition3D,
    start: Any,
    goal: Any,
    *,
    cost: str = "portals",
    smooth: str = "midpoint",
    margin: float = 0.0,
) -> Route:
    """Route one robot from ``start`` to ``goal`` through ``decomposition``.

    Parameters
    ----------
    decomposition
        The cells (``portals`` needs a 2D decomposition).
    start, goal
        The end points.
    cost
        The graph cost, one of :data:`ROUTE_COSTS` (see the module).
    smooth
        The waypoint objective (:data:`~petriplan.paths.optimize.OBJECTIVES`).
    margin
        How far waypoints keep from the ends of the edges they cross (the robot's radius).

    Returns
    -------
    Route
        An unreachable goal is a status, not an error.

    Raises
    ------
    InputError
        When a point lies in no cell (outside the free space the decomposition covers), or
        for an unknown cost or objective.
    """
    check_cost(cost)
    check_objective(smooth)
    d = decomposition
    start = np.asarray(start, dtype=float).reshape(-1)
    goal = np.asarray(goal, dtype=float).reshape(-1)
    where = d.locate(np.stack([start, goal]))
    for name, point, cell in (("start", start, where[0]), ("goal", goal, where[1])):
        if cell < 0:
            raise InputError(
                f"the {name} ({', '.join(f'{v:g}' for v in point)}) is not in the free space",
                field=name,
            )
    if cost == "portals":
        if d.dim != 2:
            raise InputError("the portals cost is for 2D decompositions", field="cost")
        cells, total = portal_path(d, start, goal, int(where[0]), int(where[1]), margin=margin)
    else:
        cells, total = cell_path(d, int(where[0]), int(where[1]), cost)
    if cells is None:
        empty = np.zeros(0, dtype=np.int64)
        return Route(RouteStatus.UNREACHABLE, start, goal, empty, total, None, d)
    result = smooth_run(d, cells, start, smooth, margin=margin, end=goal)
    return Route(RouteStatus.FOUND, start, goal, cells, total, result, d)


def route_scenario(
    scenario: Scenario | Scenario3D,
    start: Any,
    goal: Any,
    *,
    decomposition: str | None = None,
    cell_size: float | None = None,
    max_cells: int | None = None,
    cost: str = "portals",
    smooth: str = "midpoint",
    radius: float | None = None,
) -> Route:
    """Decompose a 2D scenario for one robot and route it from ``start`` to ``goal``.

    Parameters
    ----------
    scenario
        The scenario (2D only).
    start, goal
        The end points ``(x, y)``.
    decomposition, cell_size, max_cells
        As in :func:`petriplan.geometry.decompose`.
    cost, smooth
        As in :func:`route`.
    radius
        The robot's radius (default: the scenario's ``robot_radius``): obstacles are grown and
        walls moved in by it, and waypoints keep it from the ends of the edges they cross.

    Returns
    -------
    Route
        An unreachable goal is a status, not an error.

    Raises
    ------
    InputError
        For a 3D scenario, an end point that is not a point of the free space or closer than
        the radius to an obstacle or a wall, or a bad option.
    """
    from petriplan.geometry import decompose

    if scenario.dim != 2:
        raise InputError("routes are planned in 2D scenarios", field="scenario")
    r = scenario.robot_radius if radius is None else float(radius)
    planning = scenario.for_planning(r)
    for name, point in (("start", start), ("goal", goal)):
        p = np.asarray(point, dtype=float).reshape(-1)
        if p.shape != (2,) or not np.isfinite(p).all():
            raise InputError(f"the {name} must be a point x y", field=name)
        if r > 0 and scenario.free_space.covers(_point(p)) and not _covers(planning, p):
            raise InputError(
                f"the {name} ({p[0]:g}, {p[1]:g}) is closer than the robot radius {r:g} to an "
                "obstacle or the workspace boundary",
                field=name,
            )
    d = decompose(planning, decomposition, cell_size=cell_size, max_cells=max_cells)
    if r > 0:
        d = replace(d, parameters={**d.parameters, "robot_radius": r})
    return route(d, start, goal, cost=cost, smooth=smooth, margin=r)


def _point(p: np.ndarray) -> Any:
    import shapely

    return shapely.Point(float(p[0]), float(p[1]))


def _covers(scenario: Scenario, p: np.ndarray) -> bool:
    return bool(
        scenario.free_space.buffer(1e-9 * scenario.scale, join_style="mitre").covers(_point(p))
    )
