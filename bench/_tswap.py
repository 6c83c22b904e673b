"""Anonymous large teams beside TSWAP (Kei18/tswap), on the same starts and goals in one run.

``python bench/scale.py --tswap [--tswap-app PATH]`` (or env ``PETRIPLAN_TSWAP_APP``): TSWAP's
own generator draws the instance (its ``random_problem=1`` with ``seed``) and solves it in its
fast greedy mode (``-m 5``); its starts and goals are written as a MovingAI ``.scen`` file and
``petriplan movingai ... --method tswap`` plans the same agents; petriplan's time is the plan
file's ``stats.seconds`` (the planner, after the numba kernels were compiled once), TSWAP's its
``comp_time``.  Without a TSWAP binary only petriplan's side runs, on its own seeded draws.
TSWAP is built outside this repository (the workplace forbids committing a recipe that builds a
fetched program): cmake Release with ``-DCMAKE_CXX_FLAGS="-include cstring"``, without
googletest, target ``app``.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT.parent / "shared" / "data" / "movingai"
#: (map, agents) as in issue 15's table
INSTANCES = [("den520d", 2000), ("brc202d", 2000), ("random-64-64-20", 2000)]
WAREHOUSE = ("warehouse-20-40-10-2-2", "warehouse-20-40-10-2-2-10000agents-1.scen", 10000)


def tswap_app(given: str | None) -> Path | None:
    """The TSWAP binary (``app``) to compare with, if any."""
    path = given or os.environ.get("PETRIPLAN_TSWAP_APP")
    if not path:
        return None
    app = Path(path)
    return app if app.is_file() and os.access(app, os.X_OK) else None


def _map_dir(app: Path) -> Path:
    """TSWAP reads maps from its source tree's map/ (compiled in): build/app -> ../map."""
    return app.resolve().parent.parent / "map"


def _points(text: str, key: str) -> np.ndarray:
    line = re.search(rf"^{key}=(.*)$", text, re.M)
    if line is None:
        raise RuntimeError(f"TSWAP's output has no {key}")
    return np.array([[int(a), int(b)] for a, b in re.findall(r"\((\d+),(\d+)\)", line.group(1))])


def _field(text: str, key: str) -> int:
    m = re.search(rf"^{key}[=:](-?\d+)", text, re.M)
    return int(m.group(1)) if m else -1


def run_tswap(app: Path, name: str, n: int, tmp: Path, *, seed: int | None = None,
              pairs: np.ndarray | None = None) -> dict[str, Any]:  # fmt: skip
    """TSWAP greedy (``-m 5``) on its random instance ``seed`` or on ``pairs`` (N, 4): x_s,
    y_s, x_g, y_g."""
    maps = _map_dir(app)
    if not (maps / f"{name}.map").exists():
        shutil.copy(DATA / f"{name}.map", maps / f"{name}.map")
    lines = [f"map_file={name}.map", f"agents={n}", "max_timestep=100000", "max_comp_time=3600000"]
    if pairs is None:
        lines += [f"seed={seed}", "random_problem=1"]
    else:
        lines += ["random_problem=0"] + [",".join(str(int(v)) for v in p) for p in pairs]
    inst, out = tmp / f"{name}-{seed}.txt", tmp / f"{name}-{seed}-result.txt"
    inst.write_text("\n".join(lines) + "\n")
    subprocess.run([str(app), "-i", str(inst), "-s", "TSWAP", "-o", str(out), "-m", "5"],
                   check=True, capture_output=True, timeout=3600)  # fmt: skip
    text = out.read_text()
    return {
        "seconds": _field(text, "comp_time") / 1000.0,
        "makespan": _field(text, "makespan"),
        "soc": _field(text, "soc"),
        "bound": _field(text, "estimated_makespan"),
        "solved": _field(text, "solved") == 1,
        "starts": _points(text, "starts"),
        "goals": _points(text, "goals"),
    }


def _scen(name: str, grid_w: int, grid_h: int, starts: np.ndarray, goals: np.ndarray) -> str:
    rows = ["version 1"]
    for (sx, sy), (gx, gy) in zip(starts, goals, strict=True):
        rows.append(f"0\t{name}.map\t{grid_w}\t{grid_h}\t{sx}\t{sy}\t{gx}\t{gy}\t0")
    return "\n".join(rows) + "\n"


def run_petriplan(name: str, starts: np.ndarray, goals: np.ndarray, tmp: Path,
                  method: str = "tswap") -> dict[str, Any]:  # fmt: skip
    """``petriplan movingai MAP SCEN --agents N --method METHOD`` on these agents."""
    from petriplan.io.movingai import read_map

    grid = read_map(DATA / f"{name}.map")
    scen = tmp / f"{name}.scen"
    scen.write_text(_scen(name, grid.width, grid.height, starts, goals))
    out = tmp / f"{name}-{method}.json"
    cmd = [sys.executable, "-m", "petriplan", "movingai", str(DATA / f"{name}.map"), str(scen),
           "--agents", str(len(starts)), "--method", method, "--out", str(out), "-q"]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=3600)
    if run.returncode != 0:
        return {"seconds": float("nan"), "makespan": -1, "soc": -1, "error": run.stderr[-300:]}
    doc = json.loads(out.read_text())
    st = doc["stats"]
    soc = st.get("sum_of_costs")
    if soc is None:  # the flow methods do not write it: from the runs
        runs = np.array([r["cells"] for r in doc["robots"]])
        moved = runs != runs[:, -1:]
        soc = int(np.where(moved.any(1), runs.shape[1] - np.argmax(moved[:, ::-1], 1), 0).sum())
    return {"seconds": st["seconds"], "makespan": st["makespan"], "soc": soc,
            "bound": st.get("assigned_bottleneck")}  # fmt: skip


