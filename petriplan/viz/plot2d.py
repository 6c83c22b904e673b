"""Pictures of 2D scenarios and plans (matplotlib, Agg; written atomically).

As in the seed's Figure 1: the workspace, obstacles, regions with their names, the cell edges in
a light line, and each robot's path with its start marked ``o`` and its end ``x``.  Beyond it:

* a legend names the markers (start, end, cycle) beside the axes, never over the plan;
* region names sit where no marker is (and over the paths, with a white halo);
* robots that start or end at the same point get their markers spread on a small ring (more
  than :data:`RING_MAX` at one point: one marker and the count);
* up to 10 robots get tab10's colours, up to 20 tab20's, more a colour map with a colour bar
  of robot ids (:func:`robot_colours`);
* without paths (an infeasible mission) the robots' starts are still drawn;
* a lasso plan's suffix cycle (``cycles=``, one array per robot) is dashed, with arrows;
* a team with names or types (:func:`team_style`): one colour family per type (its robots in
  shades of it), every start labelled with the robot's name, the legend one entry per type;
* low obstacles (they block some types only) hatched in a lighter grey, named in the legend.
"""

from __future__ import annotations

import math
import os
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

from petriplan.errors import InputError
from petriplan.files.atomic import atomic_path
from petriplan.scenario import DEFAULT_TYPE

__all__ = [
    "plot_plan",
    "figure_plan",
    "draw_plan",
    "draw_markers",
    "marker_legend",
    "place_labels",
    "data_per_point",
    "robot_colours",
    "save_figure",
    "figure_size",
    "REGION_COLOURS",
    "RING_MAX",
    "halo",
    "TeamStyle",
    "team_style",
    "team_handles",
    "name_labels",
    "low_obstacle_handles",
    "LABEL_ROBOTS",
    "darker",
]

REGION_COLOURS = [
    "#4e79a7",
    "#f28e2b",
    "#59a14f",
    "#e15759",
    "#b07aa1",
    "#76b7b2",
    "#edc948",
    "#ff9da7",
    "#9c755f",
    "#bab0ac",
]

#: at most this many coincident markers are spread on a ring; more get one marker and a count
RING_MAX = 8
#: robots named one by one in the legend up to this many; more get a colour bar of robot ids
LEGEND_ROBOTS = 12
#: a named or typed team gets its names beside the starts up to this many robots
LABEL_ROBOTS = 40
#: a low obstacle's look: lighter than an obstacle, hatched (one hatch per set of blocked types)
LOW_FACE, LOW_EDGE, LOW_HATCHES = "#dcdcdc", "#6e6e6e", ("///", "\\\\\\", "xxx", "...")


def halo(width: float = 3.0):
    from matplotlib import patheffects

    return [patheffects.withStroke(linewidth=width, foreground="white")]


def robot_colours(n: int) -> list[tuple[float, float, float, float]]:
    """``n`` distinct RGBA colours: tab10 up to 10 robots, tab20 up to 20, else ``turbo``
    sampled at ``n`` points (ordered by robot id, so a colour bar can name them).  Beyond a
    few dozen robots neighbouring ids look alike: the colour bar, not the eye, tells them."""
    from matplotlib import colormaps

    if n <= 10:
        cmap = colormaps["tab10"]
        return [_rgba(cmap(i)) for i in range(n)]
    if n <= 20:
        cmap = colormaps["tab20"]
        # the dark shade of every pair first, then the light ones
        order = [*range(0, 20, 2), *range(1, 20, 2)]
        return [_rgba(cmap(order[i])) for i in range(n)]
    lut = colormaps["turbo"](np.linspace(0.0, 1.0, 256))
    # interpolated between the map's 256 entries: distinct for any n
    at = np.linspace(0.04, 0.96, n) * 255
    rgb = np.stack([np.interp(at, np.arange(256), lut[:, c]) for c in range(3)], axis=1)
    return [(float(r), float(g), float(b), 1.0) for r, g, b in rgb]


def _rgba(colour: Sequence[float]) -> tuple[float, float, float, float]:
    r, g, b, a = colour
    return (r, g, b, a)


