"""Pictures of 3D scenarios, plans and flights (matplotlib's mplot3d, Agg; written atomically).

Three views side by side: the 3D axes, a top view (x-y) and a side view (x-z), each with the
obstacles (grey), the regions (coloured, named), the planned paths (start ``o``, end ``x``; a
lasso's cycle dashed from its start ``D``), the flown trajectories (thin) and, without paths,
the robots' starts.  One legend beneath the views names the robots and the markers.  A team
with names or types is coloured by type (one colour family a type), its starts labelled with
the robots' names, and the legend has one entry a type (see
:func:`~petriplan.viz.plot2d.team_style`).
"""

from __future__ import annotations

import os
import textwrap
from collections.abc import Sequence
from typing import Any

import numpy as np

from petriplan.errors import InputError
from petriplan.viz.plot2d import (
    LABEL_ROBOTS,
    LEGEND_ROBOTS,
    REGION_COLOURS,
    TeamStyle,
    darker,
    data_per_point,
    draw_markers,
    halo,
    name_labels,
    place_labels,
    robot_colours,
    save_figure,
    team_handles,
    team_style,
)

__all__ = ["plot_plan_3d", "figure_plan_3d", "draw_prism"]


def draw_prism(ax, prism, colour, alpha, edge=None, lw=0.5):
    """Draw a vertical prism as its side faces, floor and roof."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    xy = np.asarray(prism.footprint.exterior.coords)[:-1]
    lo = np.c_[xy, np.full(len(xy), prism.zmin)]
    hi = np.c_[xy, np.full(len(xy), prism.zmax)]
    faces = [lo, hi]
    for i in range(len(xy)):
        j = (i + 1) % len(xy)
        faces.append(np.array([lo[i], lo[j], hi[j], hi[i]]))
    ax.add_collection3d(
        Poly3DCollection(
            faces, facecolor=colour, alpha=alpha, edgecolor=edge or colour, linewidths=lw
        )
    )


def _flat(
    ax, scenario, axes: tuple[int, int], paths, cycles, flown, starts, colours, style=None
) -> None:
    """A projection of the scene on coordinates ``axes`` ((0, 1): top view, (0, 2): side);
    a named team's ``style`` labels the starts with the names."""
    from matplotlib.patches import Polygon as MplPolygon
    from matplotlib.patches import Rectangle

    i, j = axes
    top = axes == (0, 1)
    lo, hi = np.array(scenario.workspace.bounds[:3]), np.array(scenario.workspace.bounds[3:])

    def shape(prism, **kw):
        if top:
            ax.add_patch(MplPolygon(np.asarray(prism.footprint.exterior.coords), **kw))
        else:
            b = prism.bounds
            ax.add_patch(Rectangle((b[i], b[j]), b[i + 3] - b[i], b[j + 3] - b[j], **kw))

    ax.add_patch(
        Rectangle((lo[i], lo[j]), hi[i] - lo[i], hi[j] - lo[j], fill=False, ec="black", lw=1.0)
    )
    for obs in scenario.obstacles:
        shape(obs, facecolor="#707070", alpha=0.45, edgecolor="#404040", lw=0.6, zorder=2)
    for r, reg in enumerate(scenario.region_prisms):
        c = REGION_COLOURS[r % len(REGION_COLOURS)]
        shape(reg, facecolor=c, alpha=0.22, edgecolor=c, lw=1.0, zorder=1)
    marks, lines = [], []
    first = None
    tol = 0.012 * float(np.max(hi - lo))
    if paths is not None:
        for r, p in enumerate(paths):
            ax.plot(p[:, i], p[:, j], "-", color=colours[r], lw=1.6, zorder=4)
            lines.append(p[:, [i, j]])
            if cycles is not None and len(cycles[r]) >= 2:
                c = cycles[r]
                ax.plot(c[:, i], c[:, j], ls=(0, (4, 2)), color=colours[r], lw=1.4, zorder=4)
                lines.append(c[:, [i, j]])
        first = np.array([p[0, [i, j]] for p in paths])
        draw_markers(ax, first, colours, "o", tol, ms=6, mfc="none", mew=1.6)
        if cycles is None:
            last = np.array([p[-1, [i, j]] for p in paths])
            draw_markers(ax, last, colours, "x", tol, ms=7, mew=1.8)
        else:
            last = np.array([c[0, [i, j]] for c in cycles])
            draw_markers(ax, last, colours, "D", tol, ms=5, mfc="none", mew=1.4)
        marks = [*first, *last]
    elif starts is not None:
        first = starts[:, [i, j]]
        draw_markers(ax, first, colours, "o", tol, ms=6, mfc="none", mew=1.6)
        marks = list(first)
    for r, traj in enumerate(flown or ()):
        q = np.asarray(traj)
        ax.plot(q[:, i], q[:, j], "-", color=colours[r % len(colours)], lw=0.7, alpha=0.8, zorder=3)
    pad = 0.02 * float(np.max(hi - lo))
    ax.set_xlim(lo[i] - pad, hi[i] + pad)
    ax.set_ylim(lo[j] - pad, hi[j] + pad)
    ax.set_aspect("equal")
    if style is not None and first is not None and len(first) <= LABEL_ROBOTS:
        unit = data_per_point(ax)
        for _, box in name_labels(ax, style, first, tol, marks, lines, fontsize=7):
            x0, y0, x1, y1 = box.bounds
            g = np.meshgrid(np.arange(x0, x1 + 4 * unit, 4 * unit), np.arange(y0, y1, 4 * unit))
            marks.extend(np.c_[g[0].ravel(), g[1].ravel()])
    if top:
        import shapely

        blocked = shapely.union_all([o.footprint for o in scenario.obstacles])
        spots = place_labels(
            [reg.footprint for reg in scenario.region_prisms],
            scenario.region_names,
            marks,
            lines,
            data_per_point(ax),
            blocked if not blocked.is_empty else None,
            fontsize=8,
        )
    else:  # above the box, at its middle
        spots = [
            ((reg.bounds[i] + reg.bounds[i + 3]) / 2, reg.zmax) for reg in scenario.region_prisms
        ]
    for r, (name, at) in enumerate(zip(scenario.region_names, spots, strict=True)):
        ax.text(
            at[0],
            at[1],
            name,
            ha="center",
            va="center" if top else "bottom",
            fontsize=8,
            fontweight="bold",
            color=REGION_COLOURS[r % len(REGION_COLOURS)],
            zorder=8,
            path_effects=halo(2.5),
        )
    ax.set_xlabel("x [m]", fontsize=8)
    ax.set_ylabel("y [m]" if top else "z [m]", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title("top view (x-y)" if top else "side view (x-z)", fontsize=9)


def figure_plan_3d(
    scenario: Any,
    paths: Sequence[np.ndarray] | None = None,
    title: str | None = None,
    flown: Sequence[np.ndarray] | None = None,
    *,
    cycles: Sequence[np.ndarray] | None = None,
) -> Any:
    """The figure :func:`plot_plan_3d` writes: the 3D axes, a top and a side view.

    Parameters
    ----------
    scenario : SpatialScenario
        Workspace box, obstacle and region prisms, robot starts.
    paths : sequence of numpy.ndarray, optional
        One ``(T, 3)`` planned path per robot; ``None`` draws the starts only.
    title : str, optional
        The figure's title.
    flown : sequence of numpy.ndarray, optional
        Flown ``(T, 3)`` trajectories, drawn thin.
    cycles : sequence of numpy.ndarray, optional
        A lasso plan's suffix cycle per robot, dashed.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (no pyplot).

    Raises
    ------
    InputError
        If ``cycles`` and ``paths`` have different lengths.
    """
    from matplotlib.figure import Figure
    from matplotlib.gridspec import GridSpec

    starts: np.ndarray | None = None
    if paths is not None:
        paths = [np.asarray(p, dtype=float) for p in paths]
        if cycles is not None:
            cycles = [np.asarray(c, dtype=float) for c in cycles]
            if len(cycles) != len(paths):
                raise InputError(f"{len(cycles)} cycles for {len(paths)} paths", field="cycles")
        n = len(paths)
    else:
        cycles = None
        starts = np.asarray(scenario.robots, dtype=float).reshape(-1, 3)
        n = len(starts)
    team = team_style(scenario, n)
    style = team if team.named and len(flown or ()) <= n else None
    colours = team.colours if style is not None else robot_colours(max(n, len(flown or ())))
    fig = Figure(figsize=(14.0, 7.2))
    gs = GridSpec(2, 2, figure=fig, width_ratios=(1.45, 1.0), height_ratios=(1.0, 1.0))
    ax3 = fig.add_subplot(gs[:, 0], projection="3d")
    _draw_3d(ax3, scenario, paths, cycles, flown, starts, colours)
    if style is not None:
        first = starts if paths is None else np.array([p[0] for p in paths])
        _names_3d(ax3, scenario, style, np.asarray(first, dtype=float).reshape(-1, 3))
    views = ((0, 1), gs[0, 1]), ((0, 2), gs[1, 1])
    for axes, spot in views:
        ax = fig.add_subplot(spot)
        _flat(ax, scenario, axes, paths, cycles, flown, starts, colours, style)
    handles = _legend_handles(n, colours, paths is not None, cycles is not None, bool(flown), style)
    from matplotlib.legend_handler import HandlerTuple

    fig.legend(
        handles=handles,
        labels=[h.get_label() for h in handles],
        loc="lower center",
        ncol=min(len(handles), 8),
        fontsize=8,
        frameon=False,
        handler_map={tuple: HandlerTuple(ndivide=None, pad=0.0)},
    )
    if title:
        fig.suptitle(textwrap.fill(title, 150), fontsize=10)
    fig.subplots_adjust(left=0.02, right=0.98, bottom=0.1, top=0.92, wspace=0.12, hspace=0.3)
    return fig


def _draw_3d(
    ax: Any,
    scenario: Any,
    paths: list[np.ndarray] | None,
    cycles: list[np.ndarray] | None,
    flown: Sequence[np.ndarray] | None,
    starts: np.ndarray | None,
    colours: list[Any],
) -> None:
    """The 3D view: prisms with region names, paths and cycles, starts, flown lines."""
    for obs in scenario.obstacles:
        draw_prism(ax, obs, "#707070", 0.25, edge="#404040")
    for i, (name, reg) in enumerate(
        zip(scenario.region_names, scenario.region_prisms, strict=True)
    ):
        colour = REGION_COLOURS[i % len(REGION_COLOURS)]
        draw_prism(ax, reg, colour, 0.18)
        c = reg.centroid
        ax.text(
            c[0],
            c[1],
            reg.zmax,
            name,
            color=colour,
            fontsize=10,
            fontweight="bold",
            path_effects=halo(2.5),
        )
    for r, p in enumerate(paths or ()):
        ax.plot(p[:, 0], p[:, 1], p[:, 2], "-", color=colours[r], lw=1.8)
        ax.scatter(*p[0], marker="o", s=40, facecolors="none", edgecolors=[colours[r]])
        if cycles is None:
            ax.scatter(*p[-1], marker="x", s=50, color=colours[r])
        elif len(cycles[r]) >= 2:
            c = cycles[r]
            ax.plot(c[:, 0], c[:, 1], c[:, 2], ls=(0, (4, 2)), color=colours[r], lw=1.5)
            ax.scatter(*c[0], marker="D", s=30, facecolors="none", edgecolors=[colours[r]])
    if starts is not None and len(starts):
        ax.scatter(
            starts[:, 0],
            starts[:, 1],
            starts[:, 2],
            marker="o",
            s=40,
            facecolors="none",
            edgecolors=colours[: len(starts)],
        )
    for r, traj in enumerate(flown or ()):
        q = np.asarray(traj)
        ax.plot(q[:, 0], q[:, 1], q[:, 2], "-", color=colours[r], lw=0.7, alpha=0.8)
    x0, y0, z0, x1, y1, z1 = scenario.workspace.bounds
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_zlim(z0, z1)
    ax.set_box_aspect((x1 - x0, y1 - y0, z1 - z0))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.view_init(elev=28, azim=-60)


def _names_3d(ax: Any, scenario: Any, style: TeamStyle, first: np.ndarray) -> None:
    """The robots' names a little above their starts in the 3D view (robots starting
    together: one label of their names; up to :data:`LABEL_ROBOTS` robots)."""
    from petriplan.viz.plot2d import RING_MAX

    if len(first) > LABEL_ROBOTS:
        return
    lo, hi = np.array(scenario.workspace.bounds[:3]), np.array(scenario.workspace.bounds[3:])
    tol = 0.012 * float(np.max(hi - lo))
    lift = 0.04 * float(hi[2] - lo[2])
    done = np.zeros(len(first), dtype=bool)
    for r in range(len(first)):
        if done[r]:
            continue
        group = np.flatnonzero(~done & (np.linalg.norm(first - first[r], axis=1) <= tol))
        done[group] = True
        if len(group) > RING_MAX:
            continue
        colour = style.colours[r] if len(group) == 1 else "#222222"
        ax.text(
            first[r, 0],
            first[r, 1],
            first[r, 2] + lift,
            ", ".join(style.names[i] for i in group),
            color=darker(colour) if len(group) == 1 else colour,
            fontsize=8,
            fontweight="bold",
            path_effects=halo(2.5),
        )


def _legend_handles(
    n: int,
    colours: list[Any],
    planned: bool,
    cycles: bool,
    flown: bool,
    style: TeamStyle | None = None,
) -> list[Any]:
    """The legend beneath the views: the drones (up to :data:`LEGEND_ROBOTS`; a named team's
    types), the markers."""
    from matplotlib.lines import Line2D

    grey = "#333333"
    handles = []
    if style is not None:
        handles = team_handles(style, lw=1.8) if planned else team_handles(style, marker="o")
    elif n <= LEGEND_ROBOTS:
        handles = [Line2D([], [], color=colours[r], lw=1.8, label=f"drone {r}") for r in range(n)]
    handles.append(
        Line2D([], [], ls="none", marker="o", mfc="none", mew=1.6, color=grey, label="start")
    )
    if planned and not cycles:
        handles.append(
            Line2D([], [], ls="none", marker="x", mew=1.8, color=grey, label="end (stops)")
        )
    if cycles:
        handles.append(Line2D([], [], ls="--", color=grey, label="cycle (repeats)"))
        handles.append(
            Line2D([], [], ls="none", marker="D", mfc="none", color=grey, label="cycle start")
        )
    if flown:
        handles.append(Line2D([], [], color=grey, lw=0.7, label="flown"))
    if not planned:
        handles.append(Line2D([], [], ls="none", label="no plan: starts only"))
    return handles


def plot_plan_3d(
    target: str | os.PathLike[str],
    scenario,
    paths: Sequence[np.ndarray] | None = None,
    title: str | None = None,
    flown: Sequence[np.ndarray] | None = None,
    *,
    cycles: Sequence[np.ndarray] | None = None,
) -> None:
    """Write the 3D, top and side views of a 3D scenario, plan and flight.

    Obstacles are grey, regions coloured and named, planned paths marked (start 'o', end
    'x'), a lasso's ``cycles`` dashed, flown trajectories thin.  The arguments are those of
    :func:`figure_plan_3d`, after ``target`` (``.png``, ``.svg`` or ``.pdf``, written
    atomically).

    Raises
    ------
    InputError
        If ``cycles`` and ``paths`` have different lengths.
    """
    save_figure(figure_plan_3d(scenario, paths, title, flown, cycles=cycles), target, 120)
