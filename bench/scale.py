"""Large teams on MovingAI maps, beside the published numbers of arXiv 2506.04881.

    python bench/scale.py [--quick] [--ns 10,100,...] [--draws R] [--time-limit S] [--no-write]

1. **ht_chantry TAPF** (7461 cells, 4-neighbour, anonymous goals, unit-capacity cells, hard
   collision avoidance).  For every N, one instance made of the first N agents of the shipped
   scenario files (``ht_chantry-random-1.scen``, then ``ht_chantry-even-1.scen``, skipping agents
   whose start or goal is taken; past the 1397 distinct starts of the files, seeded free cells)
   and ``R`` draws following the paper's protocol (N distinct starts and, independently, N
   distinct goals from the pooled starts and goals of the files, then free cells).
2. The same instances with the time-expanded flow (makespan-optimal) and with HiGHS on the
   paper's Petri-net LP, at a few N.
3. **Warehouse Boolean** (``warehouse-10-20-10-2-1.map``, 100 robots, starts at x < 25, goal cells
   at 28 < x < 130, clause j = a disjunction of k_j ~ U{1..n_P} goal cells, disjoint as in the
   paper's ``main_TAPF_aisle_boolean.m``), and the same with clauses drawn independently (they
   may share cells, which takes the Stage I MILP).

Every plan is checked on the map by :func:`petriplan.petri.conflicts.check_grid_paths` (cell
centres, free cells, 4-neighbour moves, no vertex or swap conflict, starts and goals); an
instance counts as a success only when a plan is found within the time limit and passes.
Every instance runs in a fresh process; times are the planner's wall clock from the team model
to the plan, after one warm-up solve (which loads the numba kernels); peak memory is the
process's peak resident set during the instance (``VmHWM``, reset just before it), shown whole
and above the process's resident set before the instance (Python, numpy, scipy, numba, HiGHS and
the map).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from _results import machine, table, update_section

from petriplan.io.movingai import read_map, read_scen
from petriplan.petri.conflicts import check_grid_paths
from petriplan.petri.grid import Grid
from petriplan.planners.boolean.hard import peak_memory_mb
from petriplan.planners.result import PlanMetrics
from petriplan.planners.teams import TapfStats
from petriplan.planners.teams.tapf import TapfOptions, plan_tapf


@dataclass(frozen=True, eq=False)
class MapGrid(Grid):
    """A .map file's grid of cells, with the map's name and file (for read_scen and the jobs)."""

    name: str = "map"
    source: str | None = None


def read_grid(path) -> MapGrid:
    gmap = read_map(path)
    return MapGrid(gmap.free, gmap.name, gmap.source)


DATA = Path(__file__).resolve().parent.parent.parent / "shared" / "data" / "movingai"

#: arXiv 2506.04881v4, ht_chantry, mean of 20 draws, MATLAB intlinprog, 16-core Ryzen 9 9950X:
#: robots -> (LP s, ILP s, cost in moves, mean stages, success %)
PUBLISHED = {
    10: (0.39, 0.44, 450.7, 1.0, 100),
    50: (1.40, 2.37, 1329.1, 1.4, 100),
    100: (4.75, 5.85, 2029.3, 2.0, 100),
    250: (6.30, 8.47, 3003.0, 2.65, 100),
    500: (9.98, 15.83, 4413.2, 3.52, 85),
    750: (12.77, 20.83, 5320.5, 4.06, 80),
    1000: (13.15, 31.87, 5794.3, 4.5, 50),
    2500: (None, None, None, None, 0),
}


def reset_peak() -> None:
    try:
        with open("/proc/self/clear_refs", "w") as fh:
            fh.write("5")
    except OSError:  # pragma: no cover - not Linux
        pass


def say(*parts) -> None:
    print(*parts, flush=True)


def fmt(x, digits=2):
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    return f"{x:.{digits}f}" if abs(x) < 1000 else f"{x:,.0f}"


# --------------------------------------------------------------------------------------------
# instances


def draw_cells(rng, pool, n, everything):
    pool = np.unique(pool)
    if n <= len(pool):
        return rng.choice(pool, n, replace=False)
    rest = np.setdiff1d(everything, pool)
    return np.concatenate([rng.permutation(pool), rng.choice(rest, n - len(pool), replace=False)])


def first_agents(grid, scens, n):
    """The first n agents of the files in order, skipping taken starts or goals; then seeded
    free cells."""
    starts, goals = [], []
    used_s, used_g = set(), set()
    for sc in scens:
        for s, g in zip(grid.cells_at(sc.start_xy), grid.cells_at(sc.goal_xy), strict=True):
            if len(starts) == n:
                break
            if s in used_s or g in used_g:
                continue
            starts.append(int(s))
            goals.append(int(g))
            used_s.add(int(s))
            used_g.add(int(g))
    if len(starts) < n:
        rng = np.random.default_rng(0)
        cells = np.arange(grid.n_cells)
        extra = n - len(starts)
        starts += rng.choice(np.setdiff1d(cells, starts), extra, replace=False).tolist()
        goals += rng.choice(np.setdiff1d(cells, goals), extra, replace=False).tolist()
    return np.array(starts), np.array(goals)


def paper_draw(grid, scens, n, seed):
    rng = np.random.default_rng(seed)
    everything = np.arange(grid.n_cells)
    s_pool = np.concatenate([grid.cells_at(sc.start_xy) for sc in scens])
    g_pool = np.concatenate([grid.cells_at(sc.goal_xy) for sc in scens])
    return draw_cells(rng, s_pool, n, everything), draw_cells(rng, g_pool, n, everything)


# --------------------------------------------------------------------------------------------
# one run


def lower_bounds(model, goals):
    """Moves: the cheapest transport ignoring collisions (one stage, unlimited cell capacity);
    makespan: the farthest robot from every goal / goal from every robot."""
    from petriplan.planners.teams import network as tapf
    from petriplan.solve.mincost import min_cost_flow

    g = tapf.anonymous_goals(goals)
    net, lay = tapf.stage_network(model, 1, g, node_capacity=model.n_robots, tie_break=False)
    return min_cost_flow(net, lay.source, lay.sink, model.n_robots).cost, tapf.distance_bound(
        model, g
    )


def run(grid, starts, goals=None, clauses=None, bounds=False, **opts):
    """Plan one instance in a fresh process (so that its peak memory is its own) and return
    the row it reports."""
    job = {
        "map": grid.source,
        "starts": np.asarray(starts).tolist(),
        "goals": None if goals is None else np.asarray(goals).tolist(),
        "clauses": None if clauses is None else [np.asarray(c).tolist() for c in clauses],
        "bounds": bounds,
        "options": opts,
    }
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
        json.dump(job, fh)
        path = fh.name
    try:
        out = subprocess.run(
            [sys.executable, __file__, "--one", path], capture_output=True, text=True, check=False
        )
    finally:
        os.unlink(path)
    lines = [ln for ln in out.stdout.splitlines() if ln.startswith("{")]
    if out.returncode != 0 or not lines:
        return {
            "status": "error",
            "method": "-",
            "seconds": float("nan"),
            "peak": float("nan"),
            "baseline": float("nan"),
            "ok": False,
            "check": (out.stderr or out.stdout).strip().splitlines()[-1:],
        }
    return json.loads(lines[-1])


def run_here(job) -> dict:
    """The child's side of :func:`run`: warm up, reset the peak, plan, check."""
    grid = read_grid(job["map"])
    plan_tapf(grid.team_model(np.arange(3)), np.arange(3, 6))  # load the numba kernels
    starts = np.asarray(job["starts"], dtype=np.int64)
    goals = None if job["goals"] is None else np.asarray(job["goals"], dtype=np.int64)
    clauses = (
        None if job["clauses"] is None else [np.asarray(c, dtype=np.int64) for c in job["clauses"]]
    )
    model = grid.team_model(starts)
    reset_peak()
    baseline = peak_memory_mb()
    t0 = time.perf_counter()
    plan = plan_tapf(model, goals, clauses=clauses, options=TapfOptions(**job["options"]))
    wall = time.perf_counter() - t0
    peak = peak_memory_mb()
    row = {
        "status": plan.status.value,
        "method": plan.method,
        "seconds": wall,
        "peak": peak,
        "baseline": baseline,
        "ok": False,
    }
    if plan.has_plan:
        rc = grid.rows_cols
        xy = lambda cells: np.stack([rc[cells, 1], rc[cells, 0]], axis=1)  # noqa: E731
        v = check_grid_paths(
            grid.free,
            grid.centres[plan.runs],
            starts_xy=xy(starts),
            goals_xy=None if goals is None else xy(goals),
            goal_clauses_xy=None if clauses is None else [xy(c) for c in clauses],
        )
        st: TapfStats = plan.stats
        metrics = st.metrics or PlanMetrics()  # every plan has its moves and makespan
        moves = metrics.moves or 0
        row.update(
            ok=v.ok,
            stages=st.stages,
            moves=moves,
            makespan=metrics.makespan,
            check=v.summary(2),
        )
        if job["bounds"] and goals is not None:
            lb_moves, lb_span = lower_bounds(model, goals)
            row.update(moves_ratio=moves / max(lb_moves, 1), makespan_lb=lb_span)
    return row


