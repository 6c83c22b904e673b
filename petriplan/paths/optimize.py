"""Waypoint optimisation: slide every crossing along its shared edge (face, in 3D) to shorten a
robot's path through the cells of its run.

A run's path is the start, one waypoint per cell change, and the end (the final cell's
centroid).  Each waypoint lives in a convex *waypoint set* (a :class:`WaypointSet`):

* a crossing of a shared edge slides along that edge, kept ``margin`` (the robot's radius) away
  from the edge's ends; in 3D it moves inside the shared face shrunk by ``margin``.  An edge
  shorter than twice the margin leaves the crossing at its midpoint;
* where the midpoint path puts the cell's centroid between two points on one side of a cell
  (:func:`~petriplan.paths.trajectories.midpoint_trajectories`), a free waypoint inside the
  cell takes its place: anywhere in the closed cell, or, when the cell lies in a region, at
  least a small depth inside it (so the visit stays a visit);
* the start and the end are fixed (the end: :func:`petriplan.paths.ends.end_points`; a run
  that never changes cell is its start alone);
* with a radius, every waypoint is also kept in the *clear* parts of the cells on both of its
  sides (``clear``, :func:`petriplan.paths.ends.clear_sets`: a cell cut by halfplanes so that a
  disc of the radius around any of its points misses the regions the plan does not enter), so
  the robot's body keeps out of them along every segment (the crossings are shrunk near those
  regions as near the edges' ends).  Where a cut misses a waypoint's set it is left alone and
  the verifier judges the path.  Radius 0 means point robots: a shortest path touches obstacle
  and region corners, and no margin is added -- any margin would be an arbitrary radius, and
  the verifier's tolerance (1e-9 of the diameter, 10^7 times the waypoints' round-off) keeps a
  touch from counting as a visit or a collision.  A robot with a body must say its radius.

Consecutive waypoints lie in one convex cell, so every segment of every objective's path stays
in the cells of the run, and the plan step of every waypoint is kept for the time laws.

Objectives (all over the same waypoint sets, so they can be compared):

============  =====================================================  ==========================
``midpoint``  no optimisation: the edge midpoints (the seed's paths)  exactly the midpoint path
``l1``        sum of L1 lengths of the segments                        LP (HiGHS)
``l2sq``      sum of squared Euclidean lengths                         QP (HiGHS)
``linf``      sum of L-infinity lengths                                LP (HiGHS)
``euclid``    the true (Euclidean) length                              second-order cone program
============  =====================================================  ==========================

``euclid`` is solved by a barrier method on the chain-structured cone program (the cones'
epigraph variables are eliminated in closed form, so every Newton step is one banded Cholesky
solve, refined on its residual), then polished (waypoints meeting at a vertex several sets share
are put exactly on it).  It comes with a certificate: multipliers whose weak-duality value is a
lower bound on the length of *every* path through the waypoint sets
(``SmoothingResult.lower_bound``).  The method stops at a relative gap of ``1e-10``, or where
round-off stops the barrier (a few ``1e-9`` where several crossings meet at one vertex), so no
other objective's path is shorter than the ``euclid`` path by more than that certified gap.  The
midpoint positions are feasible, so every objective is at least as good as the midpoint path on
its own norm.

Visits survive.  A robot visits the regions of every cell of its run on the midpoint path.  After
sliding, the segment through a cell that lies in some region is kept at least ``VISIT_DEPTH``
(relative to the decomposition's size) inside it: the two waypoint sets around it are shrunk
toward their midpoints, as little as needed (a bisection; only the ends of an edge that take
part in a shallow pair, when that suffices), until every admissible segment's midpoint is that
deep (the depth below a convex cell's boundary is concave, so checking the sets' corner pairs
proves it for all their points).  The verifier's tolerance is a tenth of this depth.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal, get_args

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from petriplan.errors import InputError
from petriplan.paths.cone import GAP, Chain, refine_dual, solve_euclid, solve_linear
from petriplan.paths.corridor import Corridor, WaypointSet
from petriplan.paths.trajectories import Trajectory

__all__ = [
    "OBJECTIVES",
    "Objective",
    "VISIT_DEPTH",
    "WaypointSet",
    "Corridor",
    "SmoothingResult",
    "waypoint_corridor",
    "optimize_waypoints",
    "smooth_trajectories",
    "smooth_run",
    "objective_value",
    "steps_from_run",
]

#: the waypoint objectives (see the module's table)
Objective = Literal["midpoint", "l1", "l2sq", "linf", "euclid"]
OBJECTIVES: tuple[Objective, ...] = get_args(Objective)
#: how deep (relative to the decomposition's diameter) a path stays inside a region's cell
VISIT_DEPTH = 1e-8
#: the midpoint path's test for "two points on one side of a cell" (see trajectories.py)
_SIDE_TOL = 1e-7
_CELL_DEPTH = 1e-6  # a free waypoint in a region's cell stays this deep (relative)


def check_objective(objective: str) -> str:
    if objective not in OBJECTIVES:
        raise InputError(
            f"unknown smoothing objective '{objective}' (choose one of {', '.join(OBJECTIVES)})",
            field="smooth",
        )
    return objective


def _check_margin(margin: float) -> float:
    if not (np.isfinite(margin) and margin >= 0):
        raise InputError(f"the margin must be a number >= 0, not {margin}", field="radius")
    return float(margin)


# --------------------------------------------------------------------------------------------
# Waypoint sets


def _fixed(point, step: int, kind: str) -> WaypointSet:
    p = np.asarray(point, dtype=float)
    d = len(p)
    z = np.zeros((0, 0))
    return WaypointSet(p, np.zeros((d, 0)), z, np.zeros(0), z, step, kind)


def _segment_set(a, b, margin: float, step: int, index: int, tiny: float) -> WaypointSet:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    mid = 0.5 * (a + b)
    half = 0.5 * float(np.linalg.norm(b - a))
    room = half - margin
    if room <= tiny:
        return replace(_fixed(mid, step, "edge"), index=index)
    u = ((b - a) / (2 * half))[:, None]
    G = np.array([[1.0], [-1.0]])
    h = np.array([room, room])
    return WaypointSet(mid, u, G, h, np.array([[room], [-room]]), step, "edge", index)


def _halfplanes(poly: Polygon, centre: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(G, h, vertices)`` of a convex polygon relative to ``centre``: ``G y <= h``."""
    poly = orient(shapely.simplify(poly, 0.0), sign=1.0)
    xy = np.asarray(poly.exterior.coords)[:-1] - centre
    e = np.roll(xy, -1, axis=0) - xy
    length = np.linalg.norm(e, axis=1)
    keep = length > 0
    xy, e, length = xy[keep], e[keep], length[keep]
    n = np.c_[e[:, 1], -e[:, 0]] / length[:, None]  # outward for a counter-clockwise ring
    return n, np.einsum("ij,ij->i", n, xy), xy