@dataclass(frozen=True)
class TeamStyle:
    """How a team's robots are drawn.

    Attributes
    ----------
    colours
        One RGBA colour per robot.
    names, types
        Every robot's name and type.
    named
        The team has names or types of its own (not ``r0, r1, ...`` of type ``robot``): its
        robots are coloured by type, their starts labelled, the legend names the types.
    type_colours
        Type -> its family's base colour (named teams; in the order the robots give them).
    """

    colours: list[tuple[float, float, float, float]]
    names: tuple[str, ...]
    types: tuple[str, ...]
    named: bool
    type_colours: dict[str, tuple[float, float, float, float]]


def _shades(
    base: tuple[float, float, float, float], m: int
) -> list[tuple[float, float, float, float]]:
    """``m`` shades of ``base``, dark to light (``base`` itself for one)."""
    if m == 1:
        return [base]
    rgb = np.asarray(base[:3])
    out = []
    for t in np.linspace(-0.35, 0.4, m):
        c = rgb * (1 + t) if t < 0 else rgb + (1 - rgb) * t
        out.append((float(c[0]), float(c[1]), float(c[2]), 1.0))
    return out


def team_style(scenario: Any, n: int) -> TeamStyle:
    """The colours of ``n`` robots of ``scenario``: :func:`robot_colours` for a team of
    default names and the default type (or when ``n`` is not the scenario's team), else one
    colour family per type (tab10's colours, its robots in shades of it)."""
    names = tuple(getattr(scenario, "robot_names", ()))
    types = tuple(getattr(scenario, "robot_types", ()))
    default = all(nm == f"r{i}" for i, nm in enumerate(names)) and set(types) <= {DEFAULT_TYPE}
    if default or len(names) != n or len(types) != n:
        names = tuple(f"r{i}" for i in range(n))
        return TeamStyle(robot_colours(n), names, (DEFAULT_TYPE,) * n, False, {})
    order = list(dict.fromkeys(types))
    bases = robot_colours(len(order))
    colours: list[Any] = [None] * n
    for t, base in zip(order, bases, strict=True):
        members = [i for i, ti in enumerate(types) if ti == t]
        for i, c in zip(members, _shades(base, len(members)), strict=True):
            colours[i] = c
    return TeamStyle(colours, names, types, True, dict(zip(order, bases, strict=True)))


def team_handles(style: TeamStyle, *, lw: float = 1.8, marker: str | None = None) -> list[Any]:
    """The legend entries of a named team: one a type, its robots' shades side by side, and
    the robots' names when the team has at most :data:`LEGEND_ROBOTS` of them."""
    from matplotlib.lines import Line2D

    few = len(style.names) <= LEGEND_ROBOTS
    handles: list[Any] = []
    for t in style.type_colours:
        members = [i for i, ti in enumerate(style.types) if ti == t]
        shown = (
            members
            if len(members) <= 5
            else [members[j] for j in np.linspace(0, len(members) - 1, 5).astype(int)]
        )
        style_kw: dict[str, Any] = {"lw": lw}
        if marker is not None:
            style_kw = {"ls": "none", "marker": marker, "mfc": "none", "mew": 1.6}
        parts = tuple(Line2D([], [], color=style.colours[i], **style_kw) for i in shown)
        if few:
            label = textwrap.fill(
                f"{t}: {', '.join(style.names[i] for i in members)}",
                32,
                subsequent_indent="  ",
                break_on_hyphens=False,
            )
        else:
            label = f"{t} ({len(members)} robot{'s' if len(members) > 1 else ''})"
        handles.append(_Entry(parts, label))
    return handles


class _Entry(tuple):
    """A tuple of handles with a label (a legend entry that shows several colours)."""

    label: str

    def __new__(cls, parts: tuple[Any, ...], label: str) -> _Entry:
        obj = super().__new__(cls, parts)
        obj.label = label
        return obj

    def get_label(self) -> str:
        return self.label


