"""Pictures of 2D scenarios and plans (matplotlib, Agg; written atomically).

As in the seed's Figure 1: the workspace, obstacles, regions with their names, the cell edges in
a light line, and each robot's path with its start marked ``o`` and its end ``x``.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np
import shapely

from petriplan.io.atomic import atomic_path

__all__ = ["plot_plan", "draw_plan", "save_figure", "REGION_COLOURS"]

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


def _polygon_patches(ax, geom, **kw):
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MplPath

    for poly in shapely.get_parts(geom):
        if poly.is_empty or poly.geom_type != "Polygon":
            continue
        verts, codes = [], []
        for ring in [poly.exterior, *poly.interiors]:
            xy = np.asarray(ring.coords)
            verts.extend(xy)
            codes.extend([MplPath.MOVETO] + [MplPath.LINETO] * (len(xy) - 2) + [MplPath.CLOSEPOLY])
        ax.add_patch(PathPatch(MplPath(verts, codes), **kw))


def draw_plan(
    ax, scenario, decomposition=None, paths: Sequence[np.ndarray] | None = None, title=None
):
    """Draw on a matplotlib ``ax``."""
    _polygon_patches(ax, scenario.workspace, facecolor="white", edgecolor="black", lw=1.2, zorder=0)
    if decomposition is not None:
        for cell in decomposition.cells:
            xy = np.asarray(cell.exterior.coords)
            ax.plot(xy[:, 0], xy[:, 1], color="#c8c8c8", lw=0.5, zorder=1)
    for i, (name, poly) in enumerate(
        zip(scenario.region_names, scenario.region_polygons, strict=True)
    ):
        colour = REGION_COLOURS[i % len(REGION_COLOURS)]
        _polygon_patches(ax, poly, facecolor=colour, alpha=0.25, edgecolor=colour, lw=1.0, zorder=2)
        p = poly.representative_point()
        ax.text(
            p.x,
            p.y,
            name,
            ha="center",
            va="center",
            fontsize=9,
            fontweight="bold",
            color=colour,
            zorder=6,
        )
    for obs in scenario.obstacles:
        _polygon_patches(ax, obs, facecolor="#505050", edgecolor="black", lw=0.8, zorder=3)
    if paths is not None:
        import matplotlib.pyplot as plt

        cmap = plt.get_cmap("tab10")
        for r, path in enumerate(paths):
            p = np.asarray(path)
            colour = cmap(r % 10)
            ax.plot(p[:, 0], p[:, 1], "-", color=colour, lw=1.8, zorder=4, label=f"robot {r}")
            ax.plot(p[0, 0], p[0, 1], "o", color=colour, ms=7, mfc="none", mew=2, zorder=5)
            ax.plot(p[-1, 0], p[-1, 1], "x", color=colour, ms=8, mew=2.2, zorder=5)
        if len(paths) <= 12:
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    xmin, ymin, xmax, ymax = scenario.workspace.bounds
    pad = 0.02 * max(xmax - xmin, ymax - ymin)
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    if title:
        import textwrap

        ax.set_title(textwrap.fill(title, 110), fontsize=9)


def plot_plan(
    target: str | os.PathLike[str],
    scenario,
    decomposition=None,
    paths: Sequence[np.ndarray] | None = None,
    title: str | None = None,
) -> None:
    """Write a picture (``.png``, ``.svg`` or ``.pdf``, by the file's extension)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=figure_size(scenario, 9.0, 0.85))
    try:
        draw_plan(ax, scenario, decomposition, paths, title)
        fig.tight_layout()
        save_figure(fig, target, 130)
    finally:
        plt.close(fig)


def figure_size(scenario, width: float, scale: float) -> tuple[float, float]:
    """A figure ``width`` inches wide whose height follows the workspace's aspect."""
    xmin, ymin, xmax, ymax = scenario.workspace.bounds
    aspect = (ymax - ymin) / max(xmax - xmin, 1e-12)
    return width, max(3.0, min(9.0, width * aspect * scale + 0.8))


def save_figure(fig, target, dpi: int) -> None:
    """Write ``fig`` to ``target`` atomically, in the format its extension names."""
    with atomic_path(target) as tmp:
        fig.savefig(tmp, dpi=dpi, format=str(target).rsplit(".", 1)[-1].lower())
