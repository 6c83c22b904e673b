"""How close does every decomposition x waypoint objective get to the true shortest path?

On random environments (a 20 x 10 workspace with 5 to 40 random convex obstacles: rotated
boxes and random polygons of 3 to 7 corners, none touching another), a random start and goal in
free space (in one connected part, at least 5 apart), for every decomposition: route the robot
(``petriplan.paths.route``, Dijkstra, default cost) and optimise the crossings with every
objective.  The path length is divided by the exact Euclidean shortest path in free space,
computed independently by a visibility graph (``petriplan.paths.visibility``).  Reported: the
ratio's median, 90th percentile and maximum, and the optimisation time (the corridor's waypoint
problem alone).  A point robot (radius 0).

    python bench/paths.py              # 200 environments (about 20 minutes on 2 cores)
    python bench/paths.py --envs 20    # quick look
    python bench/paths.py --figures    # only the pictures docs/img/paths_*.png|gif

Writes the ``paths`` section of bench/RESULTS.md and the table of README.md's "Paths" section.
"""

from __future__ import annotations

import argparse
import re
import sys
import time
from pathlib import Path

import numpy as np
import shapely
from _results import machine, table, update_section  # noqa: E402  (puts the repo on the path)
from shapely.geometry import Polygon, box

from petriplan.files.atomic import write_text
from petriplan.geometry import METHODS, decompose
from petriplan.paths.optimize import OBJECTIVES, optimize_waypoints, waypoint_corridor
from petriplan.paths.route import ROUTE_COSTS, route, route_scenario
from petriplan.paths.visibility import shortest_path
from petriplan.scenario import Scenario
from petriplan.scenario.generate import random_free_points

README = Path(__file__).resolve().parent.parent / "README.md"
BEGIN, END = "<!-- PATHS-BENCH-BEGIN -->", "<!-- PATHS-BENCH-END -->"


def random_obstacle(rng: np.random.Generator, width: float, height: float) -> Polygon:
    r = rng.uniform(0.4, 1.5)
    cx, cy = rng.uniform(r, width - r), rng.uniform(r, height - r)
    if rng.random() < 0.4:  # a rotated box
        w, h = rng.uniform(0.3, 1.0, size=2) * r * 2
        angle = rng.uniform(0, np.pi)
        corners = np.array([[-w, -h], [w, -h], [w, h], [-w, h]]) / 2
        rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
        pts = corners @ rot.T + [cx, cy]
    else:
        n = int(rng.integers(3, 8))
        angles = np.sort(rng.uniform(0, 2 * np.pi, size=n))
        radii = r * rng.uniform(0.5, 1.0, size=n)
        pts = np.c_[cx + radii * np.cos(angles), cy + radii * np.sin(angles)]
    return shapely.normalize(Polygon(pts).convex_hull)


