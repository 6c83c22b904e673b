"""3D scenarios: a box workspace, prism/box obstacles and regions, drone starts.

::

    workspace: [0, 0, 0, 4, 2.5, 2.8]            # [xmin, ymin, zmin, xmax, ymax, zmax]
    obstacles:
      - {box: [1.5, 0, 0, 2.0, 1.5, 2.8]}
      - {polygon: [[3, 0], [3.5, 0], [3.2, 0.6]], z: [0, 1.2]}   # a vertical prism
    regions:
      A: {box: [0.2, 0.2, 0.8, 0.8, 0.8, 1.4]}
      B: {polygon: [[3, 1.5], [3.8, 1.5], [3.8, 2.3], [3, 2.3]], z: [0.5, 1.5]}
    robots:                                      # drone start positions (hovering there)
      - [0.3, 2.2, 0.3]                          # or {name: d1, at: [x, y, z], type: big}
    types:                                       # optional, as in 2D (avoid: prisms' names)
      big: {radius: 0.1, avoid: [B]}
    spec: "A & final(B)"
    robot_radius: 0.07                           # m; default: a Crazyflie 2.0 (props included)
    margin: 0.05                                 # m; planning keeps this much more clearance

Planning uses obstacles inflated (and the workspace shrunk) by ``robot_radius + margin``;
verification uses ``robot_radius`` only, so a flown trajectory may deviate from the plan by up
to the margin and still be judged collision-free.  A type's radius replaces ``robot_radius``
for its drones.  Obstacles take no ``blocks`` in 3D: every obstacle blocks every drone.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, ClassVar, Literal

import numpy as np

from petriplan.errors import InputError
from petriplan.scenario.common import (
    START_EDGE_BAND,
    TOP_KEYS,
    Checker,
    DecompositionOptions,
    RobotType,
    ScenarioBase,
    describe,
    on_boundary,
)
from petriplan.scenario.shapes3d import Prism, diameter, prism_box
from petriplan.scenario.team import (
    ZONE_PREFIX,
    check_team,
    default_types,
    normalise_team,
    parse_robots,
    parse_types,
)

__all__ = ["Scenario3D", "scenario3d_from_dict", "CRAZYFLIE_RADIUS_M", "DEFAULT_MARGIN_M"]

#: half the motor-to-motor diagonal (92 mm) plus a propeller radius (22.5 mm), rounded up
CRAZYFLIE_RADIUS_M = 0.07
DEFAULT_MARGIN_M = 0.05
_TOP_KEYS_3D = (*TOP_KEYS, "margin")


@dataclass(frozen=True, eq=False)
class Scenario3D(ScenarioBase):
    """A validated 3D planning problem for drones; shapes are vertical prisms.

    Attributes
    ----------
    workspace
        The workspace box.
    obstacles
        Obstacle prisms, inside the workspace.
    region_names, region_prisms
        The named regions of interest, in the file's order.
    robots
        Start positions, ``(N, 3)``, read-only.
    spec, decomposition, warnings
        As in :class:`~petriplan.scenario.Scenario`.
    robot_radius
        The drones' radius (m): verification keeps it from every obstacle and wall.
    margin
        Planning keeps ``robot_radius + margin`` (:attr:`clearance`).
    robot_names, robot_types, types
        As in :class:`~petriplan.scenario.Scenario` (3D has no low obstacles).
    """

    name: str
    workspace: Prism
    obstacles: tuple[Prism, ...]
    region_names: tuple[str, ...]
    region_prisms: tuple[Prism, ...]
    robots: np.ndarray  # (N, 3)
    spec: str | None = None
    decomposition: DecompositionOptions | None = None
    source: str = "<scenario>"
    warnings: tuple[str, ...] = field(default=())
    robot_radius: float = CRAZYFLIE_RADIUS_M
    margin: float = DEFAULT_MARGIN_M
    robot_names: tuple[str, ...] = ()
    robot_types: tuple[str, ...] = ()
    types: Mapping[str, RobotType] = field(default_factory=default_types)
    tasks: Mapping[str, str] = field(default_factory=dict)

    dim: ClassVar[Literal[3]] = 3

    def __post_init__(self) -> None:
        names, types, tmap = normalise_team(
            self.n_robots, self.robot_names, self.robot_types, self.types
        )
        object.__setattr__(self, "robot_names", names)
        object.__setattr__(self, "robot_types", types)
        object.__setattr__(self, "types", tmap)

    @cached_property
    def scale(self) -> float:
        """The workspace diameter: the length unit that tolerances are relative to."""
        return diameter(self.workspace.bounds)

    @property
    def clearance(self) -> float:
        """What planning keeps between a drone's centre and any obstacle or wall."""
        return self.robot_radius + self.margin

    @property
    def low_obstacles(self) -> tuple[()]:
        """None in 3D (obstacles take no ``blocks``): as :attr:`Scenario.low_obstacles`."""
        return ()

    @property
    def regions(self) -> dict[str, Prism]:
        """Region name -> prism."""
        return dict(zip(self.region_names, self.region_prisms, strict=True))

    def type_clearance(self, type_name: str) -> float:
        """What planning keeps between a drone of type ``type_name`` and obstacles or walls."""
        return self.type_radius(type_name) + self.margin

    def zones(self, type_name: str) -> tuple[Prism, ...]:
        """Where a drone of type ``type_name`` may not be besides the obstacles, as prisms
        that may overlap (empty: nowhere).

        The regions the type avoids, grown by its clearance (radius + margin); and when its
        radius exceeds ``robot_radius``, the obstacles grown by that clearance and the slabs
        of that thickness along the walls; clipped to the workspace.

        Raises
        ------
        InputError
            For an undeclared type.
        """
        if type_name not in self.types:
            raise InputError(
                f"unknown robot type {type_name!r} (declared types: {', '.join(self.types)})",
                field="type",
            )
        c = self.type_clearance(type_name)
        regions = self.regions
        parts = [regions[r].grown(c) for r in self.types[type_name].avoid]
        if self.type_radius(type_name) > self.robot_radius:
            parts += [o.grown(c) for o in self.obstacles]
            parts += wall_slabs(self.workspace.bounds, c)
        clipped = (clip(p, self.workspace) for p in parts)
        return tuple(p for p in clipped if p is not None)

    def zone_regions(self) -> dict[str, Prism]:
        """``"~zone:<type>:<k>"`` -> the ``k``-th prism of :meth:`zones`, for every type:
        hidden regions for the decomposition (a cell in any of a type's prisms is in its
        zone)."""
        out = {}
        for t in self.types:
            for k, prism in enumerate(self.zones(t)):
                out[f"{ZONE_PREFIX}{t}:{k}"] = prism
        return out

    def inflated(self, clearance: float) -> tuple[Prism, tuple[Prism, ...]]:
        """(workspace shrunk by ``clearance``, obstacles grown by it)."""
        ws = self.workspace.grown(-clearance)
        return ws, tuple(o.grown(clearance) for o in self.obstacles)

    def in_free_space(self, points: np.ndarray, clearance: float, tol: float = 0.0) -> np.ndarray:
        """Which points (n, 3) keep ``clearance`` from every wall and obstacle."""
        ws, obs = self.inflated(clearance)
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        ok = ws.covers_points(pts, tol) if not ws.is_empty else np.zeros(len(pts), dtype=bool)
        for o in obs:
            ok &= ~o.contains_points(pts, tol)
        return ok


