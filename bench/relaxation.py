"""The horizon-free relaxation with and without the walk bound (firing counts <= team size),
side by side in one run, on a family of random environments.

In every optimal plan each robot fires each transition at most once (costs are symmetric:
see petriplan.planners.boolean.milp), so the relaxation may bound its integer firing counts by
the team size N without losing its lower-bound property.  Unbounded integer domains cost HiGHS
about 0.2 s in root reduced-cost fixing even on tiny models, and the bounded relaxation is
tighter.  (When HiGHS misses the relaxation's budget on the bounded model, the planner tries
the unbounded one once: its search sometimes gets lucky where the bounded one does not.)
This script plans the same missions both ways (petriplan's whole planner, automatic k; the
unbounded column never uses the bound) and reports the wall time, the objective and what
settled the plan.

    python bench/relaxation.py [--quick] [--no-write]
"""

from __future__ import annotations

import argparse
import time

from _results import machine, table, update_section
from boolean import random_instance

from petriplan.geometry import decompose
from petriplan.petri import team_model
from petriplan.planners.boolean import BooleanOptions, plan_boolean
from petriplan.spec import parse


def instance(cells: int, robots: int, seed: int):
    s, spec, _label = random_instance(cells, robots, seed * 1000 + cells)
    return s, spec


def run(model, spec, bound: bool) -> tuple[float, object]:
    t0 = time.perf_counter()
    plan = plan_boolean(model, spec, BooleanOptions(walk_bound=bound))
    return time.perf_counter() - t0, plan


def describe(plan) -> tuple[str, str]:
    if not plan.status.has_plan:
        return plan.status.value, "-"
    st = plan.stats
    every = " (every k)" if st.search is not None and st.search.optimal_for_every_k else ""
    return f"{st.metrics.objective:.6g}", (st.solved_by or plan.method) + every


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="small instances only")
    ap.add_argument("--no-write", action="store_true", help="do not update bench/RESULTS.md")
    args = ap.parse_args()
    family = (
        [(200, 10, 6), (1000, 10, 6)]
        if args.quick
        else [(50, 1, 4), (200, 10, 6), (1000, 10, 6), (5000, 50, 3)]
    )
    headers = [
        "cells",
        "robots",
        "seed",
        "bounded s",
        "unbounded s",
        "bounded objective",
        "unbounded objective",
        "bounded settled by",
        "unbounded settled by",
    ]
    rows = []
    totals = {}
    for cells, robots, seeds in family:
        for seed in range(1, seeds + 1):
            s, text = instance(cells, robots, seed)
            model = team_model(decompose(s), s.robots)
            spec = parse(text, s.region_names)
            tb, pb = run(model, spec, True)
            tu, pu = run(model, spec, False)
            ob, sb = describe(pb)
            ou, su = describe(pu)
            key = f"{cells} cells, {robots} robots"
            a, b = totals.get(key, (0.0, 0.0))
            totals[key] = (a + tb, b + tu)
            rows.append([model.n_places, robots, seed, f"{tb:.3f}", f"{tu:.3f}", ob, ou, sb, su])
            print(" | ".join(str(c) for c in rows[-1]), flush=True)
    summary = "\n".join(
        f"* {k}: bounded {a:.2f} s in total, unbounded {b:.2f} s ({b / max(a, 1e-9):.1f}x)"
        for k, (a, b) in totals.items()
    )
    body = (
        "## Horizon-free relaxation: walk bound (`bench/relaxation.py`)\n\n"
        f"Machine: {machine()}.  petriplan's whole Boolean planner (automatic k) on random "
        "rectangular-grid environments, with the relaxation's firing counts bounded by the "
        "team size (the default) and unbounded, in one run.\n\n"
        + table(headers, rows)
        + "\n\n"
        + summary
    )
    print(body)
    if not args.no_write:
        update_section("relaxation", body)


if __name__ == "__main__":
    main()