def _polygon_set(
    poly: Polygon, centre, shrink: float, step: int, kind: str, index: int, tiny: float
) -> WaypointSet | None:
    """A convex polygon (2D), shrunk by ``shrink``; ``None`` if ``centre`` is not strictly
    inside the shrunk polygon."""
    centre = np.asarray(centre, dtype=float)
    inner = poly.buffer(-shrink, join_style="mitre") if shrink > 0 else poly
    if inner.is_empty or inner.geom_type != "Polygon":
        return None
    G, h, verts = _halfplanes(inner, centre)
    if len(h) < 3 or h.min() <= tiny:
        return None
    return WaypointSet(centre, np.eye(2), G, h, verts, step, kind, index)


# --------------------------------------------------------------------------------------------
# The corridor of a run


class _Cells:
    """Cell geometry of a 2D or 3D decomposition: halfplanes, depth below the boundary, faces."""

    def __init__(self, d):
        self.d = d
        self.dim = getattr(d, "dim", 2)
        self._hp: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def footprint(self, c: int) -> Polygon:
        cell = self.d.cells[c]
        return cell.footprint if self.dim == 3 else cell

    def depth(self, c: int, points: np.ndarray) -> np.ndarray:
        """Distance of points (n, d) inside cell ``c`` to its boundary (negative outside)."""
        if c not in self._hp:
            G, h, _ = _halfplanes(self.footprint(c), np.zeros(2))
            self._hp[c] = (G, h)
        G, h = self._hp[c]
        pts = np.atleast_2d(points)
        dep = (h[None, :] - pts[:, :2] @ G.T).min(axis=1)
        if self.dim == 3:
            pr = self.d.cells[c]
            dep = np.minimum(dep, np.minimum(pts[:, 2] - pr.zmin, pr.zmax - pts[:, 2]))
        return dep

    def labelled(self, c: int) -> bool:
        return bool(self.d.labels[c].any())

    def free_set(self, c: int, step: int, tiny: float) -> WaypointSet:
        """A free waypoint in cell ``c``: the closed cell, or (a region's cell) the cell shrunk
        so that the waypoint is well inside; ``origin`` is the centroid."""
        centre = np.asarray(self.d.centroids[c], dtype=float)
        deep = float(self.depth(c, centre[None, :])[0])
        shrink = min(_CELL_DEPTH * self.d.scale, 0.5 * deep) if self.labelled(c) else 0.0
        if self.dim == 2:
            s = _polygon_set(self.d.cells[c], centre, shrink, step, "cell", c, tiny)
            return s if s is not None else replace(_fixed(centre, step, "fixed"), index=c)
        pr = self.d.cells[c]
        s2 = _polygon_set(pr.footprint, centre[:2], shrink, step, "cell", c, tiny)
        lo, hi = pr.zmin + shrink - centre[2], pr.zmax - shrink - centre[2]
        if s2 is None or lo >= -tiny or hi <= tiny:
            return replace(_fixed(centre, step, "fixed"), index=c)
        m2 = len(s2.h)
        G = np.zeros((m2 + 2, 3))
        G[:m2, :2] = s2.G
        G[m2, 2], G[m2 + 1, 2] = 1.0, -1.0
        h = np.r_[s2.h, hi, -lo]
        v2 = s2.vertices
        verts = np.r_[np.c_[v2, np.full(len(v2), lo)], np.c_[v2, np.full(len(v2), hi)]]
        return WaypointSet(centre, np.eye(3), G, h, verts, step, "cell", c)

    def crossing_set(self, a: int, b: int, margin: float, step: int, tiny: float) -> WaypointSet:
        """The waypoint set of the crossing from cell ``a`` to cell ``b``."""
        d = self.d
        e = d.edge_index(a, b)
        if self.dim == 2:
            seg = d.edge_segments[e]
            return _segment_set(seg[0], seg[1], margin, step, e, tiny)
        centre = np.asarray(d.edge_midpoints[e], dtype=float)
        if d.face_vertical[e]:
            over = d.cells[a].footprint.intersection(d.cells[b].footprint)
            s2 = _polygon_set(over, centre[:2], margin, step, "face", e, tiny)
            if s2 is None:
                return replace(_fixed(centre, step, "face"), index=e)
            basis = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])
            return replace(s2, origin=centre, basis=basis)
        # a lateral face: the footprints' shared edge times the layer's height
        layer = int(d.layer_of[a])
        off = int(d.layer_offsets[layer])
        dec2 = d.layer_cells[layer]
        seg = dec2.edge_segments[dec2.edge_index(a - off, b - off)]
        half_w = 0.5 * float(np.linalg.norm(seg[1] - seg[0]))
        half_h = 0.5 * float(d.layers[layer + 1] - d.layers[layer])
        rw, rh = half_w - margin, half_h - margin
        if rw <= tiny or rh <= tiny:
            return replace(_fixed(centre, step, "face"), index=e)
        u = np.r_[(seg[1] - seg[0]) / (2 * half_w), 0.0]
        basis = np.stack([u, [0.0, 0.0, 1.0]], axis=1)
        G = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
        h = np.array([rw, rw, rh, rh])
        verts = np.array([[rw, rh], [-rw, rh], [-rw, -rh], [rw, -rh]])
        return WaypointSet(centre, basis, G, h, verts, step, "face", e)