def _own_draw(name: str, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """petriplan's seeded draw of distinct starts and goals among the free cells ([x, y])."""
    from petriplan.io.movingai import read_map

    grid = read_map(DATA / f"{name}.map")
    ys, xs = np.nonzero(grid.free)
    rng = np.random.default_rng(seed)
    a, b = rng.permutation(len(xs))[:n], rng.permutation(len(xs))[:n]
    return np.stack([xs[a], ys[a]], 1), np.stack([xs[b], ys[b]], 1)


def _med(values: list[float], digits: int = 2) -> str:
    values = [v for v in values if v == v]
    if not values:
        return "-"
    m = statistics.median(values)
    lo, hi = min(values), max(values)
    return f"{m:.{digits}f}" if lo == hi else f"{m:.{digits}f} ({lo:.{digits}f}-{hi:.{digits}f})"


def compare(app: Path | None, seeds: list[int], before: bool) -> list[list[str]]:
    """One row a map: medians over ``seeds`` of both planners on identical instances."""
    rows = []
    with tempfile.TemporaryDirectory(prefix="petriplan-tswap-") as t:
        tmp = Path(t)
        warm = _own_draw("random-64-64-20", 20, 0)  # compile the kernels once
        run_petriplan("random-64-64-20", *warm, tmp)
        for name, n in INSTANCES:
            ts, pp, prior = [], [], None
            for seed in seeds:
                if app is not None:
                    ts.append(run_tswap(app, name, n, tmp, seed=seed))
                    starts, goals = ts[-1]["starts"], ts[-1]["goals"]
                else:
                    starts, goals = _own_draw(name, n, seed)
                pp.append(run_petriplan(name, starts, goals, tmp))
                if before and seed == seeds[0]:
                    prior = run_petriplan(name, starts, goals, tmp, method="stages")
                t = ts[-1] if ts else {"seconds": float("nan"), "makespan": "-"}
                print(f"  {name} seed {seed}: TSWAP {t['seconds']:.2f} s makespan "
                      f"{t['makespan']}; petriplan {pp[-1]['seconds']:.2f} s makespan "
                      f"{pp[-1]['makespan']}", file=sys.stderr, flush=True)  # fmt: skip
            rows.append(_row(f"{name}, {n} agents", ts, pp, prior))
        rows.append(_warehouse(app, tmp, before))
    return rows


def _row(label: str, ts: list[dict], pp: list[dict], prior: dict | None) -> list[str]:
    def col(runs: list[dict], key: str, digits: int = 0) -> str:
        return _med([float(r[key]) for r in runs], digits) if runs else "-"

    faster = [t["seconds"] / p["seconds"] for t, p in zip(ts, pp, strict=False) if p["seconds"]]
    shorter = sum(p["makespan"] <= t["makespan"] for t, p in zip(ts, pp, strict=False))
    return [
        label,
        col(ts, "seconds", 2),
        col(ts, "makespan"),
        col(ts, "soc"),
        col(ts, "bound"),
        col(pp, "seconds", 2),
        col(pp, "makespan"),
        col(pp, "soc"),
        _med(faster, 1) + "x" if faster else "-",
        f"{shorter}/{len(ts)}" if ts else "-",
        "-" if prior is None else f"{prior['seconds']:.1f} s, makespan {prior['makespan']}",
    ]


def _warehouse(app: Path | None, tmp: Path, before: bool) -> list[str]:
    """The 10,000-agent warehouse scenario file (its first 10,000 agents)."""
    from petriplan.io.movingai import read_map, read_scen

    name, scen_name, n = WAREHOUSE
    grid = read_map(DATA / f"{name}.map")
    scen = read_scen(DATA / scen_name, grid)
    starts, goals = scen.start_xy[:n], scen.goal_xy[:n]
    ts = []
    if app is not None:
        ts.append(run_tswap(app, name, n, tmp, pairs=np.hstack([starts, goals])))
    pp = [run_petriplan(name, starts, goals, tmp)]
    prior = run_petriplan(name, starts, goals, tmp, method="stages") if before else None
    return _row(f"{name}, {n} agents (scen 1)", ts, pp, prior)


HEADERS = [
    "instance",
    "TSWAP s",
    "TSWAP makespan",
    "TSWAP sum of costs",
    "TSWAP bound",
    "petriplan s",
    "petriplan makespan",
    "petriplan sum of costs",
    "speed-up",
    "makespan <= TSWAP's",
    "petriplan before (stages)",
]


def section(app: Path | None, seeds: list[int], before: bool, machine: str) -> str:
    """The RESULTS.md section: the side-by-side table and how it was made."""
    from _results import table

    rows = compare(app, seeds, before)
    who = (
        f"TSWAP = Kei18/tswap `app -s TSWAP -m 5` ({app}), its generator's seeds "
        f"{', '.join(map(str, seeds))}"
        if app is not None
        else "TSWAP not available here (set PETRIPLAN_TSWAP_APP): petriplan on its own draws"
    )
    return (
        "## Anonymous large teams beside TSWAP (`python bench/scale.py --tswap`)\n\n"
        f"Machine: {machine}.  {who}; the same starts and goals for both (TSWAP's, written as a "
        "MovingAI scen file for `petriplan movingai --method tswap`).  Times: TSWAP's "
        "`comp_time`, petriplan's plan-file `stats.seconds` (planner + conflict check, numba "
        "kernels compiled beforehand); medians (min-max) over the seeds.  Sum of costs: every "
        "robot's arrival step, summed (TSWAP's `soc`).  Bound: TSWAP's assignment bottleneck "
        "(`estimated_makespan`).  Before: `--method stages`, the previous default, on the "
        "first seed.\n\n" + table(HEADERS, rows) + "\n"
    )
