"""What 2D and 3D scenarios share: the field checker, the bounds on numbers, the decomposition
options and the base class of scenarios.

:mod:`~petriplan.scenario.planar` (2D) and :mod:`~petriplan.scenario.spatial` (3D) build on
this module; :mod:`~petriplan.scenario.load` tells the two forms apart.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal, get_args

import numpy as np
import shapely
from shapely.geometry import LinearRing, Polygon, box

from petriplan.errors import ScenarioError, SpecError
from petriplan.files.documents import Lines
from petriplan.spec.boolean import KEYWORDS, NAME_PATTERN, Formula, parse

__all__ = [
    "Checker",
    "DECOMPOSITION_METHODS",
    "DecompositionMethod",
    "DecompositionOptions",
    "MAX_COORDINATE",
    "RobotType",
    "START_EDGE_BAND",
    "ScenarioBase",
    "TOP_KEYS",
    "describe",
    "is_flat_numbers",
    "parse_mission",
    "on_boundary",
]

#: the cell decompositions of the free space (implemented in :mod:`petriplan.geometry`)
DecompositionMethod = Literal["triangular", "rectangular", "trapezoidal", "polytopal", "grid"]
DECOMPOSITION_METHODS: tuple[DecompositionMethod, ...] = get_args(DecompositionMethod)
#: the keys of a scenario document (a 3D one also takes ``margin``)
TOP_KEYS = (
    "name",
    "workspace",
    "obstacles",
    "regions",
    "robots",
    "spec",
    "decomposition",
    "robot_radius",
    "types",
    "tasks",
)
DECOMPOSITION_KEYS = ("method", "cell_size")
#: the largest magnitude of a number in a scenario (coordinates, sizes, radii).  Geometry is in
#: double precision with tolerances relative to the workspace size: at 1e9 a coordinate still
#: resolves 1e-7 (a tenth of a micrometre in metres), areas (1e18) and the products of the
#: decompositions and the MILP's costs stay far from overflow (1e308), which is what a number
#: near 1e308 hits; no workspace of ground or aerial robots comes near a million kilometres.
MAX_COORDINATE = 1e9
#: a start closer than this (x the workspace's diameter) to a region's boundary is refused: the
#: verifier observes a region in its interior shrunk by 1e-9 x the diameter, while the planner
#: puts the robot in a cell on one side, so the two would read the start differently
START_EDGE_BAND = 1e-7


@dataclass(frozen=True)
class DecompositionOptions:
    """How to split the free space into convex cells (a scenario's ``decomposition`` entry).

    Parameters
    ----------
    method
        One of :data:`DECOMPOSITION_METHODS`.
    cell_size
        Rectangular and grid only: the largest cell side (``None``: rectangular follows the
        boundaries' grid only, grid picks a default size).

    Raises
    ------
    ScenarioError
        For an unknown method or a cell size that is not a positive finite number.
    """

    method: str = "triangular"
    cell_size: float | None = None

    def __post_init__(self) -> None:
        if self.method not in DECOMPOSITION_METHODS:
            raise ScenarioError(
                f"unknown decomposition method '{self.method}' "
                f"(choose one of {', '.join(DECOMPOSITION_METHODS)})",
                field="decomposition.method",
            )
        if self.cell_size is not None and not (
            math.isfinite(self.cell_size) and self.cell_size > 0
        ):
            raise ScenarioError(
                f"cell_size must be a positive number, not {self.cell_size}",
                field="decomposition.cell_size",
            )


@dataclass(frozen=True)
class RobotType:
    """A kind of robot: its size, its speed and the regions it stays out of (a scenario's
    ``types``; see :mod:`~petriplan.scenario.team`).

    Parameters
    ----------
    name
        The type's name (``robot`` for the default type).
    radius
        The robots' radius; ``None``: the scenario's ``robot_radius``.
    speed
        The robots' speed; ``None``: the plan's speed.
    avoid
        The names of the regions these robots never enter.
    decks
        The Crazyflie decks these robots carry, as the firmware's ``deck.<name>`` parameters
        name them (``bcFlow2``, ``bcLighthouse4``...): a simulated Crazyflie of this type
        reports them (``petriplan crazyflie serve --scenario``, ``petriplan mission``).
    """

    name: str
    radius: float | None = None
    speed: float | None = None
    avoid: tuple[str, ...] = ()
    decks: tuple[str, ...] = ()


class ScenarioBase:
    """What 2D and 3D scenarios share: the team (its size, names and types) and parsing
    missions against the scenario's region, robot and type names."""

    robots: np.ndarray
    spec: str | None
    source: str
    region_names: tuple[str, ...]
    robot_names: tuple[str, ...]
    robot_types: tuple[str, ...]
    types: Mapping[str, RobotType]
    robot_radius: float

    @property
    def n_robots(self) -> int:
        """The number of robots (one start each)."""
        return int(self.robots.shape[0])

    @property
    def type_names(self) -> tuple[str, ...]:
        """The declared types, the default type ``robot`` among them."""
        return tuple(self.types)

    def robot_type(self, i: int) -> RobotType:
        """The type of robot ``i``."""
        return self.types[self.robot_types[i]]

    def type_radius(self, type_name: str) -> float:
        """The radius of the robots of type ``type_name`` (the scenario's ``robot_radius``
        unless the type sets one)."""
        radius = self.types[type_name].radius
        return self.robot_radius if radius is None else radius

    def radius_of(self, i: int) -> float:
        """The radius of robot ``i``."""
        return self.type_radius(self.robot_types[i])

    def robot_speeds(self, speed: float) -> tuple[float, ...]:
        """Every robot's speed under the time law: its type's ``speed``, else ``speed``."""
        out = []
        for t in self.robot_types:
            own = self.types[t].speed
            out.append(float(speed) if own is None else float(own))
        return tuple(out)

    def robots_of_type(self, type_name: str) -> tuple[int, ...]:
        """The indices of the robots of type ``type_name``."""
        return tuple(i for i, t in enumerate(self.robot_types) if t == type_name)

    def parse_spec(self, text: str | None = None, *, source: str | None = None) -> Formula:
        """Parse ``text`` (default: the scenario's own spec) against this scenario's regions,
        robot names and type names.

        Raises
        ------
        ScenarioError
            When ``text`` is None and the scenario has no spec.
        SpecError
            For a formula with a syntax error or an unknown name.
        """
        if text is None:
            if self.spec is None:
                raise ScenarioError(
                    "the scenario has no 'spec' and none was given (use `spec`)",
                    source=self.source,
                    field="spec",
                )
            text, source, field = self.spec, self.source, "spec"
        else:
            source, field = source or "spec", None
        return parse_mission(
            text, self.region_names, self.robot_names, self.type_names, source=source, field=field
        )


def parse_mission(
    text: str,
    regions: Sequence[str],
    robots: Sequence[str],
    types: Sequence[str],
    *,
    source: str | None = None,
    field: str | None = None,
) -> Formula:
    """Parse a Boolean mission against a scenario's region, robot and type names.

    Raises
    ------
    SpecError
        For a syntax error or an unknown name.
    """
    return parse(text, regions, robots=robots, types=types, source=source, field=field)


class Checker:
    """Validation helpers that know the file name and the line of every field."""

    def __init__(self, source: str, lines: Lines):
        self.source = source
        self.lines = lines

    def error(self, field: str, message: str) -> ScenarioError:
        return ScenarioError(message, source=self.source, field=field, line=self.lines.get(field))

    def number(self, value: Any, field: str) -> float:
        """A finite number of magnitude at most :data:`MAX_COORDINATE`."""
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(field, f"expected a number, found {describe(value)}")
        if isinstance(value, float) and not math.isfinite(value):
            raise self.error(field, f"expected a finite number, found {value}")
        if abs(value) > MAX_COORDINATE:
            shown = (
                f"{value:.6g}"
                if isinstance(value, float)
                else f"a {len(str(abs(value)))}-digit number"
            )
            raise self.error(
                field,
                f"{shown} is out of range: numbers in a scenario lie within "
                f"+-{_short(MAX_COORDINATE)} (petriplan's coordinate bound)",
            )
        return float(value)

    def optional_nonnegative(self, data: Mapping[str, Any], field: str, default: float) -> float:
        """``data[field]`` as a number >= 0, or ``default`` when the key is absent."""
        if field not in data:
            return default
        v = self.number(data[field], field)
        if v < 0:
            raise self.error(field, f"must be >= 0, found {v:g}")
        return v

    def point(self, value: Any, field: str, dim: int = 2) -> tuple[float, ...]:
        if not isinstance(value, list | tuple) or len(value) != dim:
            raise self.error(field, f"expected a point [x, y], found {describe(value)}")
        return tuple(self.number(v, f"{field}[{i}]") for i, v in enumerate(value))

    def polygon(self, value: Any, field: str) -> Polygon:
        """A simple, non-degenerate polygon from ``[[x, y], ...]`` or ``{box: [...]}``."""
        if isinstance(value, Mapping):
            keys = set(value)
            if keys == {"box"}:
                return self.box(value["box"], f"{field}.box")
            if keys == {"polygon"}:
                return self.polygon(value["polygon"], f"{field}.polygon")
            raise self.error(
                field,
                "expected a polygon [[x, y], ...], {box: [xmin, ymin, xmax, ymax]} or "
                f"{{polygon: [...]}}, found keys {sorted(map(str, keys))}",
            )
        if not isinstance(value, list | tuple):
            raise self.error(field, f"expected a polygon [[x, y], ...], found {describe(value)}")
        pts = [self.point(v, f"{field}[{i}]") for i, v in enumerate(value)]
        if len(pts) > 1 and pts[0] == pts[-1]:
            pts = pts[:-1]
        dedup = [q for i, q in enumerate(pts) if i == 0 or q != pts[i - 1]]
        if len(dedup) < 3:
            raise self.error(
                field, f"a polygon needs at least 3 distinct vertices, found {len(dedup)}"
            )
        ring = LinearRing(dedup)
        xmin, ymin, xmax, ymax = ring.bounds
        extent = max(xmax - xmin, ymax - ymin)
        centred = np.asarray(dedup) - np.asarray(dedup[0])
        if np.linalg.matrix_rank(centred, tol=1e-12 * max(extent, 1e-300)) < 2:
            raise self.error(field, "the polygon is degenerate (all its vertices on one line)")
        if not ring.is_simple:
            raise self.error(field, "the polygon is not simple: its edges cross or touch")
        poly = Polygon(ring)
        if poly.area <= 1e-12 * extent**2:
            raise self.error(field, "the polygon is degenerate (zero area)")
        if not poly.is_valid:
            raise self.error(field, "the polygon is not valid: " + shapely.is_valid_reason(poly))
        return shapely.normalize(poly)

    def box(self, value: Any, field: str) -> Polygon:
        if not isinstance(value, list | tuple) or len(value) != 4:
            raise self.error(field, f"expected [xmin, ymin, xmax, ymax], found {describe(value)}")
        xmin, ymin, xmax, ymax = (self.number(v, f"{field}[{i}]") for i, v in enumerate(value))
        if not (xmin < xmax and ymin < ymax):
            raise self.error(
                field, f"empty box: need xmin < xmax and ymin < ymax, found {list(value)}"
            )
        return box(xmin, ymin, xmax, ymax)

    def region_name(self, key: Any) -> str:
        rname = str(key)
        if not isinstance(key, str) or not NAME_PATTERN.match(rname) or rname in KEYWORDS:
            raise self.error(
                f"regions.{rname}",
                f"invalid region name {rname!r}: use letters, digits and '_', not starting "
                "with a digit, and not 'true', 'false' or 'final'",
            )
        return rname

    def decomposition_options(self, dec_raw: Any) -> DecompositionOptions | None:
        if dec_raw is None:
            return None
        if isinstance(dec_raw, str):
            dec_raw = {"method": dec_raw}
        if not isinstance(dec_raw, Mapping):
            raise self.error(
                "decomposition", f"expected a method name or a mapping, found {describe(dec_raw)}"
            )
        self.keys(dec_raw, DECOMPOSITION_KEYS, "decomposition")
        method = dec_raw.get("method", "triangular")
        if not isinstance(method, str) or method not in DECOMPOSITION_METHODS:
            raise self.error(
                "decomposition.method",
                f"unknown method {method!r} (choose one of {', '.join(DECOMPOSITION_METHODS)})",
            )
        cell = dec_raw.get("cell_size")
        if cell is not None:
            cell = self.number(cell, "decomposition.cell_size")
            if cell <= 0:
                raise self.error("decomposition.cell_size", f"must be positive, found {cell:g}")
            if method not in ("rectangular", "grid"):
                raise self.error(
                    "decomposition.cell_size",
                    f"the {method} decomposition takes no cell size (rectangular and grid do)",
                )
        return DecompositionOptions(method=method, cell_size=cell)

    def tasks(self, raw: Any, robot_names: Sequence[str]) -> dict[str, str]:
        """The ``tasks`` section: robot name -> its own LTL task (text; checked when planned,
        since parsing LTL needs Spot)."""
        if raw is None:
            return {}
        if not isinstance(raw, Mapping):
            raise self.error(
                "tasks", f"expected a mapping of robot names to LTL tasks, found {describe(raw)}"
            )
        out = {}
        for key, text in raw.items():
            fld = f"tasks.{key}"
            if key not in robot_names:
                raise self.error(
                    fld, f"no robot is called {key!r} (robots: {', '.join(robot_names)})"
                )
            if not isinstance(text, str) or not text.strip():
                raise self.error(fld, f"expected an LTL formula (text), found {describe(text)}")
            out[str(key)] = text
        return out

    def spec(
        self,
        spec: Any,
        names: Sequence[str],
        robots: Sequence[str] = (),
        types: Sequence[str] = (),
    ) -> str | None:
        """The ``spec`` text, checked against the region, robot and type names."""
        if spec is None:
            return None
        if not isinstance(spec, str):
            raise self.error("spec", f"expected a formula as text, found {describe(spec)}")
        try:
            parse_mission(spec, names, robots, types, source=self.source, field="spec")
        except SpecError as exc:
            exc.line = self.lines.get("spec")
            raise
        return spec

    def keys(self, value: Mapping, allowed: Sequence[str], field: str) -> None:
        for k in value:
            if k not in allowed:
                where = f"{field}.{k}" if field else str(k)
                close = difflib.get_close_matches(str(k), allowed, n=1)
                hint = f" (did you mean '{close[0]}'?)" if close else ""
                raise self.error(
                    where, f"unknown key '{k}'{hint}; allowed keys: {', '.join(allowed)}"
                )


def is_flat_numbers(value: Any, n: int) -> bool:
    """Is ``value`` a list of ``n`` scalars (a box or a 3D workspace, not a polygon)?"""
    return (
        isinstance(value, list | tuple)
        and len(value) == n
        and all(not isinstance(v, list | tuple | Mapping) for v in value)
    )


def describe(value: Any) -> str:
    """``value`` in the words of a message ("a list of 3 items", "the text 'x'")."""
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"a boolean ({str(value).lower()})"
    if isinstance(value, str):
        return f"the text {value!r}"
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, list | tuple):
        return f"a list of {len(value)} item{'s' if len(value) != 1 else ''}"
    return repr(value)


def on_boundary(point: Iterable[float], region: str) -> str:
    """The message refusing a start on the boundary of ``region``."""
    where = ", ".join(f"{v:g}" for v in point)
    return (
        f"the start ({where}) lies on the boundary of region {region}: whether the robot is in "
        f"{region} is ambiguous (the planner's cell and the verifier could disagree); move the "
        "start inside or outside the region"
    )


def _short(x: float) -> str:
    """``1e+09`` written ``1e9``."""
    return f"{x:g}".replace("e+0", "e").replace("e+", "e")