def waypoint_corridor(
    decomposition,
    run: Sequence[int],
    start,
    end=None,
    *,
    margin: float = 0.0,
    visit_depth: float = VISIT_DEPTH,
    clear: dict | None = None,
) -> Corridor:
    """The waypoint sets of a robot's run of cells (k + 1 cells, one per marking) from
    ``start``; the path ends at ``end`` (default: the final cell's centroid).  Segments through
    region cells are kept ``visit_depth`` (relative to the decomposition's diameter) inside
    them; 0 switches that guard off.  ``clear`` (2D): per cell, the convex part of it where the
    robot's body keeps clear of the regions it must not touch
    (:func:`~petriplan.paths.ends.clear_sets`); every waypoint is kept in the clear parts of the
    cells on both of its sides, where they meet its set.  A run that never changes cell, with no
    ``end`` (or ``end`` at the start), is its start alone.

    The reference positions (``Corridor.reference``) and the steps are exactly those of
    :func:`~petriplan.paths.trajectories.midpoint_trajectories` (with a custom ``end``, the
    centroid rule is also applied to the last segment).
    """
    d = decomposition
    margin = _check_margin(margin)
    geo = _Cells(d)
    side_tol = _SIDE_TOL * d.scale
    tiny = 1e-12 * d.scale
    run = [int(c) for c in run]
    k = len(run) - 1
    start = np.asarray(start, dtype=float)
    sets: list[WaypointSet] = [_fixed(start, 0, "start")]
    after: list[int] = [run[0]]
    cell = run[0]

    def needs_free(c: int, target: np.ndarray) -> bool:
        return d.boundary_distance(c, (sets[-1].origin + target) / 2.0) <= side_tol

    for i, nxt in enumerate(run[1:], start=1):
        if nxt == cell:
            continue
        crossing = geo.crossing_set(cell, nxt, margin, i, tiny)
        if needs_free(cell, crossing.origin):
            sets.append(geo.free_set(cell, i, tiny))
            after.append(cell)
        sets.append(crossing)
        after.append(nxt)
        cell = nxt
    if len(sets) == 1 and (end is None or np.linalg.norm(np.asarray(end) - start) <= tiny):
        return Corridor((sets[0],), (), float(d.scale))  # the robot stays at its start
    if end is None:
        last = _fixed(d.centroids[cell], k + 1, "end")
    else:
        last = _fixed(end, k + 1, "end")
        if needs_free(cell, last.origin):
            sets.append(geo.free_set(cell, k + 1, tiny))
            after.append(cell)
    sets.append(last)
    after.append(cell)
    if clear:
        sets = [
            _clear_waypoint(ws, [after[j - 1]] if j else [], after[j], clear, tiny)
            if j < len(sets) - 1
            else ws
            for j, ws in enumerate(sets)
        ]
    # drop a waypoint that repeats the previous one (as the midpoint path does)
    keep_sets, keep_after = [sets[0]], [after[0]]
    for s, a in zip(sets[1:], after[1:], strict=True):
        if np.linalg.norm(s.origin - keep_sets[-1].origin) <= tiny:
            if s.kind == "end":  # keep the fixed end (same position), with the earlier step
                keep_sets[-1] = replace(s, step=keep_sets[-1].step)
            keep_after[-1] = a
            continue
        keep_sets.append(s)
        keep_after.append(a)
    sets, after = keep_sets, keep_after
    if visit_depth > 0:
        sets = _guard_visits(geo, sets, after, visit_depth * d.scale)
    # a set shrunk to (next to) nothing on some side leaves its midpoint alone: the solvers
    # need the midpoint strictly inside
    sets = [
        replace(_fixed(ws.origin, ws.step, ws.kind), index=ws.index)
        if ws.k and ws.h.min() <= tiny
        else ws
        for ws in sets
    ]
    return Corridor(tuple(sets), tuple(after[:-1]), float(d.scale))