def low_obstacle_handles(scenario: Any) -> list[Any]:
    """The legend entries of the low obstacles: one per set of blocked types."""
    from matplotlib.patches import Patch

    return [
        Patch(
            facecolor=LOW_FACE,
            edgecolor=LOW_EDGE,
            hatch=hatch,
            lw=0.8,
            label=f"low obstacle (blocks {', '.join(sorted(blocks))})",
        )
        for blocks, hatch in _low_hatches(scenario).items()
    ]


def _low_hatches(scenario: Any) -> dict[frozenset[str], str]:
    sets = dict.fromkeys(o.blocks for o in getattr(scenario, "low_obstacles", ()))
    return {b: LOW_HATCHES[k % len(LOW_HATCHES)] for k, b in enumerate(sets)}


#: where a name may go beside its start marker (points; the first that is clear wins)
_NAME_SPOTS = ((7, 6), (7, -6), (-7, 6), (-7, -6), (9, 0), (-9, 0), (0, 9), (0, -9))


def name_labels(
    ax: Any,
    style: TeamStyle,
    starts: np.ndarray,
    tol: float,
    avoid_points: Sequence[Any] = (),
    avoid_lines: Sequence[Any] = (),
    fontsize: float = 7.5,
) -> list[Any]:
    """Write every robot's name beside its start (robots starting together: one label of
    their names; more than :data:`RING_MAX` there: none, the count is written), at the first
    of a few spots beside the marker clear of the other names, the markers and the paths.
    Call it after the axes' limits are set.  Returns the ``(text, box)`` pairs: the Text
    artists and their boxes in data units (shapely), for the region names to avoid."""
    pts = np.asarray(starts, dtype=float).reshape(-1, 2)
    unit = data_per_point(ax)
    marks = np.asarray([*pts, *avoid_points], dtype=float).reshape(-1, 2)
    lines = [np.asarray(q) for q in avoid_lines if len(q) >= 2]
    mls = shapely.MultiLineString(lines) if lines else None
    x0, x1 = sorted(ax.get_xlim())
    y0, y1 = sorted(ax.get_ylim())
    frame = shapely.box(x0, y0, x1, y1)
    placed: list[Any] = []
    out = []
    for g in _groups(pts, tol):
        if len(g) > RING_MAX:
            continue
        text = ", ".join(style.names[i] for i in g)
        colour = style.colours[g[0]] if len(g) == 1 else "#222222"
        w = 0.6 * fontsize * len(text) * unit
        h = 1.2 * fontsize * unit
        reach = 7.0 * unit if len(g) > 1 else 0.0  # past the ring of coincident markers
        spots = []
        for k, (dx, dy) in enumerate(_NAME_SPOTS):
            cx = pts[g[0], 0] + (dx * unit + np.sign(dx) * (reach + w / 2) if dx else 0.0)
            cy = pts[g[0], 1] + (dy * unit + np.sign(dy) * (reach + h / 2) if dy else 0.0)
            box = shapely.box(cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
            cost = 0.01 * k + 5.0 * (1 - box.intersection(frame).area / box.area)
            cost += sum(3.0 * box.intersection(b).area / box.area for b in placed)
            near = shapely.contains_xy(box.buffer(2 * unit), marks[:, 0], marks[:, 1])
            cost += 2.0 * float(np.count_nonzero(near))
            if mls is not None and box.intersects(mls):
                cost += 0.5
            spots.append((cost, cx, cy, box))
        _, cx, cy, box = min(spots, key=lambda spot: spot[0])
        t = ax.text(
            cx,
            cy,
            text,
            ha="center",
            va="center",
            fontsize=fontsize,
            fontweight="bold",
            color=darker(colour),
            zorder=4.9,
            path_effects=halo(2.5),
        )
        placed.append(box)
        out.append((t, box))
    return out


def darker(colour: Any) -> tuple[float, float, float, float]:
    """A colour a little darker, so light shades still read as text on white."""
    from matplotlib.colors import to_rgba

    r, g, b, a = to_rgba(colour)
    return (0.8 * r, 0.8 * g, 0.8 * b, a)


def _polygon_patches(ax, geom, **kw):
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MplPath

    for poly in shapely.get_parts(geom):
        if poly.is_empty or poly.geom_type != "Polygon":
            continue
        verts: list[np.ndarray] = []
        codes: list[np.uint8] = []
        for ring in [poly.exterior, *poly.interiors]:
            xy = np.asarray(ring.coords)
            verts.extend(xy)
            codes.extend([MplPath.MOVETO] + [MplPath.LINETO] * (len(xy) - 2) + [MplPath.CLOSEPOLY])
        ax.add_patch(PathPatch(MplPath(verts, codes), **kw))


def _groups(points: np.ndarray, tol: float) -> list[list[int]]:
    """Indices of points that lie within ``tol`` of a group's first point (greedy)."""
    groups: list[list[int]] = []
    heads: list[np.ndarray] = []
    for i, p in enumerate(points):
        for g, h in zip(groups, heads, strict=True):
            if np.linalg.norm(p - h) <= tol:
                g.append(i)
                break
        else:
            groups.append([i])
            heads.append(p)
    return groups


def draw_markers(ax, points, colours, marker: str, tol: float, zorder: float = 4.5, **style):
    """Draw one ``marker`` per point; points within ``tol`` of each other are spread on a ring
    of 6 pt around their first point (up to :data:`RING_MAX`), or drawn once in black with
    the number of robots beside it.  Returns the Line2D artists."""
    from matplotlib.transforms import ScaledTranslation

    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    out = []
    for g in _groups(pts, tol):
        p = pts[g[0]]
        if len(g) > RING_MAX:
            (a,) = ax.plot(p[0], p[1], marker, color="black", zorder=zorder, **style)
            out.append(a)
            ax.annotate(
                f"{len(g)} robots",
                p,
                xytext=(7, 5),
                textcoords="offset points",
                fontsize=7,
                zorder=zorder + 0.1,
                path_effects=halo(2.5),
            )
            continue
        for j, i in enumerate(g):
            tr = ax.transData
            if len(g) > 1:
                ang = 2 * math.pi * j / len(g) + math.pi / 2
                shift = ScaledTranslation(
                    6 * math.cos(ang) / 72, 6 * math.sin(ang) / 72, ax.figure.dpi_scale_trans
                )
                tr = ax.transData + shift
            (a,) = ax.plot(
                p[0], p[1], marker, color=colours[i], zorder=zorder, transform=tr, **style
            )
            out.append(a)
    return out


def _arrows(ax, path: np.ndarray, colour, zorder: float, count: int = 3) -> None:
    """Arrowheads along ``path`` at ``count`` evenly spaced arc lengths."""
    from matplotlib.patches import FancyArrowPatch

    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    total = float(seg.sum())
    if total <= 0:
        return
    cum = np.r_[0.0, np.cumsum(seg)]
    for s in (np.arange(count) + 0.5) * total / count:
        j = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1))
        while seg[j] <= 0:
            j -= 1
        u = (path[j + 1] - path[j]) / seg[j]
        at = path[j] + u * (s - cum[j])
        eps = 1e-3 * total
        ax.add_patch(
            FancyArrowPatch(
                tuple(at - u * eps),
                tuple(at + u * eps),
                arrowstyle="-|>",
                mutation_scale=13,
                color=colour,
                lw=0,
                zorder=zorder,
            )
        )