def summarise(rows):
    ok = [r for r in rows if r["ok"]]
    mean = lambda key: float(np.mean([r[key] for r in ok])) if ok else None  # noqa: E731
    return {
        "n": len(rows),
        "success": 100.0 * len(ok) / len(rows),
        "seconds": mean("seconds"),
        "max_seconds": max((r["seconds"] for r in ok), default=None),
        "stages": mean("stages") if ok and ok[0].get("stages") is not None else None,
        "moves": mean("moves"),
        "makespan": mean("makespan"),
        "moves_ratio": mean("moves_ratio") if ok and "moves_ratio" in ok[0] else None,
        "makespan_lb": mean("makespan_lb") if ok and "makespan_lb" in ok[0] else None,
        "peak": max(r["peak"] for r in rows),
        "above": max(r["peak"] - r["baseline"] for r in rows),
        "methods": sorted({r["method"] for r in ok}),
    }


# --------------------------------------------------------------------------------------------


def chantry(ns, draws, limit):
    grid = read_grid(DATA / "ht_chantry.map")
    scens = [read_scen(DATA / f"ht_chantry-{k}-1.scen", grid) for k in ("random", "even")]
    results = {}
    instances = {}
    for n in ns:
        rows = []
        cases = [("first", first_agents(grid, scens, n))]
        cases += [(f"draw {d}", paper_draw(grid, scens, n, 1000 * n + d)) for d in range(draws)]
        instances[n] = cases
        for label, (st, gl) in cases:
            r = run(grid, st, gl, bounds=True, time_limit_s=limit)
            rows.append(r)
            say(
                f"  ht_chantry N={n:5d} {label:7s} {r['status']:10s} {r['seconds']:7.2f} s  "
                f"stages {r.get('stages', '-')}  moves {r.get('moves', '-')}  makespan "
                f"{r.get('makespan', '-')}  peak {r['peak']:.0f} MiB  "
                f"{'checked' if r['ok'] else 'FAILED ' + r.get('check', '')}"
            )
        results[n] = summarise(rows)
    return grid, results, instances