def _clear_waypoint(ws: WaypointSet, before: list, cell: int, clear: dict, tiny: float):
    """``ws`` cut to the clear parts (``clear``) of the cells of its two segments (2D); ``ws``
    itself when they miss it (the verifier then judges the path)."""
    if ws.k == 0 or len(ws.origin) != 2:
        return ws
    cuts = [clear[c] for c in {*before, cell} if c in clear]
    if not cuts:
        return ws
    if ws.k == 1:
        # the segment origin + u t, -h[1] <= t <= h[0], against every cut's halfplanes (the
        # edge lies on a side of both cells: a side parallel to it constrains nothing)
        u = ws.basis[:, 0]
        lo, hi = -float(ws.h[1]), float(ws.h[0])
        for poly in cuts:
            G, h, _ = _halfplanes(poly, ws.origin)
            h = h + 100 * tiny  # the cuts' vertices carry round-off
            gu = G @ u
            if (h[np.abs(gu) <= 1e-14] < 0).any():
                return ws
            pos, neg = gu > 1e-14, gu < -1e-14
            if pos.any():
                hi = min(hi, float((h[pos] / gu[pos]).min()))
            if neg.any():
                lo = max(lo, float((h[neg] / gu[neg]).max()))
        if hi < lo:
            return ws
        mid = ws.origin + u * (0.5 * (lo + hi))
        room = 0.5 * (hi - lo)
        if room <= tiny:
            return replace(_fixed(mid, ws.step, ws.kind), index=ws.index)
        G = np.array([[1.0], [-1.0]])
        h = np.array([room, room])
        verts = np.array([[room], [-room]])
        return WaypointSet(mid, ws.basis, G, h, verts, ws.step, ws.kind, ws.index)
    poly = Polygon(ws.corners())
    for cut in cuts:
        poly = poly.intersection(cut)
    if poly.is_empty or poly.geom_type != "Polygon" or poly.area <= tiny * tiny:
        return ws
    centre = np.asarray(poly.centroid.coords[0])
    s = _polygon_set(poly, centre, 0.0, ws.step, ws.kind, ws.index, tiny)
    return s if s is not None else replace(_fixed(centre, ws.step, "fixed"), index=ws.index)