def data_per_point(ax) -> float:
    """Data units a typographic point spans on ``ax`` (equal aspect; from its current limits
    and size, so call it after setting them)."""
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    pos = ax.get_position()
    w_in, h_in = ax.figure.get_size_inches()
    return max(abs(x1 - x0) / (pos.width * w_in * 72), abs(y1 - y0) / (pos.height * h_in * 72))


def place_labels(
    polygons,
    names,
    avoid_points,
    avoid_lines,
    unit: float,
    blocked=None,
    fontsize: float = 9.0,
    inner=None,
) -> list:
    """One label point per polygon, for a label ``names[i]`` of ``fontsize`` points (``unit``:
    data units a point): its box inside the polygon (out of ``blocked``) if it can be, clear
    of ``avoid_points`` (markers, the most important) and ``avoid_lines`` (paths), near the
    polygon's middle.  ``inner``: per polygon, what else its label keeps off (the regions
    nested in it), or None."""
    pts = np.asarray(avoid_points, dtype=float).reshape(-1, 2)
    lines = [np.asarray(p) for p in avoid_lines if len(p) >= 2]
    mls = shapely.MultiLineString(lines) if lines else None
    r_mark, r_line = 8.0 * unit, 3.0 * unit  # a marker's reach (ring offsets included), a line's
    out: list[np.ndarray] = []
    placed: list[Any] = []  # the label boxes placed so far (shapely) are avoided too
    for i, (poly, name) in enumerate(zip(polygons, names, strict=True)):
        hx = 0.5 * max(1, len(name)) * 0.62 * fontsize * unit + 1.5 * unit
        hy = 0.5 * 1.15 * fontsize * unit + 1.0 * unit
        rep = poly.representative_point()
        x0, y0, x1, y1 = poly.bounds
        size = max(x1 - x0, y1 - y0, 1e-12)
        gx, gy = np.meshgrid(np.linspace(x0, x1, 17), np.linspace(y0, y1, 17))
        cand = np.c_[gx.ravel(), gy.ravel()]
        cand = cand[shapely.contains_xy(poly, cand[:, 0], cand[:, 1])]
        cand = np.vstack([[rep.x, rep.y], cand])
        boxes = shapely.box(cand[:, 0] - hx, cand[:, 1] - hy, cand[:, 0] + hx, cand[:, 1] + hy)
        room = poly if blocked is None else poly.difference(blocked)
        if inner is not None and inner[i] is not None:
            room = room.difference(inner[i])
        inside = shapely.area(shapely.intersection(boxes, room)) / (4 * hx * hy)
        score = 2.0 * inside - 0.6 * np.linalg.norm(cand - [rep.x, rep.y], axis=1) / size
        if len(pts):
            dx = np.maximum(np.abs(pts[None, :, 0] - cand[:, None, 0]) - hx, 0.0)
            dy = np.maximum(np.abs(pts[None, :, 1] - cand[:, None, 1]) - hy, 0.0)
            d = np.min(np.hypot(dx, dy), axis=1)
            score += 3.0 * np.minimum(d, r_mark) / r_mark
        if mls is not None:
            d = shapely.distance(boxes, mls)
            score += np.minimum(d, r_line) / r_line
        if placed:
            taken = shapely.union_all(placed)
            score -= 4.0 * shapely.area(shapely.intersection(boxes, taken)) / (4 * hx * hy)
        best = int(np.argmax(score))
        placed.append(boxes[best])
        out.append(cand[best])
    return out


