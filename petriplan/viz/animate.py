"""Animations of a 2D team moving along its paths under a time law (GIF, written atomically).

Each frame shows the scenario (workspace, obstacles, regions, the cells in a light line), every
robot's whole path faintly (a lasso's cycle dashed), the part already driven, the robot itself
(a disc of its radius, or a dot) with its id beside it, and beneath the axes a counter: the plan
step being executed and the clock.  A lasso plan plays its prefix, then its cycle ``periods``
times ("cycle 1/2 ...").

Rendering draws the static scene once and, per frame, only the moving artists over a copy of
it (blitting on matplotlib's Agg canvas), then quantises every frame to one palette and writes
the GIF with Pillow.
"""

from __future__ import annotations

import os
import textwrap

import numpy as np

from petriplan.errors import InputError, OptionalDependencyError
from petriplan.files.atomic import atomic_path
from petriplan.viz.plot2d import draw_plan, halo, team_style

__all__ = ["animate_plan", "frame_times", "GifFrames"]


def frame_times(duration: float, fps: float, max_frames: int) -> np.ndarray:
    """Times of the frames: real time at ``fps`` frames a second, thinned to at most
    ``max_frames`` (then the GIF plays faster than real time)."""
    n = int(min(max_frames, max(2, np.ceil(duration * fps) + 1)))
    return np.linspace(0.0, duration, n)


