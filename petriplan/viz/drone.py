"""Plots of the Crazyflie validation experiments (matplotlib, Agg canvas, no pyplot state).

* :func:`plot_climb` -- z(t) of a climb with the target, the 2 % band, the 10 %/90 % rise
  markers, the overshoot peak and the settling time annotated.
* :func:`plot_delay_study` -- the feedback-delay study side by side: one column per delay,
  hold error on top and the 1 m step below, firmware and reduced gains overlaid.

Files are written atomically (:func:`petriplan.files.atomic.atomic_path`); the format follows
the file suffix (``.png``, ``.pdf``, ``.svg``).
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from petriplan.drone.experiments import ClimbResult, DelayStudy
from petriplan.files.atomic import atomic_path

__all__ = ["plot_climb", "plot_delay_study"]


def _save(fig: Figure, path: str | os.PathLike[str], dpi: int) -> Path:
    FigureCanvasAgg(fig)
    target = Path(path)
    with atomic_path(target) as tmp:
        fig.savefig(tmp, dpi=dpi, format=target.suffix.lstrip(".") or "png")
    return target


def _fmt(v: float, unit: str) -> str:
    return f"{v:.2f} {unit}" if math.isfinite(v) else "n/a"


def plot_climb(
    result: ClimbResult, path: str | os.PathLike[str], *, title: str | None = None, dpi: int = 120
) -> Path:
    """Write z(t) of ``result`` with rise time, overshoot and 2 % settling annotated."""
    t, z, h, m = result.t_s, result.z_m, result.height_m, result.metrics
    fig = Figure(figsize=(7.5, 4.2))
    ax = fig.add_subplot(1, 1, 1)
    ax.axhspan(0.98 * h, 1.02 * h, color="tab:green", alpha=0.12, label="±2 % band")
    ax.axhline(h, color="k", lw=0.8, ls="--", label=f"setpoint {h:g} m")
    ax.plot(t, z, color="tab:blue", lw=1.6, label="z (true)")
    for level in (0.1, 0.9):
        idx = np.nonzero(z >= level * h)[0]
        if len(idx):
            ax.plot(t[idx[0]], z[idx[0]], "o", color="tab:orange", ms=4)
    if math.isfinite(m.rise_time_s):
        i10 = int(np.nonzero(z >= 0.1 * h)[0][0])
        ax.annotate(
            f"rise 10–90 %: {m.rise_time_s:.2f} s",
            (t[i10], 0.1 * h),
            xytext=(t[i10] + 0.06 * t[-1], 0.25 * h),
            arrowprops={"arrowstyle": "->"},
        )
    peak = int(np.argmax(z))
    if m.overshoot_pct > 0:
        ax.annotate(
            f"overshoot {m.overshoot_pct:.1f} %",
            (t[peak], z[peak]),
            xytext=(t[peak] + 0.06 * t[-1], z[peak] + 0.03 * h),
            arrowprops={"arrowstyle": "->"},
        )
    if math.isfinite(m.settling_time_s):
        ax.axvline(t[0] + m.settling_time_s, color="tab:green", lw=1.0, ls=":")
        ax.text(
            t[0] + m.settling_time_s,
            0.45 * h,
            f" settled (2 %)\n {m.settling_time_s:.2f} s",
            color="tab:green",
            va="center",
        )
    ax.set_xlabel("t [s]")
    ax.set_ylabel("z [m]")
    ax.set_ylim(0, max(1.3 * h, float(z.max()) * 1.08))
    ax.set_xlim(t[0], t[-1])
    delay_ms = result.feedback_delay_s * 1000.0
    delay = f", feedback delay {delay_ms:.0f} ms" if delay_ms else ""
    ax.set_title(title or f"Crazyflie 2.0 climb to {h:g} m, firmware PID{delay}")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    return _save(fig, path, dpi)


def plot_delay_study(study: DelayStudy, path: str | os.PathLike[str], *, dpi: int = 120) -> Path:
    """Write the delay study: columns = delays, rows = hold error and step response."""
    delays = sorted({c.feedback_delay_s for c in study.cases})
    fig = Figure(figsize=(5.0 * len(delays), 7.0))
    axes = [
        [fig.add_subplot(2, len(delays), r * len(delays) + j + 1) for j in range(len(delays))]
        for r in range(2)
    ]
    colors = ["tab:red", "tab:blue", "tab:purple", "tab:olive"]
    for j, d in enumerate(delays):
        top, bottom = axes[0][j], axes[1][j]
        cases = [c for c in study.cases if c.feedback_delay_s == d]
        target = None
        for k, c in enumerate(cases):
            col = colors[k % len(colors)]
            e = np.linalg.norm(c.hold_position_m - np.asarray(c.hold_target_m), axis=1)
            top.plot(
                c.hold_t_s,
                e * 1000.0,
                color=col,
                lw=1.0,
                label=f"{c.gains_label}: RMS {c.hold_rms_error_m * 1000:.1f} mm, "
                f"max {c.hold_max_error_m * 1000:.1f} mm",
            )
            x = c.step_position_m[:, 0]
            target = c.step_target_m[0]
            m = c.step_metrics
            bottom.plot(
                c.step_t_s - c.step_t_s[0],
                x,
                color=col,
                lw=1.2,
                label=f"{c.gains_label}: RMS {c.step_rms_error_m:.2f} m, "
                f"OS {m.overshoot_pct:.0f} %, ts {_fmt(m.settling_time_s, 's')}",
            )
        hold_at = ", ".join(f"{v:g}" for v in cases[0].hold_target_m)
        top.set_title(f"feedback delay {d * 1000:.0f} ms: hold at ({hold_at}) m")
        top.set_xlabel("t [s]")
        top.set_ylabel("position error [mm]")
        top.set_yscale("log")
        top.grid(True, alpha=0.3, which="both")
        top.legend(fontsize=7, loc="upper right")
        if target is not None:
            bottom.axhline(target, color="k", lw=0.8, ls="--")
            bottom.axhspan(target - 0.02, target + 0.02, color="tab:green", alpha=0.12)
        size = cases[0].step_target_m[0] - cases[0].hold_target_m[0]
        bottom.set_title(f"feedback delay {d * 1000:.0f} ms: {size:g} m step in x")
        bottom.set_xlabel("t since step [s]")
        bottom.set_ylabel("x [m]")
        bottom.set_ylim(-0.8, 2.6)
        bottom.grid(True, alpha=0.3)
        bottom.legend(fontsize=7, loc="lower right")
    fig.suptitle(
        f"Crazyflie 2.0, firmware PID: feedback delay study "
        f"(position noise {study.position_noise_std_m * 1000:.0f} mm)"
    )
    fig.tight_layout()
    return _save(fig, path, dpi)