def marker_legend(
    ax, robot_handles, *, ends: bool, cycles: bool, starts_only: bool = False, extra=()
):
    """The legend beside the axes: robots (when named) and what the markers mean, then the
    ``extra`` entries (low obstacles).  A tuple handle shows its parts side by side."""
    from matplotlib.legend_handler import HandlerTuple
    from matplotlib.lines import Line2D

    handles = list(robot_handles)
    grey = "#333333"
    handles.append(
        Line2D([], [], ls="none", marker="o", mfc="none", mew=2, ms=7, color=grey, label="start")
    )
    if ends:
        handles.append(
            Line2D([], [], ls="none", marker="x", mew=2.2, ms=8, color=grey, label="end (stops)")
        )
    if cycles:
        handles.append(Line2D([], [], ls="--", lw=1.6, color=grey, label="cycle (repeats)"))
        handles.append(
            Line2D(
                [],
                [],
                ls="none",
                marker="D",
                mfc="none",
                mew=1.6,
                ms=6,
                color=grey,
                label="cycle start",
            )
        )
    if starts_only:
        handles.append(Line2D([], [], ls="none", label="no plan: starts only"))
    handles.extend(extra)
    return ax.legend(
        handles=handles,
        labels=[h.get_label() for h in handles],
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        fontsize=8,
        frameon=False,
        handler_map={tuple: HandlerTuple(ndivide=None, pad=0.0)},
    )


