"""Pictures of robot models tracking their reference paths (matplotlib, Agg; written atomically).

The scenario as in :func:`~petriplan.viz.plot2d.draw_plan`, every reference path dashed, the
tracked motion solid with the robot's pose drawn as a small arrow at regular intervals.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np

from petriplan.viz.plot2d import draw_plan, figure_size, marker_legend, robot_colours, save_figure

__all__ = ["draw_tracking", "plot_tracking"]


def draw_tracking(ax, scenario, trackings: Sequence, decomposition=None, title=None, poses=12):
    refs = [np.asarray(tr.reference) for tr in trackings]
    ends = [p for ref in refs for p in (ref[0], ref[-1])]
    lines = [*refs, *(np.asarray(tr.state)[:, :2] for tr in trackings)]
    draw_plan(ax, scenario, decomposition, None, title, legend=False, avoid=(ends, lines))
    colours = robot_colours(len(trackings))
    xmin, ymin, xmax, ymax = scenario.workspace.bounds
    arrow = 0.025 * max(xmax - xmin, ymax - ymin)
    for r, tr in enumerate(trackings):
        colour = colours[r]
        ref = np.asarray(tr.reference)
        ax.plot(
            ref[:, 0],
            ref[:, 1],
            "--",
            color="black",
            lw=1.0,
            zorder=4,
            label="reference" if r == 0 else None,
        )
        st = tr.state
        ax.plot(
            st[:, 0],
            st[:, 1],
            "-",
            color=colour,
            lw=1.8,
            zorder=5,
            label=f"{tr.model.name} {r} ({tr.status.value}, max {tr.max_deviation_m:.2g} off)",
        )
        idx = np.unique(np.linspace(0, len(st) - 1, poses).astype(int))
        ax.quiver(
            st[idx, 0],
            st[idx, 1],
            arrow * np.cos(st[idx, 2]),
            arrow * np.sin(st[idx, 2]),
            color=colour,
            angles="xy",
            scale_units="xy",
            scale=1,
            width=0.004,
            zorder=6,
        )
        ax.plot(ref[0, 0], ref[0, 1], "o", color=colour, ms=7, mfc="none", mew=2, zorder=6)
        ax.plot(ref[-1, 0], ref[-1, 1], "x", color=colour, ms=8, mew=2.2, zorder=6)
    handles, _ = ax.get_legend_handles_labels()
    marker_legend(ax, handles, ends=True, cycles=False)


def plot_tracking(
    target: str | os.PathLike[str],
    scenario,
    trackings: Sequence,
    decomposition=None,
    title: str | None = None,
) -> None:
    """Write a picture (``.png``, ``.svg`` or ``.pdf``, by the file's extension)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=figure_size(scenario, 10.0, 0.75))
    try:
        draw_tracking(ax, scenario, trackings, decomposition, title)
        fig.tight_layout()
        save_figure(fig, target, 130)
    finally:
        plt.close(fig)
