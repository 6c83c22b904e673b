"""Boolean-mission benchmark: model sizes and solve times on the shipped examples and on random
environments from 50 to 5000 cells with 1 to 50 robots.

For every instance, in one run: petriplan's planner (automatic k unless the source fixes one),
the baseline it beats (the seed's formulation solved directly as one MILP at the same k), and
the LP relaxation of that MILP (the floor).

    python bench/boolean.py [--quick] [--time-limit S] [--no-write]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from _results import machine, table, update_section

from petriplan.geometry import decompose
from petriplan.petri import team_model
from petriplan.planners.boolean import BooleanOptions, build_boolean_milp, plan_boolean
from petriplan.scenario import DecompositionOptions, load_scenario
from petriplan.scenario.generate import random_scenario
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
    plan = plan_boolean(m, spec, BooleanOptions(k=k, solver=solver))
    wall = time.perf_counter() - t0
    solve_s = sum(a.seconds for a in plan.attempts)
    row = [label, m.n_places, m.n_transitions, m.n_robots]
    if not plan.status.has_plan:
        return row + ["-", "-", "-", fmt_s(solve_s), "-", plan.status.value, "-", fmt_s(wall)]
    kk = plan.k
    seed, _ = build_boolean_milp(m, cf, kk, formulation="seed")
    lp = solve(seed.relaxed(), solver)
    base = solve(seed, SolveOptions(time_limit_s=time_limit, lp_first=False))
    st = plan.stats
    if base.objective is None:
        same = "baseline found none"
    elif abs(base.objective - plan.objective) <= 1e-6 * max(1, abs(plan.objective)):
        same = "yes"
    else:
        same = "petriplan better" if plan.objective < base.objective else "no"
    base_txt = fmt_s(base.solve_seconds)
    if base.status.value != "optimal":
        base_txt += f" ({base.status.value})"
    return row + [
        kk,
        st.milp.variables,
        fmt_s(lp.solve_seconds),
        fmt_s(solve_s),
        base_txt,
        st.solved_by,
        same,
        fmt_s(wall),
    ]


def random_instance(cells: int, robots: int, rng):
    """A W x H world on a unit grid (about ``cells`` free cells) with box obstacles, six
    regions and ``robots`` robots, and its mission."""
    h = max(5, int(round(np.sqrt(cells / 2))))
    w = int(round(cells / h / 0.9))
    s = random_scenario(
        rng,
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
    return s, spec, f"random {w}x{h}"


def random_instances(quick):
    sizes = [(50, 1), (200, 10), (1000, 10), (1000, 50), (5000, 10), (5000, 50)]
    if quick:
        sizes = sizes[:3]
    out = []
    for cells, robots in sizes:
        s, spec, label = random_instance(cells, robots, cells + robots)
        out.append((label, s, spec, None))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="small instances only")
    ap.add_argument("--time-limit", type=float, default=300.0, help="per solve, seconds")
    ap.add_argument("--no-write", action="store_true", help="do not update bench/RESULTS.md")
    args = ap.parse_args()

    seed = load_scenario(ROOT / "examples" / "seed.yaml")
    grid = load_scenario(ROOT / "examples" / "rmtool_grid.yaml")
    lab = load_scenario(ROOT / "examples" / "lab3d.yaml")
    instances = [
        ("seed-like, k=10 (seed's k)", seed, seed.spec, 10),
        ("seed-like, automatic k", seed, seed.spec, None),
        ("RMTool grid, k=40 (RMTool's k)", grid, grid.spec, 40),
        ("RMTool grid, automatic k", grid, grid.spec, None),
        ("3D lab (prisms), automatic k", lab, lab.spec, None),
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
        "petriplan solver s",
        "seed MILP s",
        "petriplan settled by",
        "same optimum",
        "petriplan wall s",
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
            f"Machine: {machine()}.",
            "*petriplan solver*: HiGHS time of every solve petriplan made (the horizon-free "
            "relaxation, then k-step MILPs only if it could not be realised); *petriplan wall*: "
            "the whole planner.  *seed MILP*: the seed's printed formulation at petriplan's k, "
            "solved directly as one MILP (the baseline); *LP floor*: its LP relaxation.  *same "
            "optimum*: both objectives agree.",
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