def _shrink(ws: WaypointSet, factor: float, ends=None) -> WaypointSet:
    """``ws`` scaled about its midpoint by ``factor``; for a segment (k = 1), only the ends
    listed in ``ends`` (0: the ``+h[0]`` end, 1: the ``-h[1]`` end), if given."""
    if ws.k != 1 or ends is None:
        return ws.shrunk(factor)
    scale = np.ones(2)
    scale[list(ends)] = factor
    return replace(ws, h=ws.h * scale, vertices=ws.vertices * scale[:, None])


def _guard_visits(geo: _Cells, sets, after, depth: float) -> list[WaypointSet]:
    """Shrink the waypoint sets around every region cell, as little as needed, until each
    admissible segment through it reaches ``depth`` inside (checked at the midpoints of the
    sets' corner pairs: the depth is concave, so its minimum over the sets is at a pair of
    corners, and it grows as the sets shrink toward their midpoints).  Only the ends of an
    edge that take part in a shallow pair are pulled in, if that suffices."""
    sets = list(sets)

    def shallow(a: WaypointSet, b: WaypointSet, c: int) -> np.ndarray:
        ca, cb = a.corners(), b.corners()
        mids = 0.5 * (ca[:, None, :] + cb[None, :, :]).reshape(-1, ca.shape[1])
        return (geo.depth(c, mids) < depth).reshape(len(ca), len(cb))

    for j in range(len(sets) - 1):
        c = after[j]
        if not geo.labelled(c):
            continue
        a, b = sets[j], sets[j + 1]
        if (a.kind == "cell" and a.index == c) or (b.kind == "cell" and b.index == c):
            continue
        bad = shallow(a, b, c)
        if not bad.any():
            continue
        ends_a = np.flatnonzero(bad.any(axis=1)).tolist()
        ends_b = np.flatnonzero(bad.any(axis=0)).tolist()
        chosen = None
        for ea, eb in ((ends_a, ends_b), (None, None)):  # the shallow ends, else everything

            def ok(f, ea=ea, eb=eb, a=a, b=b, c=c):
                return not shallow(_shrink(a, f, ea), _shrink(b, f, eb), c).any()

            if not ok(0.0):
                continue
            # the smallest relative shrink mu in [1e-15, 1] that works, by bisection on log(mu)
            lo, hi = -15.0, 0.0
            for _ in range(50):
                mid = 0.5 * (lo + hi)
                if ok(1.0 - 10.0**mid):
                    hi = mid
                else:
                    lo = mid
            f = 1.0 - 10.0**hi
            chosen = (_shrink(a, f, ea), _shrink(b, f, eb))
            break
        if chosen is not None:
            sets[j], sets[j + 1] = chosen
    return sets


