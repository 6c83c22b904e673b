"""Boolean-mission benchmark: model sizes and solve times on the shipped examples and on random
environments from 50 to 5000 cells with 1 to 50 robots.

For every instance, in one run: the LP relaxation's time (the floor), petriplan's default solve
(the 'entries' formulation, LP relaxation first), and the baseline it beats, the seed's
formulation solved directly as a MILP.  All at the same horizon k, chosen automatically by
petriplan (the examples are also run at the k their sources use).

    python bench/boolean.py [--quick] [--time-limit S] [--no-write]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from _results import machine, table, update_section

from petriplan.generate import random_scenario
from petriplan.geometry import decompose
from petriplan.petri import team_model
from petriplan.planners.boolean import (
    BooleanOptions,
    build_boolean_milp,
    horizon_bounds,
    plan_boolean,
    solve_at_horizon,
)
from petriplan.scenario import DecompositionOptions, load_scenario
from petriplan.solve import SolveOptions, solve
from petriplan.spec import parse, to_clauses

ROOT = Path(__file__).resolve().parent.parent


def fmt_s(x):
    return "-" if x is None else (f"{x:.4f}" if x < 1 else f"{x:.2f}")


def run_instance(label, scenario, spec_text, k, time_limit):
    d = decompose(scenario)
    m = team_model(d, scenario.robots)
    spec = parse(spec_text, scenario.region_names)
    cf = to_clauses(spec)
    solver = SolveOptions(time_limit_s=time_limit)
    t0 = time.perf_counter()
    auto = plan_boolean(m, spec, BooleanOptions(k=k, solver=solver))
    wall = time.perf_counter() - t0
    if not auto.status.has_plan:
        return [
            label,
            m.n_places,
            m.n_transitions,
            m.n_robots,
            "-",
            "-",
            "-",
            "-",
            "-",
            auto.status.value,
            "-",
            "-",
        ]
    kk = auto.k
    _, _, forb, _ = horizon_bounds(m, cf)
    ours, _, mine = solve_at_horizon(m, cf, kk, BooleanOptions(solver=solver), forb)
    lp = solve(ours.relaxed(), solver)
    seed, _ = build_boolean_milp(m, cf, kk, formulation="seed")
    base = solve(seed, SolveOptions(time_limit_s=time_limit, lp_first=False))
    st = ours.statistics()
    same = (
        base.objective is not None
        and mine.objective is not None
        and abs(base.objective - mine.objective) <= 1e-6 * max(1, abs(mine.objective))
    )
    base_txt = fmt_s(base.solve_seconds) + (
        "" if base.status.value == "optimal" else f" ({base.status.value})"
    )
    return [
        label,
        m.n_places,
        m.n_transitions,
        m.n_robots,
        kk,
        st["variables"],
        fmt_s(lp.solve_seconds),
        fmt_s(mine.solve_seconds),
        base_txt,
        mine.method.upper() if mine.method == "lp" else "MILP",
        "yes" if same else "no",
        fmt_s(wall),
    ]


def random_instances(quick):
    sizes = [(50, 1), (200, 10), (1000, 10), (1000, 50), (5000, 10), (5000, 50)]
    if quick:
        sizes = sizes[:3]
    out = []
    for cells, robots in sizes:
        # a W x H world on a unit grid (about `cells` free cells) with box obstacles
        h = max(5, int(round(np.sqrt(cells / 2))))
        w = int(round(cells / h / 0.9))
        s = random_scenario(
            cells + robots,
            width=w,
            height=h,
            n_obstacles=max(1, cells // 60),
            n_regions=6,
            n_robots=robots,
            obstacle_size=(1.0, max(1.5, h / 6)),
            region_radius=max(1.0, h / 10),
            axis_aligned=True,
            snap=1.0,
            decomposition=DecompositionOptions("rectangular", 1.0),
        )
        n = s.region_names
        if robots == 1:
            spec = f"{n[0]} & !{n[1]} & final({n[2]})"
        else:
            spec = f"{n[0]} & !{n[1]} & final({n[2]}) & final({n[3]}) & ({n[4]} | final({n[5]}))"
        out.append((f"random {w}x{h}", s, spec, None))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="small instances only")
    ap.add_argument("--time-limit", type=float, default=300.0, help="per solve, seconds")
    ap.add_argument("--no-write", action="store_true", help="do not update bench/RESULTS.md")
    args = ap.parse_args()

    seed = load_scenario(ROOT / "examples" / "seed.yaml")
    grid = load_scenario(ROOT / "examples" / "rmtool_grid.yaml")
    instances = [
        ("seed-like, k=10 (seed's k)", seed, seed.spec, 10),
        ("seed-like, automatic k", seed, seed.spec, None),
        ("RMTool grid, k=40 (RMTool's k)", grid, grid.spec, 40),
        ("RMTool grid, automatic k", grid, grid.spec, None),
        *random_instances(args.quick),
    ]
    headers = [
        "instance",
        "places",
        "transitions",
        "robots",
        "k",
        "variables",
        "LP floor s",
        "petriplan s",
        "seed MILP s",
        "settled by",
        "same optimum",
        "plan wall s",
    ]
    rows = []
    for label, s, spec, k in instances:
        row = run_instance(label, s, spec, k, args.time_limit)
        rows.append(row)
        print(" | ".join(str(c) for c in row), flush=True)
    body = "\n".join(
        [
            "## Boolean missions (`bench/boolean.py`)",
            "",
            f"Machine: {machine()}.  Solver times are HiGHS run times at the same k.",
            "*LP floor*: the LP relaxation alone.  *petriplan*: the default solve (the "
            "'entries' trajectory rows, LP relaxation first, MILP only if it is fractional).  "
            "*seed MILP*: the seed's printed formulation solved directly as a MILP, the "
            "baseline.  *plan wall*: the whole automatic planner (horizon search included).",
            "",
            table(headers, rows),
        ]
    )
    print()
    print(body)
    if not args.no_write:
        update_section("boolean", body)


if __name__ == "__main__":
    main()
