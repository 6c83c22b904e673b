"""Animations of a 2D team moving along its paths under a time law (GIF, written atomically).

Each frame shows the scenario (workspace, obstacles, regions, the cells in a light line), every
robot's whole path faintly, the part already driven, the robot itself (a disc of its radius, or
a dot), and a counter: the plan step being executed and the clock.
"""

from __future__ import annotations

import os

import numpy as np

from petriplan.io.atomic import atomic_path
from petriplan.viz.plot2d import draw_plan

__all__ = ["animate_plan", "frame_times"]


def frame_times(duration: float, fps: float, max_frames: int) -> np.ndarray:
    """Times of the frames: real time at ``fps`` frames a second, thinned to at most
    ``max_frames`` (then the GIF plays faster than real time)."""
    n = int(min(max_frames, max(2, np.ceil(duration * fps) + 1)))
    return np.linspace(0.0, duration, n)


def animate_plan(
    target: str | os.PathLike[str],
    scenario,
    law,
    *,
    decomposition=None,
    k: int | None = None,
    radius: float = 0.0,
    fps: float = 10.0,
    max_frames: int = 150,
    title: str | None = None,
) -> int:
    """Write a GIF of the team moving under ``law`` (a :class:`~petriplan.paths.robots.TimeLaw`)
    and return the number of frames.  ``k`` is the plan's number of steps (for the counter;
    default: from the waypoints' steps)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.patches import Circle

    times = frame_times(law.duration, fps, max_frames)
    positions = law.positions(times)  # (N, F, 2)
    paths = [rows[:, 1:] for rows in law.timed]
    if k is None:
        k = max(int(s.max()) for s in law.steps) - 1
    xmin, ymin, xmax, ymax = scenario.workspace.bounds
    aspect = (ymax - ymin) / max(xmax - xmin, 1e-12)
    width = 8.0
    fig, ax = plt.subplots(figsize=(width, max(3.0, min(8.0, width * aspect * 0.85 + 0.9))))
    cmap = plt.get_cmap("tab10")
    try:
        draw_plan(ax, scenario, decomposition, None, title)
        trails, bodies = [], []
        size = radius if radius > 0 else 0.012 * max(xmax - xmin, ymax - ymin)
        for r, p in enumerate(paths):
            colour = cmap(r % 10)
            ax.plot(p[:, 0], p[:, 1], "-", color=colour, lw=0.8, alpha=0.35, zorder=4)
            ax.plot(p[0, 0], p[0, 1], "o", color=colour, ms=6, mfc="none", mew=1.5, zorder=5)
            (trail,) = ax.plot([], [], "-", color=colour, lw=2.0, zorder=6)
            body = Circle(tuple(positions[r, 0]), size, color=colour, zorder=7)
            ax.add_patch(body)
            trails.append(trail)
            bodies.append(body)
        counter = ax.text(
            0.01,
            0.99,
            "",
            transform=ax.transAxes,
            ha="left",
            va="top",
            fontsize=10,
            family="monospace",
            bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none"},
            zorder=8,
        )
        fig.tight_layout()

        def draw(f: int):
            t = times[f]
            for r, (trail, body) in enumerate(zip(trails, bodies, strict=True)):
                rows = law.timed[r]
                done = rows[rows[:, 0] <= t, 1:]
                pts = np.vstack([done, positions[r, f][None, :]])
                trail.set_data(pts[:, 0], pts[:, 1])
                body.center = tuple(positions[r, f])
            step = law.team_step(t)
            label = f"step {min(step, k)}/{k}" if step <= k else f"final leg ({k} steps)"
            if f == len(times) - 1:
                label = f"done ({k} steps)"
            counter.set_text(f"{label}   t = {t:6.2f} s   {law.law}")
            return [*trails, *bodies, counter]

        anim = FuncAnimation(fig, draw, frames=len(times), blit=False)
        with atomic_path(target) as tmp:
            anim.save(str(tmp), writer=PillowWriter(fps=fps), dpi=80)
    finally:
        plt.close(fig)
    return len(times)