def alternatives(grid, instances, te_ns, highs_ns, limit):
    rows = []
    for n in sorted(set(te_ns) | set(highs_ns)):
        if n not in instances:
            continue
        st, gl = instances[n][0][1]
        base = run(grid, st, gl, time_limit_s=limit)
        variants = [("stages, min-cost flow (default)", base)]
        if n in highs_ns:
            variants.append(
                (
                    "stages, HiGHS LP (paper's form)",
                    run(grid, st, gl, time_limit_s=limit, solver="highs"),
                )
            )
        if n in te_ns:
            variants.append(
                (
                    "time-expanded, min-cost flow",
                    run(grid, st, gl, time_limit_s=limit, method="time-expanded"),
                )
            )
        for name, r in variants:
            say(
                f"  alternatives N={n} {name}: {r['status']} {r['seconds']:.2f} s "
                f"makespan {r.get('makespan', '-')} moves {r.get('moves', '-')}"
            )
            rows.append(
                [
                    n,
                    name,
                    r["status"] + ("" if r["ok"] or r["status"] == "limit" else " (check failed)"),
                    fmt(r["seconds"]),
                    r.get("stages") or "-",
                    r.get("moves", "-"),
                    r.get("makespan", "-"),
                    fmt(r["peak"], 0),
                    fmt(r["peak"] - r["baseline"], 0),
                ]
            )
    return rows