def wall_slabs(bounds: tuple[float, ...], thickness: float) -> list[Prism]:
    """The six slabs of ``thickness`` inside the walls of the box ``bounds``."""
    x0, y0, z0, x1, y1, z1 = bounds
    t = thickness
    return [
        prism_box(b)
        for b in (
            (x0, y0, z0, min(x0 + t, x1), y1, z1),
            (max(x1 - t, x0), y0, z0, x1, y1, z1),
            (x0, y0, z0, x1, min(y0 + t, y1), z1),
            (x0, max(y1 - t, y0), z0, x1, y1, z1),
            (x0, y0, z0, x1, y1, min(z0 + t, z1)),
            (x0, y0, max(z1 - t, z0), x1, y1, z1),
        )
    ]


def clip(prism: Prism, workspace: Prism) -> Prism | None:
    """``prism`` cut to ``workspace`` (None when nothing of positive volume is left)."""
    fp = prism.footprint.intersection(workspace.footprint)
    z0, z1 = max(prism.zmin, workspace.zmin), min(prism.zmax, workspace.zmax)
    if fp.is_empty or fp.geom_type != "Polygon" or fp.area <= 0 or z1 <= z0:
        return None
    return Prism(fp, z0, z1)


def _prism(chk: Checker, value: Any, fld: str) -> Prism:
    if not isinstance(value, Mapping):
        raise chk.error(
            fld,
            "expected {box: [xmin, ymin, zmin, xmax, ymax, zmax]} or "
            f"{{polygon: [[x, y], ...], z: [zmin, zmax]}}, found {describe(value)}",
        )
    keys = set(map(str, value))
    if keys == {"box"}:
        b = value["box"]
        if not isinstance(b, list | tuple) or len(b) != 6:
            raise chk.error(f"{fld}.box", f"expected 6 numbers, found {describe(b)}")
        nums = [chk.number(v, f"{fld}.box[{i}]") for i, v in enumerate(b)]
        if not (nums[0] < nums[3] and nums[1] < nums[4] and nums[2] < nums[5]):
            raise chk.error(f"{fld}.box", f"empty box: need min < max on every axis, found {nums}")
        return prism_box(nums)
    if keys == {"polygon", "z"}:
        fp = chk.polygon(value["polygon"], f"{fld}.polygon")
        z = value["z"]
        if not isinstance(z, list | tuple) or len(z) != 2:
            raise chk.error(f"{fld}.z", f"expected [zmin, zmax], found {describe(z)}")
        z0, z1 = (chk.number(v, f"{fld}.z[{i}]") for i, v in enumerate(z))
        if not z0 < z1:
            raise chk.error(f"{fld}.z", f"need zmin < zmax, found [{z0:g}, {z1:g}]")
        return Prism(fp, z0, z1)
    raise chk.error(
        fld,
        f"expected keys 'box', or 'polygon' and 'z'; found {', '.join(sorted(keys)) or 'none'}",
    )