class GifFrames:
    """The figure of an animation and its frames, rendered one at a time.

    ``law``: the prefix's :class:`~petriplan.paths.robots.TimeLaw`; ``cycle``: for a lasso
    plan, the time law of one period of the cycle (its clock starts at 0, every robot starts it
    where its prefix ends), played ``periods`` times after the prefix.  ``k`` and ``cycle_k``:
    the plan's number of steps and the cycle's (for the counter)."""

    def __init__(
        self,
        scenario,
        law,
        *,
        decomposition=None,
        k: int | None = None,
        radius: float = 0.0,
        fps: float = 10.0,
        max_frames: int = 150,
        title: str | None = None,
        cycle=None,
        cycle_k: int | None = None,
        periods: int = 2,
        dpi: int = 80,
    ):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        from matplotlib.patches import Circle

        if cycle is not None and cycle.n_robots != law.n_robots:
            raise InputError(
                f"a cycle of {cycle.n_robots} robots for {law.n_robots}", field="cycle"
            )
        if periods < 1:
            raise InputError("`periods` must be at least 1", field="periods")
        self.law, self.cycle = law, cycle
        self.periods = periods if cycle is not None else 0
        self.k = k if k is not None else max(int(s.max()) for s in law.steps) - 1
        self.cycle_k = (
            cycle_k
            if cycle_k is not None or cycle is None
            else max(int(s.max()) for s in cycle.steps)
        )
        self.period = float(cycle.duration) if cycle is not None else 0.0
        duration = float(law.duration) + self.periods * self.period
        self.times = frame_times(duration, fps, max_frames)
        self.fps = fps
        self.positions = self._positions(self.times)  # (N, F, 2)
        n = law.n_robots
        style = team_style(scenario, n)  # a named team: colours by type, labels by name
        colours = style.colours
        xmin, ymin, xmax, ymax = scenario.workspace.bounds
        self._bounds = (xmin, ymin, xmax, ymax)
        aspect = (ymax - ymin) / max(xmax - xmin, 1e-12)
        width = 8.0
        height = max(3.2, min(8.0, width * aspect * 0.85 + 1.2))
        fig = Figure(figsize=(width, height), dpi=dpi)
        canvas = FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        draw_plan(ax, scenario, decomposition, None, None, legend=False)
        if title:
            # about 0.55 em a character: wrap to the figure's width
            ax.set_title(textwrap.fill(title, int(width * 72 / (0.56 * 9)) - 4), fontsize=9)
        self.figure, self.ax = fig, ax
        size = radius if radius > 0 else 0.012 * max(xmax - xmin, ymax - ymin)
        self._trails, self._bodies, self._ids = [], [], []
        for r in range(n):
            c = colours[r]
            p = law.timed[r][:, 1:]
            ax.plot(p[:, 0], p[:, 1], "-", color=c, lw=0.8, alpha=0.35, zorder=4)
            ax.plot(p[0, 0], p[0, 1], "o", color=c, ms=6, mfc="none", mew=1.5, zorder=5)
            if cycle is not None:
                q = cycle.timed[r][:, 1:]
                ax.plot(q[:, 0], q[:, 1], ls=(0, (3, 2)), color=c, lw=0.9, alpha=0.45, zorder=4)
            (trail,) = ax.plot([], [], "-", color=c, lw=2.0, zorder=6, animated=True)
            body = Circle(tuple(self.positions[r, 0]), size, color=c, zorder=7, animated=True)
            ax.add_patch(body)
            label = ax.text(
                0,
                0,
                style.names[r] if style.named else str(r),
                fontsize=9 if n <= 20 else 7,
                fontweight="bold",
                color=c,
                zorder=9,
                animated=True,
                path_effects=halo(2.2),
            )
            self._trails.append(trail)
            self._bodies.append(body)
            self._ids.append(label)
        self._size = size
        self.counter = fig.text(
            0.01,
            0.012,
            "",
            ha="left",
            va="bottom",
            fontsize=10,
            family="monospace",
            animated=True,
        )
        fig.tight_layout(rect=(0.0, 0.06, 1.0, 1.0))
        self.canvas = canvas
        _fit_inside(fig, ax, bottom=0.06)
        self._background = self.canvas.copy_from_bbox(fig.bbox)
        self._palette = None

    @property
    def texts(self) -> list:
        """Every text the frames show: the title, axis and tick labels (of ticks within the
        view), region names, robot ids and the counter."""
        ax = self.ax
        out = [ax.title, ax.xaxis.label, ax.yaxis.label, *ax.texts, *self.figure.texts]
        for axis in (ax.xaxis, ax.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            for tick in axis.get_major_ticks():
                if lo <= tick.get_loc() <= hi and tick.label1.get_visible():
                    out.append(tick.label1)
        return [t for t in out if t.get_visible() and t.get_text()]

    def _positions(self, times: np.ndarray) -> np.ndarray:
        prefix = self.law.positions(np.minimum(times, self.law.duration))
        if self.cycle is None:
            return prefix
        out = prefix.copy()
        after = times > self.law.duration
        if after.any():
            j, tc = self._in_cycle(times[after])
            out[:, after] = self.cycle.positions(tc)
        return out

    def _in_cycle(self, t):
        """(period index, time into the period) of times after the prefix."""
        s = np.asarray(t, dtype=float) - self.law.duration
        if self.period <= 0:
            return np.zeros_like(s, dtype=int), np.zeros_like(s)
        j = np.minimum(np.floor(s / self.period), self.periods - 1).astype(int)
        return j, s - j * self.period

    def _label(self, f: int) -> str:
        t = float(self.times[f])
        last = f == len(self.times) - 1
        k = self.k
        if self.cycle is None or t <= self.law.duration:
            step = self.law.team_step(t)
            label = f"step {min(step, k)}/{k}" if step <= k else f"final leg ({k} steps)"
            if last:
                label = f"done ({k} steps)"
            if self.cycle is not None and label.startswith(("final", "done")):
                label = f"prefix done ({k} steps)"
        else:
            j, tc = self._in_cycle(t)
            j, tc = int(j), float(tc)
            step = min(self.cycle.team_step(tc), self.cycle_k)
            label = f"cycle {j + 1}/{self.periods}: step {step}/{self.cycle_k}"
            if last:
                label = f"cycle {self.periods}/{self.periods} done"
        return f"{label}   t = {t:6.2f} s   {self.law.law}"

    def _update(self, f: int) -> None:
        t = float(self.times[f])
        xmin, _, xmax, _ = self._bounds
        right = xmax - 0.06 * (xmax - xmin)
        in_cycle = self.cycle is not None and t > self.law.duration
        if in_cycle:
            _, tc = self._in_cycle(t)
        for r, (trail, body, label) in enumerate(
            zip(self._trails, self._bodies, self._ids, strict=True)
        ):
            pos = self.positions[r, f]
            if in_cycle:
                rows = self.cycle.timed[r]
                done = rows[rows[:, 0] <= float(tc), 1:]
            else:
                rows = self.law.timed[r]
                done = rows[rows[:, 0] <= t, 1:]
            pts = np.vstack([done, pos[None, :]])
            trail.set_data(pts[:, 0], pts[:, 1])
            body.center = tuple(pos)
            gap = 1.3 * self._size
            if pos[0] < right:
                label.set_position((pos[0] + gap, pos[1] + gap))
                label.set_horizontalalignment("left")
            else:
                label.set_position((pos[0] - gap, pos[1] + gap))
                label.set_horizontalalignment("right")
        self.counter.set_text(self._label(f))

    def render(self, f: int):
        """Frame ``f`` as an RGB :class:`PIL.Image.Image`."""
        from PIL import Image

        self._update(f)
        self.canvas.restore_region(self._background)
        for a in (*self._trails, *self._bodies, *self._ids, self.counter):
            self.figure.draw_artist(a)
        w, h = self.canvas.get_width_height()
        return Image.frombuffer(
            "RGBA", (w, h), self.canvas.buffer_rgba(), "raw", "RGBA", 0, 1
        ).convert("RGB")

    def frames(self):
        """Every frame, quantised to one palette (made from the first and the last frame)."""
        from PIL import Image

        last = self.render(len(self.times) - 1)
        first = self.render(0)
        both = Image.new("RGB", (first.width, 2 * first.height))
        both.paste(first, (0, 0))
        both.paste(last, (0, first.height))
        palette = both.quantize(colors=255, method=Image.Quantize.MEDIANCUT)
        for f in range(len(self.times)):
            img = first if f == 0 else self.render(f)
            yield img.quantize(palette=palette, dither=Image.Dither.NONE)

    def save(self, target: str | os.PathLike[str]) -> int:
        """Write the GIF (or, for a ``.mp4`` target, an H.264 video) atomically; returns the
        number of frames."""
        if str(target).lower().endswith(".mp4"):
            return self.save_mp4(target)
        frames = list(self.frames())
        with atomic_path(target) as tmp:
            frames[0].save(
                tmp,
                format="GIF",
                save_all=True,
                append_images=frames[1:],
                duration=max(20, int(round(1000.0 / self.fps))),
                loop=0,
                optimize=False,
            )
        return len(frames)

    def save_mp4(self, target: str | os.PathLike[str]) -> int:
        """Write an MP4 (H.264, yuv420p, plays in browsers) through the ``ffmpeg`` that
        ``imageio-ffmpeg`` ships (``petriplan[video]``); returns the number of frames."""
        try:
            import imageio_ffmpeg
        except ImportError:
            raise OptionalDependencyError("imageio-ffmpeg", "MP4 animations", "video") from None
        import numpy as np

        first = self.render(0)
        width, height = first.width + first.width % 2, first.height + first.height % 2
        with atomic_path(target) as tmp:
            writer = imageio_ffmpeg.write_frames(
                str(tmp),
                (width, height),
                fps=self.fps,
                codec="libx264",
                pix_fmt_out="yuv420p",
                macro_block_size=1,
                output_params=["-f", "mp4"],
            )
            writer.send(None)
            for f in range(len(self.times)):
                img = first if f == 0 else self.render(f)
                frame = np.full((height, width, 3), 255, dtype=np.uint8)
                frame[: img.height, : img.width] = np.asarray(img.convert("RGB"))
                writer.send(np.ascontiguousarray(frame))
            writer.close()
        return len(self.times)


def _fit_inside(fig, ax, bottom: float, pad_px: float = 4.0, rounds: int = 4) -> None:
    """Shrink ``ax`` until its title, labels and tick labels lie inside the figure (above
    ``bottom``, a fraction of its height, kept for the counter); leaves the figure drawn.
    (tight_layout alone lets the title of an equal-aspect axes touch the top edge.)"""
    from matplotlib.transforms import Bbox

    w, h = fig.canvas.get_width_height()
    for _ in range(rounds):
        fig.canvas.draw()
        bb = ax.get_tightbbox(fig.canvas.get_renderer())
        over = (
            max(0.0, pad_px - bb.x0),
            max(0.0, bottom * h + pad_px - bb.y0),
            max(0.0, bb.x1 - (w - pad_px)),
            max(0.0, bb.y1 - (h - pad_px)),
        )
        if not any(over):
            return
        p = ax.get_position(original=True)
        ax.set_position(
            Bbox.from_extents(
                p.x0 + over[0] / w, p.y0 + over[1] / h, p.x1 - over[2] / w, p.y1 - over[3] / h
            )
        )
    fig.canvas.draw()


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
    cycle=None,
    cycle_k: int | None = None,
    periods: int = 2,
) -> int:
    """Write a GIF of the team moving under a time law.

    Parameters
    ----------
    target : path
        The GIF to write (atomically).
    scenario : PlanarScenario
        The workspace drawn behind the robots.
    law : TimeLaw
        The robots' positions over time (:class:`~petriplan.paths.robots.TimeLaw`).
    decomposition : optional
        Its cells are drawn as light lines.
    k : int, optional
        The plan's number of steps, for the counter (default: from the waypoints' steps).
    radius : float
        Robot radius drawn (0: a small fixed size).
    fps, max_frames : float, int
        Frame rate and the most frames written.
    title : str, optional
        Above the picture.
    cycle : TimeLaw, optional
        A lasso plan's cycle, one period's time law (clock from 0), played ``periods`` times
        after the prefix (see :class:`GifFrames`); ``cycle_k`` its number of steps.

    Returns
    -------
    int
        The number of frames written.

    Raises
    ------
    InputError
        For a cycle with another number of robots, or ``periods`` < 1.
    """
    frames = GifFrames(
        scenario,
        law,
        decomposition=decomposition,
        k=k,
        radius=radius,
        fps=fps,
        max_frames=max_frames,
        title=title,
        cycle=cycle,
        cycle_k=cycle_k,
        periods=periods,
    )
    return frames.save(target)