def _colour_bar(ax, colours) -> None:
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import BoundaryNorm, ListedColormap

    n = len(colours)
    norm = BoundaryNorm(np.arange(n + 1) - 0.5, n)
    cax = ax.inset_axes([1.03, 0.0, 0.035, 0.45])
    bar = ax.figure.colorbar(ScalarMappable(norm=norm, cmap=ListedColormap(colours)), cax=cax)
    step = max(1, int(math.ceil(n / 8)))
    bar.set_ticks(list(range(0, n, step)))
    bar.set_label("robot id", fontsize=8)
    bar.ax.tick_params(labelsize=7)


def draw_plan(
    ax: Any,
    scenario: Any,
    decomposition: Any = None,
    paths: Sequence[np.ndarray] | None = None,
    title: str | None = None,
    *,
    cycles: Sequence[np.ndarray] | None = None,
    starts: bool = False,
    legend: bool = True,
    wrap: int = 110,
    avoid: tuple[Sequence[Any], Sequence[Any]] | None = None,
) -> None:
    """Draw a scenario and a plan on a matplotlib axes.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    scenario : PlanarScenario
        The workspace, obstacles and regions (their names placed clear of the plan).
    decomposition : optional
        Its cells are drawn as light lines.
    paths : sequence of numpy.ndarray, optional
        One ``(T, 2)`` path per robot, with start (``o``) and end (``x``) markers.
    title : str, optional
        Wrapped at ``wrap`` characters.
    cycles : sequence of numpy.ndarray, optional
        A lasso plan's suffix cycle per robot (one period, starting where its path ends),
        dashed with arrows.
    starts : bool
        Without paths, mark the scenario's starts.
    legend : bool
        The marker legend (and robot names or colour bar) beside the axes.
    avoid : (points, polylines), optional
        What the caller draws itself, kept clear of the region names.

    Raises
    ------
    InputError
        If ``cycles`` and ``paths`` have different lengths.
    """
    _draw_scenario(ax, scenario, decomposition)
    tol = 0.012 * float(scenario.scale)
    marks: list[np.ndarray] = []
    lines: list[np.ndarray] = []
    extra = low_obstacle_handles(scenario)
    first: np.ndarray | None = None
    style: TeamStyle | None = None
    if paths is not None:
        paths = [np.asarray(p, dtype=float) for p in paths]
        if cycles is not None:
            cycles = [np.asarray(c, dtype=float) for c in cycles]
            if len(cycles) != len(paths):
                raise InputError(f"{len(cycles)} cycles for {len(paths)} paths", field="cycles")
        style = team_style(scenario, len(paths))
        _draw_paths(ax, paths, cycles, tol, legend, marks, lines, style, extra)
        first = np.array([p[0] for p in paths]).reshape(-1, 2)
    elif starts and scenario.n_robots:
        first = np.asarray(scenario.robots, dtype=float)
        style = team_style(scenario, len(first))
        _draw_starts(ax, first, tol, legend, marks, style, extra)
    elif legend and extra:
        ax.legend(
            handles=extra, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False
        )
    if avoid is not None:
        marks.extend(np.asarray(p, dtype=float) for p in avoid[0])
        lines.extend(np.asarray(q, dtype=float) for q in avoid[1])
    if first is not None and style is not None and style.named and len(first) <= LABEL_ROBOTS:
        _set_limits(ax, scenario)
        for _, box in name_labels(ax, style, first, tol, marks, lines):
            marks.extend(_box_points(box, 4.0 * data_per_point(ax)))
    _draw_region_names(ax, scenario, marks, lines)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    if title:
        ax.set_title(textwrap.fill(title, wrap), fontsize=9)


def _draw_scenario(ax: Any, scenario: Any, decomposition: Any) -> None:
    """Workspace, cell edges, regions and obstacles."""
    _polygon_patches(ax, scenario.workspace, facecolor="white", edgecolor="black", lw=1.2, zorder=0)
    if decomposition is not None:
        for cell in decomposition.cells:
            xy = np.asarray(cell.exterior.coords)
            ax.plot(xy[:, 0], xy[:, 1], color="#c8c8c8", lw=0.5, zorder=1)
    for i, poly in enumerate(scenario.region_polygons):
        colour = REGION_COLOURS[i % len(REGION_COLOURS)]
        _polygon_patches(ax, poly, facecolor=colour, alpha=0.25, edgecolor=colour, lw=1.0, zorder=2)
    for obs in scenario.obstacles:
        _polygon_patches(ax, obs, facecolor="#505050", edgecolor="black", lw=0.8, zorder=3)
    hatches = _low_hatches(scenario)
    for low in getattr(scenario, "low_obstacles", ()):
        _polygon_patches(
            ax,
            low.polygon,
            facecolor=LOW_FACE,
            edgecolor=LOW_EDGE,
            hatch=hatches[low.blocks],
            lw=0.8,
            zorder=3,
        )


