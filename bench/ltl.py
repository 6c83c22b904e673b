"""LTL benchmark: the transition-system x Büchi baseline beside the Petri-net planner, in one
run, on the seed-like example, RMTool's LTL examples and a growing family (1 to 6 robots, 50 to
500 cells), up to where the baseline hits its cap.

Every measurement runs in its own process (so peak memory is the planner's own): the scenario
is decomposed, the automaton translated (Spot) and HiGHS warmed up before the clock starts;
the time is the planner's alone, the memory the growth of the process's peak RSS while it ran.

    python bench/ltl.py [--quick] [--no-write] [--baseline-time S] [--baseline-memory MB]
"""

from __future__ import annotations

import resource
import sys
import time
from pathlib import Path

from _results import bench_parser, machine, run_worker, served_worker, table, update_section

ROOT = Path(__file__).resolve().parent.parent

SEED_MISSIONS = [
    ("visit Y1 then Y3, never Y2", "F (Y1 & F Y3) & G !Y2"),
    ("seed's mission as LTL", "G !Y2 & F Y1 & F G (Y3 & Y4 & Y5 & !Y1)"),
    ("Y3, Y4, Y5 in any order, never Y2", "F Y3 & F Y4 & F Y5 & G !Y2"),
]
RMTOOL = [
    (
        "env_test (RMTool's mission)",
        "ltl_rmtool_env_test.yaml",
        "F y3 & F y4 & G!(y1 | y2 | y5 | y6)",
    ),
    ("env_test (y2, y6 allowed)", "ltl_rmtool_env_test.yaml", "F y3 & F y4 & G!(y1 | y5)"),
    ("exemplu1", "ltl_rmtool_exemplu1.yaml", "F (y1 & y2 & y3) & !(y1 | y2) U (y1 & y2)"),
    ("exemplu2", "ltl_rmtool_exemplu2.yaml", "F (y2 & y4) & !(y2 & y4) U (y1 & y3)"),
    (
        "exemplu5 (lasso)",
        "ltl_rmtool_exemplu5.yaml",
        "G (F y1 & F y2 & F y3 & F y4) & G !y7 & F G (y5 & y6)",
    ),
]
FAMILY_SIZES = [(10, 5), (10, 10), (20, 10), (25, 20)]  # about 50, 100, 200, 500 cells
FAMILY_MISSION = "F (R1 & F R2) & G !R3"


# --------------------------------------------------------------------------------------------
# worker: one measurement in a fresh process


def _rss_mb() -> float:
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    import os

    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


