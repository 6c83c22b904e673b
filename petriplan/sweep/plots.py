"""The standard plots of a sweep's results table (``petriplan sweep-plot``), as PNG (Agg).

* ``time_vs_cells.png``: the planner's time against the cells, one colour a status;
* ``time_vs_robots.png``: the median planner time against the team size, one line a planner
  configuration (the values of the planner axes);
* ``success_by_point.png``: the share of a point's runs with a plan (optimal or feasible);
* ``cost_ratios.png`` (when an axis varies the planner): for every environment (the same
  generator parameters, mission and seed) the distance of each planner configuration over the
  first one's, as box plots.
"""

from __future__ import annotations

import os
import statistics
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from petriplan.errors import InputError
from petriplan.files import atomic_path

__all__ = ["PLANNER_COLUMNS", "parameter_columns", "plot_results"]

#: the parameters that choose the planner (both generators' planner sections)
PLANNER_COLUMNS = (
    "collisions",
    "time_limit",
    "method",
    "solver",
    "retime",
    "decomposition",
    "cell_size",
    "max_cells",
    "k",
    "k_max",
    "stages",
    "mip_gap",
    "formulation",
    "smooth",
    "radius",
)
PLANNED = ("optimal", "feasible")
STATUS_COLOURS = {
    "optimal": "tab:green",
    "feasible": "tab:olive",
    "infeasible": "tab:blue",
    "limit": "tab:orange",
    "timeout": "tab:red",
    "memory": "tab:purple",
    "error": "black",
}


def parameter_columns(rows: Sequence[dict[str, Any]]) -> list[str]:
    """The parameter columns of a results table (between ``seed`` and ``mission_text``)."""
    if not rows:
        return []
    cols = list(rows[0])
    try:
        return cols[cols.index("seed") + 1 : cols.index("mission_text")]
    except ValueError:
        raise InputError(
            "not a results table of petriplan sweep (no seed / mission_text)", field="columns"
        ) from None


def _axes(rows: Sequence[dict[str, Any]]) -> list[str]:
    return [c for c in parameter_columns(rows) if len({repr(r.get(c)) for r in rows}) > 1]


def _label(row: dict[str, Any], cols: Sequence[str]) -> str:
    return ", ".join(f"{c}={row.get(c)}" for c in cols) or "all runs"


def _save(plt: Any, fig: Any, target: Path) -> Path:
    """Lay ``fig`` out, write it to ``target`` atomically and close it."""
    fig.tight_layout()
    with atomic_path(target) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)
    return target


def _time_vs_cells(plt: Any, rows: Sequence[dict[str, Any]], out: Path) -> Path:
    fig, ax = plt.subplots(figsize=(7, 4.5))
    by: dict[str, list[tuple[float, float]]] = defaultdict(list)
    for r in rows:
        if r.get("cells") is not None and r.get("plan_seconds") is not None:
            by[str(r["status"])].append((r["cells"], max(r["plan_seconds"], 1e-4)))
    for status, pts in sorted(by.items()):
        ax.scatter(
            *zip(*pts, strict=True), s=14, label=status, color=STATUS_COLOURS.get(status, "grey")
        )
    ax.set(xlabel="cells", ylabel="planner time (s)", title="planner time against cells")
    if by:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.legend(fontsize=8)
    return _save(plt, fig, out / "time_vs_cells.png")


def _time_vs_robots(plt: Any, rows: Sequence[dict[str, Any]], out: Path) -> Path:
    planners = [c for c in _axes(rows) if c in PLANNER_COLUMNS]
    lines: dict[str, dict[int, list[float]]] = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if r.get("robots") is not None and r.get("plan_seconds") is not None:
            lines[_label(r, planners)][int(r["robots"])].append(r["plan_seconds"])
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label, per in sorted(lines.items()):
        xs = sorted(per)
        ax.plot(xs, [statistics.median(per[x]) for x in xs], marker="o", label=label)
    ax.set(xlabel="robots", ylabel="median planner time (s)", title="planner time against robots")
    if lines:
        ax.set_yscale("log")
        ax.legend(fontsize=8)
    return _save(plt, fig, out / "time_vs_robots.png")


def _success(plt: Any, rows: Sequence[dict[str, Any]], out: Path) -> Path:
    axes = _axes(rows)
    points: dict[str, list[bool]] = defaultdict(list)
    for r in rows:
        points[_label(r, axes)].append(r.get("status") in PLANNED)
    labels = list(points)
    rates = [100 * sum(v) / len(v) for v in points.values()]
    fig, ax = plt.subplots(figsize=(7, max(2.5, 0.28 * len(labels) + 1)))
    ax.barh(range(len(labels)), rates, color="tab:green")
    ax.set_yticks(range(len(labels)), labels, fontsize=7)
    ax.invert_yaxis()
    ax.set(xlim=(0, 100), xlabel="runs with a plan (%)", title="success rate by point")
    return _save(plt, fig, out / "success_by_point.png")


def _cost_ratios(plt: Any, rows: Sequence[dict[str, Any]], out: Path) -> Path | None:
    axes = _axes(rows)
    planners = [c for c in axes if c in PLANNER_COLUMNS]
    if not planners:
        return None
    env_cols = [c for c in parameter_columns(rows) if c not in PLANNER_COLUMNS]
    cost = "distance" if any(r.get("distance") is not None for r in rows) else "objective"
    envs: dict[tuple, dict[str, float]] = defaultdict(dict)
    order: list[str] = []
    for r in rows:
        label = _label(r, planners)
        if label not in order:
            order.append(label)
        if r.get("status") in PLANNED and r.get(cost) is not None:
            env = (*(repr(r.get(c)) for c in env_cols), r.get("seed"))
            envs[env][label] = float(r[cost])
    base = order[0]
    ratios: dict[str, list[float]] = {label: [] for label in order[1:]}
    for costs in envs.values():
        for label in order[1:]:
            if base in costs and label in costs and costs[base] > 0:
                ratios[label].append(costs[label] / costs[base])
    fig, ax = plt.subplots(figsize=(7, 4.5))
    shown = [label for label in order[1:] if ratios[label]]
    if shown:
        ax.boxplot([ratios[label] for label in shown], vert=False)
        ax.set_yticks(range(1, len(shown) + 1), shown, fontsize=7)
    ax.axvline(1.0, color="grey", lw=0.8)
    ax.set(xlabel=f"{cost} / {cost} of {base}", title="cost ratios between planners")
    return _save(plt, fig, out / "cost_ratios.png")


def plot_results(rows: Sequence[dict[str, Any]], out: str | os.PathLike[str]) -> list[Path]:
    """Write the standard plots of a results table's rows into the folder ``out``.

    Returns
    -------
    list of Path
        The files written (``cost_ratios.png`` only when an axis varies the planner).

    Raises
    ------
    InputError
        For an empty table, or ``out`` that is not a folder and cannot be made one.
    """
    if not rows:
        raise InputError("the results table has no row", field="results")
    folder = Path(out)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(
            f"cannot make the folder {folder}: {exc.strerror}", field="--out"
        ) from None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = [
        _time_vs_cells(plt, rows, folder),
        _time_vs_robots(plt, rows, folder),
        _success(plt, rows, folder),
    ]
    ratios = _cost_ratios(plt, rows, folder)
    return written if ratios is None else [*written, ratios]