def _draw_paths(
    ax: Any,
    paths: list[np.ndarray],
    cycles: list[np.ndarray] | None,
    tol: float,
    legend: bool,
    marks: list[np.ndarray],
    lines: list[np.ndarray],
    style: TeamStyle,
    extra: list[Any],
) -> None:
    """The robots' paths (and cycles) with their markers and legend (``extra`` entries last);
    what was drawn is added to ``marks`` (points) and ``lines`` (polylines)."""
    colours = style.colours
    handles = []
    for r, p in enumerate(paths):
        (h,) = ax.plot(
            p[:, 0], p[:, 1], "-", color=colours[r], lw=1.8, zorder=4, label=f"robot {r}"
        )
        handles.append(h)
        lines.append(p)
        if cycles is not None and len(cycles[r]) >= 2:
            c = cycles[r]
            ax.plot(c[:, 0], c[:, 1], ls=(0, (4, 2)), color=colours[r], lw=1.6, zorder=4)
            _arrows(ax, c, colours[r], 4.3)
            lines.append(c)
    first = np.array([p[0] for p in paths])
    draw_markers(ax, first, colours, "o", tol, ms=7, mfc="none", mew=2)
    marks.extend(first)
    if cycles is None:
        last = np.array([p[-1] for p in paths])
        draw_markers(ax, last, colours, "x", tol, ms=8, mew=2.2)
    else:
        last = np.array([c[0] for c in cycles])
        draw_markers(ax, last, colours, "D", tol, ms=6, mfc="none", mew=1.6)
    marks.extend(last)
    if legend:
        many = len(paths) > LEGEND_ROBOTS and not style.named
        if style.named:
            handles = team_handles(style)
        marker_legend(
            ax,
            [] if many else handles,
            ends=cycles is None,
            cycles=cycles is not None,
            extra=extra,
        )
        if many:
            _colour_bar(ax, colours)


def _draw_starts(
    ax: Any,
    first: np.ndarray,
    tol: float,
    legend: bool,
    marks: list[np.ndarray],
    style: TeamStyle,
    extra: list[Any],
) -> None:
    """The robots' start markers (no plan), added to ``marks``, and their legend."""
    colours = style.colours
    draw_markers(ax, first, colours, "o", tol, ms=7, mfc="none", mew=2)
    marks.extend(first)
    if legend:
        from matplotlib.lines import Line2D

        named = [
            Line2D(
                [], [], ls="none", marker="o", mfc="none", mew=2, ms=7, color=c, label=f"robot {r}"
            )
            for r, c in enumerate(colours)
        ]
        many = len(first) > LEGEND_ROBOTS and not style.named
        if style.named:
            named = team_handles(style, marker="o")
        marker_legend(
            ax, [] if many else named, ends=False, cycles=False, starts_only=True, extra=extra
        )
        if many:
            _colour_bar(ax, colours)


def _draw_region_names(
    ax: Any, scenario: Any, marks: list[np.ndarray], lines: list[np.ndarray]
) -> None:
    """Fix the axes' limits, then write the region names clear of ``marks`` and ``lines``
    (and off the obstacles, low ones included, and the regions nested in them)."""
    solid = [*scenario.obstacles, *(o.polygon for o in getattr(scenario, "low_obstacles", ()))]
    blocked = shapely.union_all(solid) if solid else None
    _set_limits(ax, scenario)
    spots = place_labels(
        scenario.region_polygons,
        scenario.region_names,
        marks,
        lines,
        data_per_point(ax),
        blocked,
        inner=_nested(scenario.region_polygons),
    )
    for i, (name, at) in enumerate(zip(scenario.region_names, spots, strict=True)):
        ax.text(
            at[0],
            at[1],
            name,
            ha="center",
            va="center",
            fontsize=9,
            fontweight="bold",
            color=REGION_COLOURS[i % len(REGION_COLOURS)],
            zorder=4.8,  # over paths and markers, under any legend (5)
            path_effects=halo(),
        )


