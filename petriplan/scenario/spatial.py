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
      - [0.3, 2.2, 0.3]
    spec: "A & final(B)"
    robot_radius: 0.07                           # m; default: a Crazyflie 2.0 (props included)
    margin: 0.05                                 # m; planning keeps this much more clearance

Planning uses obstacles inflated (and the workspace shrunk) by ``robot_radius + margin``;
verification uses ``robot_radius`` only, so a flown trajectory may deviate from the plan by up
to the margin and still be judged collision-free.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, ClassVar, Literal

import numpy as np

from petriplan.scenario.common import (
    START_EDGE_BAND,
    TOP_KEYS,
    Checker,
    DecompositionOptions,
    ScenarioBase,
    describe,
    on_boundary,
)
from petriplan.scenario.shapes3d import Prism, diameter, prism_box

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

    dim: ClassVar[Literal[3]] = 3

    @cached_property
    def scale(self) -> float:
        """The workspace diameter: the length unit that tolerances are relative to."""
        return diameter(self.workspace.bounds)

    @property
    def clearance(self) -> float:
        """What planning keeps between a drone's centre and any obstacle or wall."""
        return self.robot_radius + self.margin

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
    robots = _robots(chk, data["robots"])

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
    )
    _check_starts(chk, scen, tol)
    ws_plan, _ = scen.inflated(scen.clearance)
    if ws_plan.is_empty:  # pragma: no cover - a start inside it was checked above
        raise chk.error("robot_radius", "robot_radius + margin leaves no room in the workspace")
    return dataclasses.replace(scen, spec=chk.spec(data.get("spec"), names))


def _obstacles(chk: Checker, raw: Any, workspace: Prism, tol: float) -> list[Prism]:
    if not isinstance(raw, list | tuple):
        raise chk.error("obstacles", f"expected a list, found {describe(raw)}")
    obstacles = []
    for i, o in enumerate(raw):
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


def _robots(chk: Checker, raw: Any) -> np.ndarray:
    if not isinstance(raw, list | tuple):
        raise chk.error(
            "robots", f"expected a list of start points [x, y, z], found {describe(raw)}"
        )
    if len(raw) == 0:
        raise chk.error("robots", "the team is empty: give at least one start [x, y, z]")
    robots = np.array([chk.point(r, f"robots[{i}]", dim=3) for i, r in enumerate(raw)])
    robots.setflags(write=False)
    return robots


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