# --------------------------------------------------------------------------------------------
# Solving


@dataclass(frozen=True, eq=False)
class SmoothingResult:
    """One optimised path: the trajectory, its objective value (on the objective's own norm) and
    Euclidean length; for ``euclid`` a proven lower bound on the length of every path through
    the corridor's waypoint sets."""

    trajectory: Trajectory
    objective: str
    value: float
    length: float
    lower_bound: float | None
    seconds: float
    iterations: int = 0


def objective_value(points: np.ndarray, objective: str) -> float:
    """The objective's own measure of a polyline: ``l1``/``linf``/``euclid`` sum the segments'
    norms, ``l2sq`` their squared Euclidean norms (``midpoint``: the Euclidean length)."""
    z = np.diff(np.asarray(points, dtype=float), axis=0)
    if objective == "l1":
        return float(np.abs(z).sum())
    if objective == "linf":
        return float(np.abs(z).max(axis=1).sum()) if len(z) else 0.0
    if objective == "l2sq":
        return float((z**2).sum())
    return float(np.linalg.norm(z, axis=1).sum())


def _snap_clusters(corridor: Corridor, points: np.ndarray) -> np.ndarray:
    """Polish a barrier solution: consecutive waypoints that (nearly) coincide -- a path
    bending at a vertex that several crossings share -- are put on one common point of all
    their sets (one of their positions, or a corner of their sets), if that is shorter.
    The barrier leaves such clusters a little apart (their segments' cones are degenerate)."""
    pts = np.array(points, dtype=float)
    tol = 1e-6 * corridor.scale
    exact = 1e-12 * corridor.scale
    n = len(pts)
    j = 0
    while j < n - 1:
        l = j
        while l + 1 < n and np.linalg.norm(pts[l + 1] - pts[l]) <= tol:
            l += 1
        if l > j:
            members = range(j, l + 1)
            best = pts.copy()
            best_len = objective_value(best, "euclid")
            near = [pts[j : l + 1]]
            for i in members:  # the sets' corners close to the cluster (a shared vertex)
                corners = corridor.sets[i].corners()
                near.append(corners[np.linalg.norm(corners - pts[i], axis=1) <= 2 * tol])
            for q in np.concatenate(near):
                if all(corridor.sets[i].contains(q, exact) for i in members):
                    trial = pts.copy()
                    trial[j : l + 1] = q
                    length = objective_value(trial, "euclid")
                    if length < best_len:
                        best, best_len = trial, length
            pts = best
        j = l + 1
    return pts


def optimize_waypoints(corridor: Corridor, objective: str = "euclid") -> SmoothingResult:
    """Optimise the waypoints of ``corridor`` for ``objective`` (see the module's table)."""
    check_objective(objective)
    t0 = time.perf_counter()
    bound = None
    iterations = 0
    chain = Chain(corridor) if len(corridor.sets) > 1 else None
    if chain is None or objective == "midpoint" or int(chain.k.sum()) == 0:
        points = corridor.reference
        if objective == "euclid":
            bound = objective_value(points, "euclid")
    elif objective == "euclid":
        Y, lb, u, iterations = solve_euclid(chain)
        Y = chain.clip(Y)  # (a no-op unless round-off nudged a waypoint out of its set)
        points = _snap_clusters(corridor, chain.denormalise(chain.points(Y)))
        length = objective_value(points, "euclid")
        if length - lb * chain.unit > GAP * length:
            X = (points - chain.shift) / chain.unit
            lb = max(lb, refine_dual(chain, X, u))
        bound = lb * chain.unit
    else:
        Y = solve_linear(chain, objective)
        points = chain.denormalise(chain.points(Y))
    seconds = time.perf_counter() - t0
    # the fixed points are exact (no round-off from the normalisation)
    for j, s in enumerate(corridor.sets):
        if s.k == 0:
            points[j] = s.origin
    points = np.array(points)
    points.setflags(write=False)
    steps = corridor.steps
    steps.setflags(write=False)
    return SmoothingResult(
        trajectory=Trajectory(points, steps),
        objective=objective,
        value=objective_value(points, objective),
        length=objective_value(points, "euclid"),
        lower_bound=bound,
        seconds=seconds,
        iterations=iterations,
    )