def _nested(polygons: Sequence[Any]) -> list[Any] | None:
    """Per polygon, the union of the others that lie inside it (None: no polygon has any)."""
    out: list[Any] = []
    for i, poly in enumerate(polygons):
        grown = poly.buffer(1e-9 * max(1.0, math.sqrt(poly.area)))
        inside = [q for j, q in enumerate(polygons) if j != i and grown.contains(q)]
        out.append(shapely.union_all(inside) if inside else None)
    return out if any(o is not None for o in out) else None


def _set_limits(ax: Any, scenario: Any) -> None:
    """The workspace's bounds with a small margin, equal aspect."""
    xmin, ymin, xmax, ymax = scenario.workspace.bounds
    pad = 0.02 * max(xmax - xmin, ymax - ymin)
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")


def _box_points(box: Any, step: float) -> list[np.ndarray]:
    """Points on a grid over ``box`` (at most ``step`` apart), for labels to keep clear of."""
    x0, y0, x1, y1 = box.bounds
    nx = max(2, int(math.ceil((x1 - x0) / step)) + 1)
    ny = max(2, int(math.ceil((y1 - y0) / step)) + 1)
    gx, gy = np.meshgrid(np.linspace(x0, x1, nx), np.linspace(y0, y1, ny))
    return list(np.c_[gx.ravel(), gy.ravel()])


def figure_plan(
    scenario,
    decomposition=None,
    paths: Sequence[np.ndarray] | None = None,
    title: str | None = None,
    *,
    cycles: Sequence[np.ndarray] | None = None,
):
    """The figure :func:`plot_plan` writes (a :class:`matplotlib.figure.Figure`, no pyplot)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=figure_size(scenario, 9.0, 0.85))
    ax = fig.add_subplot()
    draw_plan(ax, scenario, decomposition, paths, title, cycles=cycles, starts=True)
    fig.tight_layout()
    return fig


def plot_plan(
    target: str | os.PathLike[str],
    scenario,
    decomposition=None,
    paths: Sequence[np.ndarray] | None = None,
    title: str | None = None,
    *,
    cycles: Sequence[np.ndarray] | None = None,
) -> None:
    """Write a picture of a 2D scenario and plan (see :func:`draw_plan`).

    Parameters
    ----------
    target : path
        ``.png``, ``.svg`` or ``.pdf``: the format follows the extension (written atomically).
    scenario : PlanarScenario
        The workspace, obstacles and regions.
    decomposition : optional
        Its cells are drawn as light lines.
    paths : sequence of numpy.ndarray, optional
        One ``(T, 2)`` path per robot; ``None`` (no plan): the robots' starts.
    title : str, optional
        Above the picture.
    cycles : sequence of numpy.ndarray, optional
        A lasso plan's suffix cycle per robot, drawn dashed with arrows after its prefix.

    Raises
    ------
    InputError
        If ``cycles`` and ``paths`` have different lengths.
    """
    save_figure(figure_plan(scenario, decomposition, paths, title, cycles=cycles), target, 130)


def figure_size(scenario, width: float, scale: float) -> tuple[float, float]:
    """A figure ``width`` inches wide whose height follows the workspace's aspect."""
    xmin, ymin, xmax, ymax = scenario.workspace.bounds
    aspect = (ymax - ymin) / max(xmax - xmin, 1e-12)
    return width, max(3.0, min(9.0, width * aspect * scale + 0.8))


def save_figure(fig, target, dpi: int) -> None:
    """Write ``fig`` to ``target`` atomically, in the format its extension names."""
    with atomic_path(target) as tmp:
        fig.savefig(tmp, dpi=dpi, format=str(target).rsplit(".", 1)[-1].lower())