def _inside(inner: Prism, outer: Prism, tol: float) -> bool:
    return (
        outer.footprint.buffer(tol, join_style="mitre").covers(inner.footprint)
        and inner.zmin >= outer.zmin - tol
        and inner.zmax <= outer.zmax + tol
    )


def scenario3d_from_dict(data: Mapping[str, Any], chk: Checker, name: str) -> Scenario3D:
    """Validate the 3D form of a scenario document (called by
    :func:`petriplan.scenario.scenario_from_dict`, which checked the top level and ``name``).

    Raises
    ------
    ScenarioError
        For the first field that is wrong, with its line.
    """
    chk.keys(data, _TOP_KEYS_3D, "")
    raw = data["workspace"]
    nums = [chk.number(v, f"workspace[{i}]") for i, v in enumerate(raw)]
    if not (nums[0] < nums[3] and nums[1] < nums[4] and nums[2] < nums[5]):
        raise chk.error("workspace", f"empty box: need min < max on every axis, found {nums}")
    workspace = prism_box(nums)
    tol = 1e-9 * diameter(workspace.bounds)

    radius = chk.optional_nonnegative(data, "robot_radius", CRAZYFLIE_RADIUS_M)
    margin = chk.optional_nonnegative(data, "margin", DEFAULT_MARGIN_M)
    obstacles = _obstacles(chk, data.get("obstacles") or [], workspace, tol)
    names, prisms = _regions(chk, data.get("regions") or {}, workspace, tol)
    types = parse_types(chk, data.get("types"), names)
    team = parse_robots(chk, data["robots"], 3)
    check_team(chk, team, types, names)
    robots = team.starts
    robots.setflags(write=False)

    scen = Scenario3D(
        name=name,
        workspace=workspace,
        obstacles=tuple(obstacles),
        region_names=tuple(names),
        region_prisms=tuple(prisms),
        robots=robots,
        spec=None,
        decomposition=chk.decomposition_options(data.get("decomposition")),
        source=chk.source,
        robot_radius=radius,
        margin=margin,
        robot_names=team.names,
        robot_types=team.types,
        types=types,
        tasks=chk.tasks(data.get("tasks"), team.names),
    )
    _check_starts(chk, scen, tol)
    _check_type_starts(chk, scen, tol)
    ws_plan, _ = scen.inflated(scen.clearance)
    if ws_plan.is_empty:  # pragma: no cover - a start inside it was checked above
        raise chk.error("robot_radius", "robot_radius + margin leaves no room in the workspace")
    spec = chk.spec(data.get("spec"), names, team.names, tuple(types))
    return dataclasses.replace(scen, spec=spec)