def warehouse(draws, limit, n_ps, overlapping_ps, n_robots=100):
    grid = read_grid(DATA / "warehouse-10-20-10-2-1.map")
    rc = grid.rows_cols
    start_pool = np.flatnonzero(rc[:, 1] < 25)
    goal_pool = np.flatnonzero((rc[:, 1] > 28) & (rc[:, 1] < 130))
    out = []
    for kind, ps in (("disjoint", n_ps), ("overlapping", overlapping_ps)):
        for n_p in ps:
            rows = []
            for d in range(draws):
                rng = np.random.default_rng(10_000 * n_p + d + (0 if kind == "disjoint" else 7))
                starts = rng.choice(start_pool, n_robots, replace=False)
                sizes = rng.integers(1, n_p + 1, n_robots)
                if kind == "disjoint":
                    cells = rng.choice(goal_pool, int(sizes.sum()), replace=False)
                    clauses = np.split(cells, np.cumsum(sizes)[:-1])
                else:
                    clauses = [rng.choice(goal_pool, k, replace=False) for k in sizes]
                r = run(grid, starts, clauses=clauses, time_limit_s=limit)
                rows.append(r)
                say(
                    f"  warehouse {kind} n_P={n_p:2d} draw {d}: {r['status']} "
                    f"{r['seconds']:.2f} s stages {r.get('stages', '-')} moves "
                    f"{r.get('moves', '-')} {'checked' if r['ok'] else 'FAILED'}"
                )
            out.append((kind, n_p, summarise(rows)))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="small run (N <= 500, 1 draw)")
    ap.add_argument("--ns", help="comma-separated team sizes")
    ap.add_argument("--draws", type=int, default=4, help="paper-style draws per N (default 4)")
    ap.add_argument("--time-limit", type=float, default=300.0, help="per instance (s)")
    ap.add_argument("--no-write", action="store_true", help="do not update bench/RESULTS.md")
    ap.add_argument("--one", metavar="JOB.json", help=argparse.SUPPRESS)  # a child process
    ap.add_argument("--tswap", action="store_true", help="only the side-by-side with TSWAP")
    ap.add_argument("--tswap-app", metavar="PATH", help="TSWAP's app (or PETRIPLAN_TSWAP_APP)")
    ap.add_argument("--seeds", type=int, default=3, help="--tswap: generator seeds (default 3)")
    ap.add_argument("--no-before", action="store_true", help="--tswap: skip --method stages")
    args = ap.parse_args(argv)
    if args.one:
        print(json.dumps(run_here(json.loads(Path(args.one).read_text()))), flush=True)
        return 0
    if not DATA.is_dir():
        print(f"the MovingAI data is not at {DATA}", file=sys.stderr)
        return 2
    if args.tswap:
        import _tswap

        body = _tswap.section(
            _tswap.tswap_app(args.tswap_app),
            list(range(1, args.seeds + 1)),
            not args.no_before,
            machine(),
        )
        print(body)
        if not args.no_write:
            update_section("scale_tswap", body)
        return 0
    if args.ns:
        ns = [int(x) for x in args.ns.split(",")]
    elif args.quick:
        ns = [10, 100, 500]
    else:
        ns = [10, 50, 100, 250, 500, 750, 1000, 2500, 3500, 5000, 7000]
    draws = 1 if args.quick else args.draws
    te_ns = [10, 100] if args.quick else [10, 100, 500, 1000]
    highs_ns = [10, 100] if args.quick else [10, 100, 500]
    n_ps = [1, 5, 10] if args.quick else list(range(1, 11))
    overlapping_ps = [5] if args.quick else [2, 5, 10]
    wh_draws = 1 if args.quick else 3

    # compile the numba kernels once (cached on disk for the child processes)
    plan_tapf(read_grid(DATA / "ht_chantry.map").team_model(np.arange(3)), np.arange(10, 13))

    say("ht_chantry TAPF")
    grid, results, instances = chantry(ns, draws, args.time_limit)
    say("alternatives")
    alt = alternatives(grid, instances, te_ns, highs_ns, args.time_limit)
    say("warehouse Boolean")
    wh = warehouse(wh_draws, args.time_limit, n_ps, overlapping_ps)

    rows = []
    for n, r in results.items():
        pub = PUBLISHED.get(n)
        rows.append(
            [
                n,
                r["n"],
                f"{r['success']:.0f}%",
                "-" if pub is None else f"{pub[4]}%",
                fmt(r["seconds"]),
                fmt(r["max_seconds"]),
                "-" if pub is None else fmt(pub[1]),
                fmt(r["stages"]),
                "-" if pub is None else fmt(pub[3]),
                fmt(r["moves"], 1),
                fmt(r["moves_ratio"], 3),
                "-" if pub is None else fmt(pub[2], 1),
                fmt(r["makespan"], 1),
                fmt(r["makespan_lb"], 1),
                fmt(r["peak"], 0),
                fmt(r["above"], 0),
            ]
        )
    t1 = table(
        [
            "robots",
            "instances",
            "success",
            "published success",
            "time s (mean)",
            "time s (max)",
            "published ILP s",
            "stages (mean)",
            "published s̄",
            "moves (mean)",
            "moves / bound",
            "published cost",
            "makespan (mean)",
            "makespan bound",
            "peak MiB",
            "above baseline MiB",
        ],
        rows,
    )
    t2 = table(
        [
            "robots",
            "method",
            "status",
            "time s",
            "stages",
            "moves",
            "makespan",
            "peak MiB",
            "above baseline MiB",
        ],
        alt,
    )
    wrows = [
        [
            kind,
            n_p,
            r["n"],
            f"{r['success']:.0f}%",
            fmt(r["seconds"]),
            fmt(r["stages"]),
            fmt(r["moves"], 1),
            fmt(r["makespan"], 1),
            fmt(r["peak"], 0),
            fmt(r["above"], 0),
        ]
        for kind, n_p, r in wh
    ]
    t3 = table(
        [
            "clauses",
            "n_P",
            "instances",
            "success",
            "time s (mean)",
            "stages (mean)",
            "moves (mean)",
            "makespan (mean)",
            "peak MiB",
            "above baseline MiB",
        ],
        wrows,
    )
    body = f"""## Large teams on MovingAI maps (`python bench/scale.py`)

Machine: {machine()}.  Per-instance time limit {args.time_limit:g} s; times are wall clock of
`plan_tapf` from the team model to its plan, in a fresh process per instance after a warm-up
solve that loads the numba kernels (compiling them the first time ever takes about 1.5 s more);
*peak MiB* is the process's peak RSS during the instance (VmHWM reset just before), *above
baseline* the part above its RSS before the instance (Python, numpy, scipy, numba, HiGHS).
Every plan was checked on the map (cell centres, free cells, 4-neighbour moves, no vertex or
swap conflict, starts, goals); *success* = found in time and checked.  Instances: the first N
agents of the shipped scenario files plus {draws} draw(s) of the paper's protocol (independent
starts and goals from the files' pooled cells, then free cells); published: arXiv 2506.04881v4,
mean of 20 draws, MATLAB intlinprog on a 16-core Ryzen 9 9950X.  *stages* = synchronisations
when executed stage by stage; *makespan* = unit steps after retiming (robots move every step as
early as the cell orders allow).  *moves / bound*: our moves over the cheapest transport that
ignores collisions (a lower bound for any plan); *makespan bound*: the farthest robot from every
goal or goal from every robot.  Our instances are not the paper's draws (it pooled 25 + 25
scenario files; two are shipped here), so costs compare only roughly.

### ht_chantry (7461 cells), anonymous goals, hard collision avoidance

{t1}

### Other solvers on the first-N instance

{t2}

### Warehouse (5699 cells), 100 robots, Boolean goal clauses

Published (same protocol, disjoint clauses): MILP 12.38-19.35 s, stages 5, success 100%, cost
6911.1 (n_P = 1) down to 3856.3 (n_P = 10).

{t3}
"""
    say(body)
    if not args.no_write:
        update_section("scale", body)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
