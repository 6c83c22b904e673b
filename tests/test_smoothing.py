"""Waypoint optimisation: every objective keeps its waypoints on their edges within the margin,
beats the midpoints on its own norm, ``euclid`` is the shortest (with a certificate), the steps
survive, and so do the visits."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import shapely
from scipy.optimize import minimize

from petriplan.errors import InputError
from petriplan.geometry import METHODS, decompose
from petriplan.paths.optimize import (
    OBJECTIVES,
    objective_value,
    optimize_waypoints,
    smooth_trajectories,
    waypoint_corridor,
)
from petriplan.paths.route import cell_path
from petriplan.paths.trajectories import midpoint_trajectories
from petriplan.paths.visibility import shortest_path
from petriplan.pipeline import plan_mission
from petriplan.scenario import load_scenario, scenario_from_dict
from petriplan.scenario.generate import random_scenario
from petriplan.spec.boolean import parse
from petriplan.verify import verify_paths

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _runs(d, points):
    """A run (with an idle step) between the cells of two points, by hops."""
    a, b = d.locate(np.asarray(points))
    cells, _ = cell_path(d, int(a), int(b), "hops")
    return np.r_[cells, cells[-1]]


@pytest.fixture(scope="module")
def corridors():
    """Corridors on every decomposition of two random scenarios, with and without a margin."""
    out = []
    for seed in (3, 4):
        s = random_scenario(seed, n_obstacles=6, n_regions=3, n_robots=2)
        for method in METHODS:
            d = decompose(s, method)
            run = _runs(d, s.robots)
            for margin in (0.0, 0.15):
                out.append((f"{seed}-{method}-{margin}", d, run, s.robots[0], margin))
    return out


@pytest.fixture(scope="module")
def solved(corridors):
    out = []
    for name, d, run, start, margin in corridors:
        cor = waypoint_corridor(d, run, start, margin=margin)
        out.append(
            (name, d, run, start, margin, cor, {o: optimize_waypoints(cor, o) for o in OBJECTIVES})
        )
    return out


def test_midpoint_is_exactly_the_midpoint_path(solved):
    for _name, d, run, start, _m, _cor, res in solved:
        ref = midpoint_trajectories(d, run[None], start[None])[0]
        tr = res["midpoint"].trajectory
        assert np.array_equal(tr.points, ref.points)
        assert np.array_equal(tr.steps, ref.steps)


def test_waypoints_stay_on_their_edges_within_the_margin(solved):
    for name, d, _run, start, margin, cor, res in solved:
        tol = 1e-9 * d.scale
        for o, r in res.items():
            pts = r.trajectory.points
            assert len(pts) == len(cor.sets)
            assert np.array_equal(pts[0], start) and np.array_equal(pts[-1], cor.sets[-1].origin)
            for p, ws in zip(pts, cor.sets, strict=True):
                if ws.kind != "edge":
                    continue
                a, b = d.edge_segments[ws.index]
                L = float(np.linalg.norm(b - a))
                t = float((p - a) @ (b - a)) / L
                off = abs(float((b - a)[0] * (p - a)[1] - (b - a)[1] * (p - a)[0])) / L
                assert off <= tol, (name, o)
                if 2 * margin < L:
                    assert margin - tol <= t <= L - margin + tol, (name, o)
                else:  # too short for the robot: the midpoint
                    assert abs(t - L / 2) <= tol
            # every segment lies in the cell it crosses
            for j, c in enumerate(cor.cells):
                seg = (
                    shapely.LineString(pts[j : j + 2])
                    if not np.allclose(pts[j], pts[j + 1])
                    else shapely.Point(pts[j])
                )
                assert d.cells[c].buffer(tol).covers(seg), (name, o, j)


def test_each_objective_beats_the_midpoints_on_its_own_norm(solved):
    for name, _d, _run, _s, _m, _cor, res in solved:
        mid = res["midpoint"].trajectory.points
        for o in ("l1", "l2sq", "linf", "euclid"):
            mine = res[o].value
            assert mine == pytest.approx(objective_value(res[o].trajectory.points, o))
            assert mine <= objective_value(mid, o) * (1 + 1e-7) + 1e-9, (name, o)


def test_euclid_is_never_longer_than_any_other_and_is_certified(solved):
    for name, _d, _run, _s, _m, _cor, res in solved:
        e = res["euclid"]
        assert e.lower_bound is not None
        assert e.lower_bound <= e.length
        gap = e.length - e.lower_bound
        assert gap <= 1e-8 * e.length, name
        for o in OBJECTIVES:
            # the bound holds for every path through the sets, so for every objective's path
            assert e.lower_bound <= res[o].length * (1 + 1e-12), (name, o)
            assert e.length <= res[o].length + gap + 1e-12 * e.length, (name, o)


def test_steps_are_kept(solved):
    for _name, _d, _run, _s, _m, cor, res in solved:
        for r in res.values():
            assert np.array_equal(r.trajectory.steps, cor.steps)


def test_euclid_matches_an_independent_optimiser(corridors):
    # the same problem (one parameter per crossing) minimised by L-BFGS-B from a few starts
    rng = np.random.default_rng(0)
    for name, d, run, start, margin in corridors[:10]:
        cor = waypoint_corridor(d, run, start, margin=margin)
        var = [j for j, s in enumerate(cor.sets) if s.k == 1]
        if any(s.k > 1 for s in cor.sets) or not var:
            continue

        def length(y, cor=cor, var=var):
            pts = np.array([s.origin for s in cor.sets])
            for v, j in zip(y, var, strict=True):
                pts[j] = cor.sets[j].points([v])
            return np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()

        bounds = [(-cor.sets[j].h[1], cor.sets[j].h[0]) for j in var]
        best = min(
            minimize(
                length, [rng.uniform(lo, hi) for lo, hi in bounds], method="L-BFGS-B", bounds=bounds
            ).fun
            for _ in range(4)
        )
        e = optimize_waypoints(cor, "euclid")
        assert e.length <= best + 1e-7 * d.scale, name
        assert e.lower_bound <= best


def test_euclid_through_one_gap_is_the_reflection_length():
    # a wall with a gap [6, 8] at x = 5: from (1, 1) to (9, 1) the shortest path touches (5, 6)
    s = scenario_from_dict(
        {
            "workspace": [0, 0, 10, 10],
            "obstacles": [{"box": [4.5, 0, 5.5, 6]}, {"box": [4.5, 8, 5.5, 10]}],
            "robots": [[1, 1]],
        }
    )
    d = decompose(s, "rectangular")
    cells, _ = cell_path(d, *d.locate(np.array([[1, 1], [9, 1]])), "hops")
    cor = waypoint_corridor(d, cells, [1, 1], [9, 1])
    e = optimize_waypoints(cor, "euclid")
    expected = 2 * np.hypot(3.5, 5) + 1.0
    assert e.length == pytest.approx(expected, rel=1e-9)
    ref = shortest_path(s.free_space, [1, 1], [9, 1])
    assert ref.length == pytest.approx(expected, rel=1e-12)


def test_euclid_on_a_triangulation_is_the_true_shortest_path(seed_scenario):
    # without regions every vertex of the triangulation is an obstacle's or the workspace's,
    # so the corridor of the right way around the obstacles holds the shortest path
    from petriplan.paths.route import route

    s = dataclasses.replace(seed_scenario, region_names=(), region_polygons=())
    d = decompose(s, "triangular")
    for start, goal in (
        ([1, 1], [19, 9]),
        ([0.5, 9.5], [15, 1]),
        ([2.5, 4], [11, 8.5]),
        ([6, 1], [6, 9]),
    ):
        r = route(d, start, goal, smooth="euclid")
        ref = shortest_path(s.free_space, start, goal)
        assert r.length == pytest.approx(ref.length, rel=1e-8)
        gap = r.smoothing.length - r.smoothing.lower_bound
        assert gap <= 1e-8 * r.length
    # with regions, a route is never shorter than the shortest path, and close to it
    d = decompose(seed_scenario, "triangular")
    r = route(d, [1, 1], [19, 9], smooth="euclid")
    ref = shortest_path(seed_scenario.free_space, [1, 1], [19, 9])
    assert ref.length * (1 - 1e-12) <= r.length <= ref.length * 1.01


def _strip():
    # cells A = [0,4]x[0,2], B = [0,4]x[2,4], R = [4,6]x[2,4] (a region), F = [6,10]x[2,4],
    # E = [6,10]x[0,2]: the shortest way from A to E through R slides along R's bottom edge
    s = scenario_from_dict(
        {
            "workspace": [0, 0, 10, 4],
            "regions": {"R": {"box": [4, 2, 6, 4]}},
            "robots": [[2, 1]],
        }
    )
    d = decompose(s, "rectangular")
    names = {}
    for name, pt in (("A", (2, 1)), ("B", (2, 3)), ("R", (5, 3)), ("F", (8, 3)), ("E", (8, 1))):
        names[name] = int(d.locate(np.array([pt]))[0])
    return s, d, names


def test_visits_survive_sliding():
    s, d, c = _strip()
    run = [c["A"], c["B"], c["R"], c["F"], c["E"]]
    spec = parse("R", s.region_names)
    mid = midpoint_trajectories(d, np.array([run]), s.robots)[0]
    assert verify_paths(s, spec, [mid.points]).ok
    # without the guard the shortest path runs along R's boundary: not a visit
    loose = optimize_waypoints(waypoint_corridor(d, run, s.robots[0], visit_depth=0), "euclid")
    verdict = verify_paths(s, spec, [loose.trajectory.points])
    assert not verdict.ok and "no robot visits R" in verdict.problems[0]
    # with it, every objective's path enters R, at a negligible cost in length
    cor = waypoint_corridor(d, run, s.robots[0])
    for o in OBJECTIVES:
        r = optimize_waypoints(cor, o)
        assert verify_paths(s, spec, [r.trajectory.points]).ok, o
    tight = optimize_waypoints(cor, "euclid")
    assert tight.length == pytest.approx(loose.length, abs=1e-6)


def test_a_bounce_into_a_region_cell_keeps_a_point_inside_it():
    s, d, c = _strip()
    run = [c["B"], c["R"], c["B"], c["A"]]  # into R and straight back out through one edge
    spec = parse("R", s.region_names)
    start = np.array([3.0, 3.0])
    s2 = scenario_from_dict(
        {
            "workspace": [0, 0, 10, 4],
            "regions": {"R": {"box": [4, 2, 6, 4]}},
            "robots": [start.tolist()],
        }
    )
    cor = waypoint_corridor(d, run, start)
    assert any(ws.kind == "cell" and ws.index == c["R"] for ws in cor.sets)
    for o in OBJECTIVES:
        r = optimize_waypoints(cor, o)
        assert verify_paths(s2, spec, [r.trajectory.points]).ok, o


@pytest.mark.parametrize("smooth", OBJECTIVES)
def test_plans_verify_after_smoothing_and_keep_their_visits(smooth, seed_scenario):
    base = plan_mission(seed_scenario, decomposition="trapezoidal")
    res = plan_mission(seed_scenario, decomposition="trapezoidal", smooth=smooth, radius=None)
    assert res.verdict.ok
    assert np.array_equal(res.plan.runs, base.plan.runs)
    for a, b in zip(base.verdict.robots, res.verdict.robots, strict=True):
        assert set(a.visited) <= set(b.visited)
        assert a.final == b.final
    for t, m in zip(res.trajectories, base.trajectories, strict=True):
        assert np.array_equal(t.steps, m.steps)
        if smooth == "euclid":
            assert t.length <= m.length * (1 + 1e-9)


def test_smoothing_with_a_radius_on_random_missions():
    s = random_scenario(11, n_obstacles=5, n_regions=3, n_robots=2, spec=None)
    spec = " & ".join(f"final({n})" if i == 0 else n for i, n in enumerate(s.region_names))
    for smooth in ("l1", "euclid"):
        res = plan_mission(s, spec, smooth=smooth, radius=0.1)
        assert res.verdict.ok


def test_3d_waypoints_stay_in_their_shrunk_faces():
    s = load_scenario(EXAMPLES / "lab3d.yaml")
    res = plan_mission(s, smooth="euclid")
    assert res.verdict.ok
    d = res.decomposition
    base = smooth_trajectories(d, res.plan.runs, s.robots, "midpoint", margin=s.robot_radius)
    for r in range(s.n_robots):
        cor = waypoint_corridor(d, res.plan.runs[r], s.robots[r], margin=s.robot_radius)
        pts = res.trajectories[r].points
        tol = 1e-9 * d.scale
        for p, ws in zip(pts, cor.sets, strict=True):
            assert ws.contains(p, tol)
            if ws.kind != "face" or ws.k == 0:
                continue
            a, b = (d.cells[c] for c in d.edges[ws.index])
            for pr in (a, b):  # on the face: in both (closed) prisms
                assert pr.zmin - tol <= p[2] <= pr.zmax + tol
                assert pr.footprint.buffer(tol).covers(shapely.Point(p[:2]))
            m = s.robot_radius
            if d.face_vertical[ws.index]:  # at least the margin inside the footprints' overlap
                over = a.footprint.intersection(b.footprint)
                assert over.exterior.distance(shapely.Point(p[:2])) >= m - tol
            else:  # at least the margin from the layer's floor and ceiling
                assert min(p[2] - a.zmin, a.zmax - p[2]) >= m - tol
        assert res.trajectories[r].length <= base[r].length * (1 + 1e-9)


def test_bad_objective_and_margin():
    s = random_scenario(1, n_obstacles=2, n_regions=1)
    d = decompose(s)
    with pytest.raises(InputError, match="unknown smoothing objective"):
        smooth_trajectories(d, np.array([[0, 0]]), s.robots[:1], "l3")
    with pytest.raises(InputError, match="margin"):
        waypoint_corridor(d, [0], s.robots[0], margin=-1.0)
    with pytest.raises(InputError, match="unknown smoothing objective"):
        plan_mission(s, "true", smooth="shortest")