def _obstacles(chk: Checker, raw: Any, workspace: Prism, tol: float) -> list[Prism]:
    if not isinstance(raw, list | tuple):
        raise chk.error("obstacles", f"expected a list, found {describe(raw)}")
    obstacles = []
    for i, o in enumerate(raw):
        if isinstance(o, Mapping) and "blocks" in o:
            raise chk.error(
                f"obstacles[{i}].blocks",
                "obstacles take no `blocks` in 3D scenarios (every obstacle blocks every "
                "drone); low obstacles that some types pass over are 2D only",
            )
        pr = _prism(chk, o, f"obstacles[{i}]")
        if not _inside(pr, workspace, tol):
            raise chk.error(f"obstacles[{i}]", "the obstacle is not inside the workspace")
        obstacles.append(pr)
    return obstacles


def _regions(chk: Checker, raw: Any, workspace: Prism, tol: float) -> tuple[list[str], list[Prism]]:
    if not isinstance(raw, Mapping):
        raise chk.error("regions", f"expected a mapping of names to shapes, found {describe(raw)}")
    names: list[str] = []
    prisms: list[Prism] = []
    for key, value in raw.items():
        rname = chk.region_name(key)
        pr = _prism(chk, value, f"regions.{rname}")
        if not _inside(pr, workspace, tol):
            raise chk.error(f"regions.{rname}", "the region is not inside the workspace")
        names.append(rname)
        prisms.append(pr)
    return names, prisms


def _check_starts(chk: Checker, scen: Scenario3D, tol: float) -> None:
    """Every start keeps the planning clearance and lies off the regions' boundaries."""
    robots = scen.robots
    inside_ws = scen.workspace.covers_points(robots, tol)
    clear = scen.in_free_space(robots, scen.clearance, tol)
    for i in np.flatnonzero(~clear):
        x, y, z = robots[i]
        if not inside_ws[i]:
            what = "is outside the workspace"
        elif not scen.in_free_space(robots[i : i + 1], 0.0, tol)[0]:
            what = "is inside an obstacle"
        else:
            what = (
                f"is closer than robot_radius + margin = {scen.clearance:g} m to a wall "
                "or an obstacle"
            )
        raise chk.error(f"robots[{i}]", f"the start ({x:g}, {y:g}, {z:g}) {what}")
    band = START_EDGE_BAND * diameter(scen.workspace.bounds)
    for rname, pr in zip(scen.region_names, scen.region_prisms, strict=True):
        on_edge = pr.covers_points(robots, band) & ~pr.contains_points(robots, band)
        for i in np.flatnonzero(on_edge):
            raise chk.error(f"robots[{i}]", on_boundary(robots[i], rname))


def _check_type_starts(chk: Checker, scen: Scenario3D, tol: float) -> None:
    """Every start lies outside its type's zone (:meth:`Scenario3D.zones`), off its boundary."""
    band = START_EDGE_BAND * scen.scale
    regions = scen.regions
    for i, t in enumerate(scen.robot_types):
        pt = scen.robots[i : i + 1]
        x, y, z = scen.robots[i]
        at = f"the start ({x:g}, {y:g}, {z:g})"
        c = scen.type_clearance(t)
        for r in scen.types[t].avoid:
            if regions[r].covers_points(pt, band)[0]:
                raise chk.error(f"robots[{i}]", f"{at} is in region {r}, which type {t} avoids")
            if regions[r].grown(c).covers_points(pt, band)[0]:
                raise chk.error(
                    f"robots[{i}]",
                    f"{at} is within radius + margin = {c:g} m of region {r}, which type {t} "
                    "avoids",
                )
        if scen.type_radius(t) > scen.robot_radius and not scen.in_free_space(pt, c, tol)[0]:
            raise chk.error(
                f"robots[{i}]",
                f"{at} is closer than radius + margin = {c:g} m (type {t}'s) to a wall or an "
                "obstacle",
            )
