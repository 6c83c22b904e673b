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
* a lasso plan's suffix cycle (``cycles=``, one array per robot) is dashed, with arrows.
"""

from __future__ import annotations

import math
import os
import textwrap
from collections.abc import Sequence
from typing import Any

import numpy as np
import shapely

from petriplan.errors import InputError
from petriplan.files.atomic import atomic_path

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
) -> list:
    """One label point per polygon, for a label ``names[i]`` of ``fontsize`` points (``unit``:
    data units a point): its box inside the polygon (out of ``blocked``) if it can be, clear
    of ``avoid_points`` (markers, the most important) and ``avoid_lines`` (paths), near the
    polygon's middle."""
    pts = np.asarray(avoid_points, dtype=float).reshape(-1, 2)
    lines = [np.asarray(p) for p in avoid_lines if len(p) >= 2]
    mls = shapely.MultiLineString(lines) if lines else None
    r_mark, r_line = 8.0 * unit, 3.0 * unit  # a marker's reach (ring offsets included), a line's
    out: list[np.ndarray] = []
    placed: list[Any] = []  # the label boxes placed so far (shapely) are avoided too
    for poly, name in zip(polygons, names, strict=True):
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


def marker_legend(ax, robot_handles, *, ends: bool, cycles: bool, starts_only: bool = False):
    """The legend beside the axes: robots (when named) and what the markers mean."""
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
    return ax.legend(
        handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False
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
    if paths is not None:
        paths = [np.asarray(p, dtype=float) for p in paths]
        if cycles is not None:
            cycles = [np.asarray(c, dtype=float) for c in cycles]
            if len(cycles) != len(paths):
                raise InputError(f"{len(cycles)} cycles for {len(paths)} paths", field="cycles")
        _draw_paths(ax, paths, cycles, tol, legend, marks, lines)
    elif starts and scenario.n_robots:
        _draw_starts(ax, np.asarray(scenario.robots, dtype=float), tol, legend, marks)
    if avoid is not None:
        marks.extend(np.asarray(p, dtype=float) for p in avoid[0])
        lines.extend(np.asarray(q, dtype=float) for q in avoid[1])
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


def _draw_paths(
    ax: Any,
    paths: list[np.ndarray],
    cycles: list[np.ndarray] | None,
    tol: float,
    legend: bool,
    marks: list[np.ndarray],
    lines: list[np.ndarray],
) -> None:
    """The robots' paths (and cycles) with their markers and legend; what was drawn is
    added to ``marks`` (points) and ``lines`` (polylines)."""
    colours = robot_colours(len(paths))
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
        many = len(paths) > LEGEND_ROBOTS
        marker_legend(ax, [] if many else handles, ends=cycles is None, cycles=cycles is not None)
        if many:
            _colour_bar(ax, colours)


def _draw_starts(
    ax: Any, first: np.ndarray, tol: float, legend: bool, marks: list[np.ndarray]
) -> None:
    """The robots' start markers (no plan), added to ``marks``, and their legend."""
    colours = robot_colours(len(first))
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
        many = len(first) > LEGEND_ROBOTS
        marker_legend(ax, [] if many else named, ends=False, cycles=False, starts_only=True)
        if many:
            _colour_bar(ax, colours)


def _draw_region_names(
    ax: Any, scenario: Any, marks: list[np.ndarray], lines: list[np.ndarray]
) -> None:
    """Fix the axes' limits, then write the region names clear of ``marks`` and ``lines``."""
    blocked = shapely.union_all(list(scenario.obstacles)) if len(scenario.obstacles) else None
    xmin, ymin, xmax, ymax = scenario.workspace.bounds
    pad = 0.02 * max(xmax - xmin, ymax - ymin)
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")
    spots = place_labels(
        scenario.region_polygons, scenario.region_names, marks, lines, data_per_point(ax), blocked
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
