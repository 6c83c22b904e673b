"""Pictures of 3D scenarios, plans and flights (matplotlib's mplot3d, Agg; written atomically)."""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np

from petriplan.viz.plot2d import REGION_COLOURS, save_figure

__all__ = ["plot_plan_3d", "draw_prism"]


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


def plot_plan_3d(
    target: str | os.PathLike[str],
    scenario,
    paths: Sequence[np.ndarray] | None = None,
    title: str | None = None,
    flown: Sequence[np.ndarray] | None = None,
) -> None:
    """Workspace, obstacles (grey), regions (coloured, named), planned paths (start 'o', end
    'x') and, when given, flown trajectories (thin lines)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(9, 7))
    ax = fig.add_subplot(projection="3d")
    try:
        for obs in scenario.obstacles:
            draw_prism(ax, obs, "#707070", 0.25, edge="#404040")
        for i, (name, reg) in enumerate(
            zip(scenario.region_names, scenario.region_prisms, strict=True)
        ):
            colour = REGION_COLOURS[i % len(REGION_COLOURS)]
            draw_prism(ax, reg, colour, 0.18)
            c = reg.centroid
            ax.text(c[0], c[1], reg.zmax, name, color=colour, fontsize=10, fontweight="bold")
        cmap = plt.get_cmap("tab10")
        for r, path in enumerate(paths or ()):
            p = np.asarray(path)
            colour = cmap(r % 10)
            ax.plot(p[:, 0], p[:, 1], p[:, 2], "-", color=colour, lw=1.8, label=f"drone {r}")
            ax.scatter(*p[0], marker="o", s=40, facecolors="none", edgecolors=[colour])
            ax.scatter(*p[-1], marker="x", s=50, color=colour)
        for r, traj in enumerate(flown or ()):
            q = np.asarray(traj)
            ax.plot(q[:, 0], q[:, 1], q[:, 2], "-", color=cmap(r % 10), lw=0.7, alpha=0.8)
        x0, y0, z0, x1, y1, z1 = scenario.workspace.bounds
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_zlim(z0, z1)
        ax.set_box_aspect((x1 - x0, y1 - y0, z1 - z0))
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        ax.view_init(elev=28, azim=-60)
        if paths:
            ax.legend(loc="upper left", fontsize=8, frameon=False)
        if title:
            import textwrap

            ax.set_title(textwrap.fill(title, 90), fontsize=9)
        save_figure(fig, target, 120)
    finally:
        plt.close(fig)
