"""Random scenarios for tests and benchmarks (seeded: the same seed gives the same scenario)."""

from __future__ import annotations

from typing import Any

import numpy as np
import shapely
from shapely.geometry import Polygon, box

from petriplan.errors import InputError
from petriplan.scenario.common import DecompositionOptions
from petriplan.scenario.planar import Scenario

__all__ = ["random_scenario", "random_free_points"]


def _random_box(
    rng: np.random.Generator, w: float, h: float, lo: float, hi: float, snap: float | None = None
) -> Polygon:
    bw, bh = rng.uniform(lo, hi, size=2)
    x, y = rng.uniform(0, w - bw), rng.uniform(0, h - bh)
    x0, y0, x1, y1 = x, y, x + bw, y + bh
    if snap:
        x0, y0, x1, y1 = (snap * np.round(np.array([x0, y0, x1, y1]) / snap)).tolist()
        x1, y1 = max(x1, x0 + snap), max(y1, y0 + snap)
        x1, y1 = min(x1, w), min(y1, h)
    return box(x0, y0, x1, y1)


def _random_convex(rng: np.random.Generator, w: float, h: float, radius: float) -> Polygon:
    cx, cy = rng.uniform(radius, w - radius), rng.uniform(radius, h - radius)
    n = int(rng.integers(3, 7))
    angles = np.sort(rng.uniform(0, 2 * np.pi, size=n))
    r = radius * rng.uniform(0.6, 1.0, size=n)
    pts = np.c_[cx + r * np.cos(angles), cy + r * np.sin(angles)]
    poly = Polygon(pts).convex_hull
    return shapely.normalize(poly)


def random_free_points(
    rng: np.random.Generator, free: Any, n: int, margin: float = 0.0
) -> np.ndarray:
    """``n`` points drawn uniformly in ``free`` (a shapely (Multi)Polygon), at least ``margin``
    from its boundary.

    Raises
    ------
    InputError
        When nothing of ``free`` is farther than ``margin`` from its boundary.
    """
    region = free.buffer(-margin) if margin > 0 else free
    if region.is_empty:
        raise InputError("no free space left for the points", field="margin")
    xmin, ymin, xmax, ymax = region.bounds
    out: list[np.ndarray] = []
    shapely.prepare(region)
    while len(out) < n:
        cand = np.c_[rng.uniform(xmin, xmax, 4 * n), rng.uniform(ymin, ymax, 4 * n)]
        ok = shapely.contains_xy(region, cand[:, 0], cand[:, 1])
        out.extend(cand[ok])
    return np.array(out[:n])


def random_scenario(
    rng: np.random.Generator | int,
    *,
    width: float = 20.0,
    height: float = 10.0,
    n_obstacles: int = 4,
    n_regions: int = 4,
    n_robots: int = 2,
    obstacle_size: tuple[float, float] = (0.8, 2.5),
    region_radius: float = 1.0,
    axis_aligned: bool = False,
    snap: float | None = None,
    name: str = "random",
    spec: str | None = None,
    decomposition: DecompositionOptions | None = None,
) -> Scenario:
    """A random 2D scenario: box obstacles, convex regions that avoid them, robots in the free
    space outside the regions.

    Parameters
    ----------
    rng
        A generator or a seed: the same seed gives the same scenario.
    width, height
        The workspace ``[0, width] x [0, height]``.
    n_obstacles, n_regions, n_robots
        How many of each (fewer obstacles or regions when they do not fit after many tries).
    obstacle_size
        The range of the obstacles' sides.
    region_radius
        The convex regions' radius (boxes: sides from it to twice it).
    axis_aligned
        Regions are boxes rather than convex polygons.
    snap
        Round box corners to multiples of it (a unit grid stays a unit grid).
    name, spec, decomposition
        The scenario's name, mission and default decomposition.
    """
    rng = np.random.default_rng(rng)
    ws = box(0, 0, width, height)
    obstacles: list[Polygon] = []
    tries = 0
    while len(obstacles) < n_obstacles and tries < 200 * max(1, n_obstacles):
        tries += 1
        o = _random_box(rng, width, height, *obstacle_size, snap=snap)
        if all(o.distance(p) > 0.3 for p in obstacles):
            obstacles.append(o)
    blocked = shapely.union_all(obstacles) if obstacles else Polygon()
    regions: list[Polygon] = []
    tries = 0
    while len(regions) < n_regions and tries < 200 * max(1, n_regions):
        tries += 1
        if axis_aligned:
            r = _random_box(rng, width, height, region_radius, 2 * region_radius, snap=snap)
        else:
            r = _random_convex(rng, width, height, region_radius)
        if r.distance(blocked) > 0.2 if obstacles else True:
            regions.append(r)
    free = ws.difference(blocked) if obstacles else ws
    avoid = shapely.union_all(regions) if regions else Polygon()
    candidates = free.difference(avoid.buffer(0.1)) if regions else free
    robots = random_free_points(rng, candidates, n_robots, margin=0.05)
    names = tuple(f"R{i + 1}" for i in range(len(regions)))
    robots.setflags(write=False)
    return Scenario(
        name=name,
        workspace=ws,
        obstacles=tuple(obstacles),
        region_names=names,
        region_polygons=tuple(regions),
        robots=robots,
        spec=spec,
        decomposition=decomposition,
        source=f"<{name}>",
    )