def _scenario(spec: dict):
    from petriplan.scenario import DecompositionOptions, load_scenario
    from petriplan.scenario.generate import random_free_points, random_scenario

    if spec["kind"] == "file":
        sc = load_scenario(ROOT / "examples" / spec["file"])
        n = spec.get("robots")
        if n is not None and n != sc.n_robots:
            import dataclasses

            import numpy as np

            if n <= sc.n_robots:
                robots = sc.robots[:n]
            else:
                import shapely

                rng = np.random.default_rng(n)
                away = sc.free_space.difference(shapely.union_all(sc.region_polygons).buffer(0.2))
                extra = random_free_points(rng, away, n - sc.n_robots, margin=0.3)
                robots = np.vstack([sc.robots, extra])
            robots = np.array(robots)
            robots.setflags(write=False)
            sc = dataclasses.replace(sc, robots=robots)
        return sc
    w, h = spec["size"]
    return random_scenario(
        spec["seed"],
        width=w,
        height=h,
        n_obstacles=max(1, (w * h) // 40),
        n_regions=3,
        n_robots=spec["robots"],
        obstacle_size=(1, 3),
        region_radius=1,
        axis_aligned=True,
        snap=1,
        decomposition=DecompositionOptions("rectangular", 1.0),
        name=f"random {w}x{h}",
    )


PETRI_REPEATS = 5


def worker(spec: dict) -> dict:
    from petriplan.geometry import decompose
    from petriplan.petri import team_model
    from petriplan.planners.temporal.petri import LtlPetriOptions, plan_ltl_petri
    from petriplan.planners.temporal.product import ProductOptions, plan_product
    from petriplan.planners.temporal.stats import ProductStats
    from petriplan.solve import MilpProblem, solve
    from petriplan.spec.ltl import ltl_automaton, parse_ltl

    sc = _scenario(spec)
    dec = decompose(sc)
    model = team_model(dec, sc.robots)
    t0 = time.perf_counter()
    aut = ltl_automaton(parse_ltl(spec["formula"], sc.region_names))
    t_aut = time.perf_counter() - t0
    # warm HiGHS up (its first instance prints a banner and loads)
    import numpy as np
    import scipy.sparse as sp

    solve(
        MilpProblem(
            np.ones(1),
            sp.csr_matrix(np.ones((1, 1))),
            np.ones(1),
            np.full(1, 2.0),
            np.zeros(1),
            np.full(1, 3.0),
            np.ones(1, dtype=bool),
        )
    )
    before = _rss_mb()
    t0 = time.perf_counter()
    if spec["planner"] == "product":
        plan = plan_product(
            model,
            aut,
            ProductOptions(
                symmetric=spec.get("symmetric", True),
                time_limit_s=spec["time_limit"],
                max_memory_mb=spec["memory"],
                max_states=spec["max_states"],
            ),
        )
        seconds = time.perf_counter() - t0
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    else:
        plan = plan_ltl_petri(model, aut, LtlPetriOptions())
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        # milliseconds: the median of PETRI_REPEATS runs, each on a freshly built team model
        # (the first run also pays the process's one-time lazy imports)
        times = [time.perf_counter() - t0]
        for _ in range(PETRI_REPEATS - 1):
            fresh = team_model(dec, sc.robots)
            t1 = time.perf_counter()
            plan_ltl_petri(fresh, aut, LtlPetriOptions())
            times.append(time.perf_counter() - t1)
        seconds = float(np.median(times))
    st = plan.stats
    size = st.size if isinstance(st, ProductStats) else None
    return {
        "cells": model.n_places,
        "transitions": model.n_transitions,
        "robots": model.n_robots,
        "automaton_states": aut.n_states,
        "automaton_seconds": t_aut,
        "status": plan.status.value,
        "method": plan.method,
        "seconds": seconds,
        "memory_mb": max(0.0, peak - before),
        "peak_rss_mb": peak,
        "product_states": size.product_states if size is not None else None,
        "product_edges": size.product_edges if size is not None else None,
        "team_states": size.team_states if size is not None else None,
        "memory_mb_estimated": st.memory_mb_estimated if isinstance(st, ProductStats) else None,
        "distance": st.metrics.distance if st.metrics is not None else None,
        "cycle_distance": st.cycle.distance if st.cycle is not None else None,
        "lasso": bool(plan.has_plan and plan.is_lasso),
        "k": plan.k,
        "variables": st.milp.variables if st.milp is not None else None,
        "message": plan.message,
    }


def measure(spec: dict, timeout: float) -> dict:
    return run_worker(__file__, spec, timeout)


# --------------------------------------------------------------------------------------------
# driver


def fmt_s(x):
    if x is None:
        return "-"
    return f"{x:.4f}" if x < 1 else f"{x:.2f}"


def fmt_n(x):
    return "-" if x is None else f"{int(x):,}"


def fmt_d(x):
    return "-" if x is None else f"{x:.2f}"


def _row(label, base, mine, base_label=None):
    ok_b = base.get("status") in ("optimal", "feasible", "infeasible")
    ok_m = mine.get("status") in ("optimal", "feasible", "infeasible")
    agree = "-"
    if ok_b and ok_m:
        same = (base["status"] == "infeasible") == (mine["status"] == "infeasible")
        agree = "yes" if same else "NO"
    speed = "-"
    if ok_b and ok_m and mine.get("seconds"):
        speed = f"{base['seconds'] / mine['seconds']:,.0f}x"
    elif base.get("status", "").startswith(("limit", "timeout")) and ok_m:
        speed = f"> {base.get('seconds', 0) / mine['seconds']:,.0f}x (cap)"

    def dist(r):
        if r.get("distance") is None:
            return r.get("status", "-")
        d = r["distance"] + (r.get("cycle_distance") or 0.0)
        return fmt_d(d) + (" (lasso)" if r.get("lasso") else "")

    bstat = base.get("status", "-")
    if bstat == "limit":
        bstat = "cap: " + base.get("message", "").split("stopped at ")[-1].split(";")[0]
    return [
        label,
        fmt_n(mine.get("cells") or base.get("cells")),
        mine.get("robots") or base.get("robots") or "-",
        mine.get("automaton_states") or base.get("automaton_states") or "-",
        base_label or "symmetric",
        bstat,
        fmt_n(base.get("product_states")),
        fmt_n(base.get("product_edges")),
        fmt_s(base.get("seconds")),
        fmt_d(base.get("memory_mb")),
        mine.get("status", "-")
        + (f" ({mine['method'].replace('ltl-petri-', '')})" if mine.get("method") else ""),
        fmt_s(mine.get("seconds")),
        fmt_d(mine.get("memory_mb")),
        dist(base),
        dist(mine),
        agree,
        speed,
    ]


HEADERS = [
    "instance",
    "cells",
    "robots",
    "aut. states",
    "product",
    "baseline",
    "product states",
    "product edges",
    "baseline s",
    "baseline MB",
    "Petri net",
    "Petri s",
    "Petri MB",
    "baseline cost",
    "Petri cost",
    "agree",
    "speed-up",
]


def main() -> None:
    ap = bench_parser(300.0)
    ap.add_argument("--baseline-memory", type=float, default=4096.0)
    ap.add_argument("--baseline-states", type=int, default=20_000_000)
    args = ap.parse_args()
    if served_worker(args, worker):
        return
    caps = {
        "time_limit": args.baseline_time,
        "memory": args.baseline_memory,
        "max_states": args.baseline_states,
    }
    timeout = args.baseline_time + 120
    rows = []
    seed3 = []  # (mission, symmetric baseline, labelled baseline, Petri net) at 3 robots

    def run(label, spec, labelled=False):
        mine = measure({**spec, "planner": "petri"}, timeout)
        base = measure({**spec, "planner": "product", **caps}, timeout)
        rows.append(_row(label, base, mine))
        print(" | ".join(str(c) for c in rows[-1]), flush=True)
        if labelled:
            lab = measure({**spec, "planner": "product", "symmetric": False, **caps}, timeout)
            rows.append(_row(label, lab, mine, base_label="labelled"))
            print(" | ".join(str(c) for c in rows[-1]), flush=True)
            seed3.append((label, base, lab, mine))
        return base

    # the seed-like example
    team_sizes = [1, 2, 3] if args.quick else [1, 2, 3, 4, 5]
    for name, formula in SEED_MISSIONS[: 1 if args.quick else None]:
        for n in team_sizes:
            spec = {"kind": "file", "file": "seed.yaml", "robots": n, "formula": formula}
            base = run(f"seed-like: {name}", spec, labelled=(n == 3))
            if base.get("status") in ("limit", "timeout"):
                break
    # RMTool's LTL examples
    for name, file, formula in RMTOOL[: 2 if args.quick else None]:
        run(f"RMTool {name}", {"kind": "file", "file": file, "formula": formula})
    # the growing family
    sizes = FAMILY_SIZES[:2] if args.quick else FAMILY_SIZES
    for w, h in sizes:
        capped = None
        for n in range(1, (4 if args.quick else 6) + 1):
            spec = {
                "kind": "random",
                "size": [w, h],
                "seed": 100 + w * h,
                "robots": n,
                "formula": FAMILY_MISSION,
            }
            label = f"random {w}x{h}: {FAMILY_MISSION}"
            if capped is not None:
                mine = measure({**spec, "planner": "petri"}, timeout)
                base = {"status": f"not run (cap at {capped} robots)"}
                rows.append(_row(label, base, mine))
                print(" | ".join(str(c) for c in rows[-1]), flush=True)
                continue
            base = run(label, spec)
            if base.get("status") in ("limit", "timeout") or str(base.get("status")).startswith(
                "error"
            ):
                capped = n
    body = (
        "## LTL missions (`bench/ltl.py`)\n\n"
        f"Machine: {machine()}; Spot {_spot_version()}.  Each planner runs alone in a fresh "
        "process; *s* is the planner's wall-clock time (automaton translated and HiGHS warmed "
        f"up before; the Petri net's: the median of {PETRI_REPEATS} runs on freshly built team "
        "models, the baseline's: one run), *MB* the growth of the process's peak RSS while it "
        "ran.  Baseline caps: "
        f"{args.baseline_states:,} product states, {args.baseline_memory:g} MB (estimated "
        f"arrays), {args.baseline_time:g} s.  *symmetric*: team states are multisets (sound for "
        "identical robots); *labelled*: the classical synchronous product of every robot's "
        "transition system.  *cost*: travelled distance (prefix plus one period of the cycle "
        "for a lasso); the baseline's is the optimum over all plans, the Petri net's is "
        "sound, not proven optimal (stages: the cheapest over the automaton runs tried)."
        "  The Petri net minimises the seed's objective, distance + 1000 x congestion (the most "
        "entries into one cell), the baseline distance alone: where the Petri net's distance is "
        "longer (random 10x5) its plan enters no cell twice, and with mu = 0 it finds the "
        "baseline's distance.  "
        "*agree*: both say feasible, or both infeasible.\n\n" + table(HEADERS, rows)
    )
    body += _seed3_section(seed3)
    print(body)
    if not args.no_write:
        update_section("ltl", body)


def _seed3_section(seed3: list) -> str:
    """The speed-ups at 3 robots on the seed-like example ("" when it was not run)."""
    lines = [
        f"* {label.split(': ', 1)[-1]}: Petri net {mine['seconds'] * 1000:.1f} ms; "
        f"symmetric product {_ratio(base, mine)}; labelled product {_ratio(lab, mine)}"
        for label, base, lab, mine in seed3
    ]
    if not lines:
        return ""
    return "\n\nAt 3 robots on the seed-like example (the target is >= 1000x):\n\n" + "\n".join(
        lines
    )


def _ratio(b: dict, mine: dict) -> str:
    t = b.get("seconds", 0.0)
    if b.get("status") in ("optimal", "feasible", "infeasible"):
        return f"{t:.2f} s, {t / mine['seconds']:,.0f}x"
    return f"{b.get('status')} after {t:.1f} s, > {t / mine['seconds']:,.0f}x"


def _spot_version() -> str:
    try:
        import spot

        return spot.version()
    except ImportError:  # pragma: no cover
        return "missing"


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    main()