def smooth_run(
    decomposition,
    run,
    start,
    objective: str = "euclid",
    *,
    margin: float = 0.0,
    end=None,
    clear: dict | None = None,
) -> SmoothingResult:
    """Build the corridor of one run and optimise it."""
    check_objective(objective)
    corridor = waypoint_corridor(decomposition, run, start, end, margin=margin, clear=clear)
    return optimize_waypoints(corridor, objective)


def smooth_trajectories(
    decomposition,
    runs: np.ndarray,
    starts: np.ndarray,
    objective: str = "midpoint",
    *,
    margin: float = 0.0,
    ends: np.ndarray | None = None,
    clear: dict | None = None,
) -> tuple[Trajectory, ...]:
    """One optimised path per robot run, 2D or 3D (see the module).

    Parameters
    ----------
    decomposition
        The cells the runs go through.
    runs
        ``(N, k + 1)``: every robot's cell at every step.
    starts
        ``(N, d)``: the robots' start points.
    objective
        One of :data:`OBJECTIVES`; ``"midpoint"`` without ``clear`` gives exactly
        :func:`~petriplan.paths.trajectories.midpoint_trajectories` (same ``ends``).
    margin
        How far crossings keep from the ends of the edges (the robots' radius).
    ends
        ``(N, d)``: where the robots end (default: the final cells' centroids; a robot that
        never changes cell stays at its start).
    clear
        Cell -> its clear part (:func:`petriplan.paths.ends.clear_sets`), 2D.

    Returns
    -------
    tuple of Trajectory
        One per robot.

    Raises
    ------
    InputError
        For an unknown objective or a negative margin.
    """
    check_objective(objective)
    _check_margin(margin)
    runs = np.asarray(runs)
    return tuple(
        smooth_run(
            decomposition,
            runs[r],
            starts[r],
            objective,
            margin=margin,
            end=None if ends is None else ends[r],
            clear=clear,
        ).trajectory
        for r in range(runs.shape[0])
    )


def steps_from_run(decomposition, run: Sequence[int], points, tol: float | None = None):
    """The plan step of every waypoint of a 2D path that follows ``run`` (as plan files store
    them: the cells and the points, without steps): the first point on each crossed edge, and
    the points before it, belong to the step of that crossing; the points after the last
    crossing to the final leg (k + 1).  ``None`` when the path does not cross the run's edges
    in order."""
    d = decomposition
    pts = np.asarray(points, dtype=float)
    run = [int(c) for c in run]
    k = len(run) - 1
    if tol is None:
        tol = 1e-7 * d.scale
    steps = np.full(len(pts), k + 1, dtype=np.int64)
    steps[0] = 0
    j = 1
    for i in range(1, len(run)):
        a, b = run[i - 1], run[i]
        if a == b:
            continue
        try:
            seg = d.edge_segments[d.edge_index(a, b)]
        except KeyError:
            return None
        ab = seg[1] - seg[0]
        lo = j - 1  # the previous point too: a start on the first edge may be that crossing
        u = np.clip((pts[lo:] - seg[0]) @ ab / float(ab @ ab), 0.0, 1.0)
        dist = np.linalg.norm(pts[lo:] - (seg[0] + u[:, None] * ab), axis=1)
        hit = np.flatnonzero(dist[1:] <= tol)
        if len(hit) == 0:
            if j == 1 and dist[0] <= tol:
                continue
            return None
        q = j + int(hit[0])
        steps[j : q + 1] = i
        j = q + 1
    return steps