def random_environment(seed: int, width: float = 20.0, height: float = 10.0):
    """A scenario with random obstacles and two points (start, goal) of one free component."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(5, 41))
    ws = box(0, 0, width, height)
    inner = ws.buffer(-0.05)
    obstacles: list[Polygon] = []
    tries = 0
    while len(obstacles) < n and tries < 100 * n:
        tries += 1
        o = random_obstacle(rng, width, height)
        if o.area > 1e-3 and inner.contains(o) and all(o.distance(p) > 0.1 for p in obstacles):
            obstacles.append(o)
    free = ws.difference(shapely.union_all(obstacles))
    while True:
        pts = random_free_points(rng, free, 2, margin=0.02)
        if np.linalg.norm(pts[1] - pts[0]) < 5.0:
            continue
        ref = shortest_path(free, pts[0], pts[1])
        if ref.found:
            break
    pts.setflags(write=False)
    scenario = Scenario(
        name=f"env{seed}",
        workspace=ws,
        obstacles=tuple(obstacles),
        region_names=(),
        region_polygons=(),
        robots=pts,
        source=f"<env{seed}>",
    )
    return scenario, ref


def run(n_envs: int, seed: int):
    ratios = {(m, o): [] for m in METHODS for o in OBJECTIVES}
    times = {(m, o): [] for m in METHODS for o in OBJECTIVES}
    cost_ratios = {c: [] for c in ROUTE_COSTS}
    cells = {m: [] for m in METHODS}
    decomp_s = {m: [] for m in METHODS}
    route_s = {m: [] for m in METHODS}
    obstacles = []
    for e in range(n_envs):
        scenario, ref = random_environment(seed + e)
        obstacles.append(len(scenario.obstacles))
        start, goal = scenario.robots
        for m in METHODS:
            t0 = time.perf_counter()
            d = decompose(scenario, m)
            t1 = time.perf_counter()
            r = route(d, start, goal)
            t2 = time.perf_counter()
            cells[m].append(d.n_cells)
            decomp_s[m].append(t1 - t0)
            route_s[m].append(t2 - t1)
            corridor = waypoint_corridor(d, r.cells, start, goal)
            for o in OBJECTIVES:
                res = optimize_waypoints(corridor, o)
                ratios[m, o].append(res.length / ref.length)
                times[m, o].append(res.seconds)
            if m == "triangular":
                for c in ROUTE_COSTS:
                    rc = route(d, start, goal, cost=c, smooth="euclid")
                    cost_ratios[c].append(rc.length / ref.length)
        if (e + 1) % 10 == 0:
            print(f"  {e + 1}/{n_envs} environments", file=sys.stderr, flush=True)
    return ratios, times, cost_ratios, cells, decomp_s, route_s, obstacles


def _fmt_ratio(v: float) -> str:
    return f"{v:.3f}"


def report(n_envs, ratios, times, cost_ratios, cells, decomp_s, route_s, obstacles) -> str:
    rows = []
    for m in METHODS:
        for o in OBJECTIVES:
            a = np.asarray(ratios[m, o])
            t = np.asarray(times[m, o]) * 1e3
            rows.append(
                [
                    m,
                    f"`{o}`",
                    _fmt_ratio(np.median(a)),
                    _fmt_ratio(np.percentile(a, 90)),
                    _fmt_ratio(a.max()),
                    f"{np.median(t):.2f}",
                    f"{t.max():.1f}",
                ]
            )
    main = table(
        [
            "decomposition",
            "objective",
            "median",
            "p90",
            "max",
            "median ms",
            "max ms",
        ],
        rows,
    )
    dec_rows = [
        [
            m,
            f"{np.median(cells[m]):.0f}",
            f"{max(cells[m])}",
            f"{1e3 * np.median(decomp_s[m]):.0f}",
            f"{1e3 * np.median(route_s[m]):.1f}",
        ]
        for m in METHODS
    ]
    dec = table(
        ["decomposition", "median cells", "max cells", "decompose ms", "route ms"], dec_rows
    )
    cost_rows = [
        [
            f"`{c}`",
            _fmt_ratio(np.median(cost_ratios[c])),
            _fmt_ratio(np.percentile(cost_ratios[c], 90)),
            _fmt_ratio(max(cost_ratios[c])),
        ]
        for c in ROUTE_COSTS
    ]
    costs = table(["route cost", "median", "p90", "max"], cost_rows)
    return (
        f"{n_envs} random environments ({min(obstacles)} to {max(obstacles)} obstacles, median "
        f"{np.median(obstacles):.0f}), a point robot; path length / exact shortest path "
        "(visibility graph), and the time of the waypoint optimisation alone.\n\n"
        + main
        + "\n\nCells and times (medians over the environments):\n\n"
        + dec
        + "\n\nThe route's cost on the triangular decomposition, each with `euclid`:\n\n"
        + costs
        + "\n"
    )


def update_readme(body: str) -> None:
    if not README.exists():
        return
    text = README.read_text()
    if BEGIN not in text or END not in text:
        return
    pattern = re.compile(re.escape(BEGIN) + r".*?" + re.escape(END), re.S)
    text = pattern.sub(lambda _m: f"{BEGIN}\n{body.rstrip()}\n{END}", text)
    write_text(README, text)


IMG = Path(__file__).resolve().parent.parent / "docs" / "img"


def figures() -> None:
    """The pictures of docs/paths.md."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from petriplan.files.atomic import atomic_path
    from petriplan.paths.robots import CarLike, PurePursuit, Unicycle, time_law, track
    from petriplan.pipeline import plan_mission
    from petriplan.scenario import load_scenario
    from petriplan.viz.animate import animate_plan
    from petriplan.viz.plot2d import draw_plan
    from petriplan.viz.robots import plot_tracking

    root = Path(__file__).resolve().parent.parent
    seed = load_scenario(root / "examples" / "seed.yaml")
    IMG.mkdir(parents=True, exist_ok=True)

    # 1. the five decompositions of the seed's example
    fig, axes = plt.subplots(3, 2, figsize=(12, 10))
    for ax, m in zip(axes.ravel(), METHODS, strict=False):
        d = decompose(seed, m)
        draw_plan(ax, seed, None, None, f"{m}: {d.n_cells} cells")
        for cell in d.cells:
            xy = np.asarray(cell.exterior.coords)
            ax.plot(xy[:, 0], xy[:, 1], color="#707070", lw=0.5, zorder=1)
    # the last panel: one route, every objective, on the triangular cells
    ax = axes.ravel()[-1]
    d = decompose(seed, "triangular")
    start, goal = np.array([1.0, 1.0]), np.array([19.0, 9.0])
    r = route(d, start, goal)
    draw_plan(ax, seed, d, None, "one route, every objective (triangular cells)")
    corridor = waypoint_corridor(d, r.cells, start, goal)
    colours = {
        "midpoint": "#999999",
        "l1": "#4e79a7",
        "l2sq": "#59a14f",
        "linf": "#f28e2b",
        "euclid": "#e15759",
    }
    for o in OBJECTIVES:
        res = optimize_waypoints(corridor, o)
        p = res.trajectory.points
        ax.plot(
            p[:, 0], p[:, 1], "-", color=colours[o], lw=1.6, zorder=5, label=f"{o} {res.length:.2f}"
        )
    ref = shortest_path(seed.free_space, start, goal)
    ax.plot(
        ref.points[:, 0],
        ref.points[:, 1],
        ":",
        color="black",
        lw=1.2,
        zorder=6,
        label=f"shortest {ref.length:.2f}",
    )
    ax.legend(loc="lower right", fontsize=7, framealpha=0.9)
    fig.tight_layout()
    with atomic_path(IMG / "paths_decompositions.png") as tmp:
        fig.savefig(tmp, dpi=90, format="png")
    plt.close(fig)

    # 2. one random environment: every decomposition's euclid route against the optimum
    scenario, ref = random_environment(20170010)
    start, goal = scenario.robots
    fig, axes = plt.subplots(3, 2, figsize=(12, 10))
    for ax, m in zip(axes.ravel(), METHODS, strict=False):
        d = decompose(scenario, m)
        rr = route(d, start, goal)
        cor = waypoint_corridor(d, rr.cells, start, goal)
        mid = optimize_waypoints(cor, "midpoint")
        best = optimize_waypoints(cor, "euclid")
        draw_plan(
            ax,
            scenario,
            d if d.n_cells < 3000 else None,
            None,
            f"{m} ({d.n_cells} cells): midpoint {mid.length / ref.length:.3f}, "
            f"euclid {best.length / ref.length:.3f} x optimum",
        )
        for res, colour in ((mid, "#999999"), (best, "#e15759")):
            p = res.trajectory.points
            ax.plot(p[:, 0], p[:, 1], "-", color=colour, lw=1.6, zorder=5)
        ax.plot(ref.points[:, 0], ref.points[:, 1], ":", color="black", lw=1.2, zorder=6)
    ax = axes.ravel()[-1]
    ax.axis("off")
    ax.text(
        0.05,
        0.5,
        "grey: midpoints\nred: euclid\ndotted: shortest path\n(visibility graph)",
        fontsize=12,
        va="center",
    )
    fig.tight_layout()
    with atomic_path(IMG / "paths_random.png") as tmp:
        fig.savefig(tmp, dpi=90, format="png")
    plt.close(fig)

    # 3. the seed's mission with euclid waypoints, animated
    res = plan_mission(seed, smooth="euclid")
    law = time_law(res.trajectories, 1.0, "synchronised")
    animate_plan(
        IMG / "paths_seed.gif",
        seed,
        law,
        decomposition=res.decomposition,
        k=res.plan.k,
        fps=8,
        max_frames=120,
        title=f"seed: {res.spec_text} (euclid waypoints)",
    )

    # 4. a unicycle and a car following a route
    rr = route_scenario(seed, [1, 1], [19, 9], smooth="euclid", radius=0.3)
    rr2 = route_scenario(seed, [2.5, 9], [15, 1], smooth="euclid", radius=0.3)
    ctl = PurePursuit(lookahead_m=0.6)
    runs = [
        track(rr.trajectory.points, Unicycle(), ctl),
        track(rr2.trajectory.points, CarLike(wheelbase_m=0.5, max_steer_rad=0.4), ctl),
    ]
    plot_tracking(
        IMG / "paths_robots.png",
        seed,
        runs,
        decomposition=rr.decomposition,
        title="pure pursuit: a unicycle and a car-like robot (radius 0.3) on euclid routes",
    )
    print(f"wrote {IMG}/paths_*.png, paths_seed.gif")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--envs", type=int, default=200)
    ap.add_argument("--seed", type=int, default=20170000)
    ap.add_argument("--no-write", action="store_true", help="print only")
    ap.add_argument("--figures", action="store_true", help="only draw docs/img/paths_*")
    args = ap.parse_args()
    if args.figures:
        figures()
        return
    t0 = time.perf_counter()
    results = run(args.envs, args.seed)
    body = report(args.envs, *results)
    wall = time.perf_counter() - t0
    print(body)
    print(f"({wall:.0f} s)")
    if not args.no_write:
        section = (
            "## Paths (`python bench/paths.py`)\n\n"
            + body
            + f"\nMachine: {machine()}; {wall:.0f} s in all.\n"
        )
        update_section("paths", section)
        update_readme(body)


if __name__ == "__main__":
    main()
