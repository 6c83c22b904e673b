"""Paths tell the truth about the plan: idle robots stay put, lengths match the plan's
distance, robots that end together end apart, a robot's body keeps out of the regions it must
avoid (and the verifier judges the body), and the vectorised 3D verifier gives the verdicts of
the per-segment one."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
import shapely
import yaml
from shapely.geometry import LineString

from petriplan.paths.optimize import OBJECTIVES
from petriplan.pipeline import plan_mission
from petriplan.scenario import load_scenario, scenario_from_dict
from petriplan.scenario.shapes3d import point_inside, segment_enters
from petriplan.spec.boolean import parse
from petriplan.verify import verify_paths
from petriplan.verify.regions import RegionGeometry3D

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


@pytest.fixture(scope="module")
def seed():
    return load_scenario(EXAMPLES / "seed.yaml")


@pytest.fixture(scope="module")
def lab3d():
    return load_scenario(EXAMPLES / "lab3d.yaml")


def _crowd(n: int, radius: float = 0.0):
    """The seed's map with ``n`` robots on a line near the bottom left, all to end in Y3."""
    doc = yaml.safe_load((EXAMPLES / "seed.yaml").read_text())
    doc["robots"] = [[0.5 + 0.35 * (i % 12), 0.5 + 0.35 * (i // 12)] for i in range(n)]
    doc["spec"] = "final(Y3)"
    if radius:
        doc["robot_radius"] = radius
    return scenario_from_dict(doc, source="crowd")


def _leg_distance(d, run) -> float:
    """The plan's distance of one run: centroid -> edge midpoint -> centroid per move."""
    out = 0.0
    for a, b in zip(run[:-1], run[1:], strict=True):
        if a != b:
            m = d.edge_midpoints[d.edge_index(int(a), int(b))]
            out += np.linalg.norm(d.centroids[a] - m) + np.linalg.norm(m - d.centroids[b])
    return float(out)


def _length(p) -> float:
    p = np.asarray(p)
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0


@pytest.mark.parametrize("smooth", OBJECTIVES)
def test_idle_robots_stay_at_their_start(seed, smooth):
    res = plan_mission(seed, "true", smooth=smooth)
    assert res.plan.stats.metrics.distance == 0
    for r, p in enumerate(res.paths):
        assert np.allclose(p, seed.robots[r]), (r, p)
        assert _length(p) == 0
    assert res.path_stats["path_length"] == 0
    assert res.path_stats["idle_robots"] == seed.n_robots


@pytest.mark.parametrize("collisions", ["soft", "hard"])
def test_idle_robots_stay_put_in_a_mixed_plan(seed, collisions):
    # Y3 needs one robot; the other robots have nothing to do
    s = seed
    res = plan_mission(s, "final(Y3)", collisions=collisions)
    runs = res.plan.runs
    idle = [r for r in range(s.n_robots) if (runs[r] == runs[r, 0]).all()]
    assert idle, "some robot should have nothing to do"
    for r in idle:
        assert np.allclose(res.paths[r], s.robots[r])
    if collisions == "hard":  # at most one robot per cell, at the end too
        assert len(set(runs[:, -1].tolist())) == s.n_robots


@pytest.mark.parametrize("smooth", ["midpoint", "euclid"])
def test_lengths_match_the_plans_distance(seed, smooth):
    res = plan_mission(seed, smooth=smooth)
    d = res.decomposition
    total_w = 0.0
    for r, (run, p) in enumerate(zip(res.plan.runs, res.paths, strict=True)):
        w = _leg_distance(d, run)
        total_w += w
        offset = np.linalg.norm(p[0] - d.centroids[run[0]]) + np.linalg.norm(
            p[-1] - d.centroids[run[-1]]
        )
        # start -> crossings -> end is never longer than the plan's legs plus the two offsets
        assert _length(p) <= w + offset + 1e-9, (r, _length(p), w, offset)
    assert total_w == pytest.approx(res.plan.stats.metrics.distance, rel=1e-9)
    st = res.path_stats
    assert st["plan_distance"] == pytest.approx(total_w, rel=1e-12)
    assert st["path_length"] == pytest.approx(sum(_length(p) for p in res.paths), rel=1e-12)
    assert st["path_length"] <= st["plan_distance"] + st["start_end_offset"] + 1e-9


@pytest.mark.parametrize("radius", [0.0, 0.1])
def test_robots_ending_in_one_cell_end_at_distinct_points(radius):
    s = _crowd(24, radius)
    res = plan_mission(s)
    d = res.decomposition
    runs = res.plan.runs
    ends = np.array([p[-1] for p in res.paths])
    y3 = s.region_polygons[s.region_names.index("Y3")].buffer(-1e-9 * s.scale)
    by_cell: dict[int, list[int]] = {}
    for r in range(s.n_robots):
        by_cell.setdefault(int(runs[r, -1]), []).append(r)
        cell = d.cells[int(runs[r, -1])]
        assert cell.buffer(1e-9 * s.scale).contains(shapely.Point(ends[r]))
    shared = [rs for rs in by_cell.values() if len(rs) > 1]
    assert shared, "the test needs robots that end in one cell"
    for rs in shared:
        for a, b in itertools.combinations(rs, 2):
            gap = np.linalg.norm(ends[a] - ends[b])
            assert gap > 0
            if radius:
                assert gap >= 2 * radius * (1 - 1e-9), (a, b, gap)
    for r in range(s.n_robots):
        if not (runs[r] == runs[r, 0]).all():
            assert y3.contains(shapely.Point(ends[r]))
    assert res.verdict.ok


@pytest.mark.parametrize("smooth", OBJECTIVES)
def test_the_body_keeps_out_of_a_forbidden_region(seed, smooth):
    res = plan_mission(seed, smooth=smooth, radius=0.3)
    y2 = seed.region_polygons[seed.region_names.index("Y2")]
    for r, p in enumerate(res.paths):
        assert LineString(p).distance(y2) >= 0.3 - 1e-9, (r, LineString(p).distance(y2))
    assert res.verdict.ok


def test_verify_judges_the_body(seed):
    spec = parse("!Y2", seed.region_names)
    # robot 2 passes 0.1 below Y2 (y from 1.5); the others stay put
    near = np.array([[4.0, 1.5], [8.0, 1.4], [11.5, 1.4]])
    paths = [seed.robots[0][None, :], seed.robots[1][None, :], near]
    assert verify_paths(seed, spec, paths).ok  # a point robot does not touch Y2
    v = verify_paths(seed, spec, paths, radius=0.3)
    assert not v.ok
    assert "Y2" in v.touched and "Y2" not in v.visited
    assert any("touches Y2" in p for p in v.problems)
    assert verify_paths(seed, spec, paths, radius=0.05).ok
    # a mission that needs Y2 is met only by a centre that enters it
    need = parse("Y2", seed.region_names)
    assert not verify_paths(seed, need, paths, radius=0.3).ok
    # !final(Y2): the body at the end must not touch Y2
    end_near = [seed.robots[0][None, :], seed.robots[1][None, :], near[:2]]
    nf = parse("!final(Y2)", seed.region_names)
    assert verify_paths(seed, nf, end_near, radius=0.05).ok
    assert verify_paths(seed, nf, end_near, radius=0.3).ok  # (8, 1.4) is 1.01 from Y2
    end_close = [seed.robots[0][None, :], seed.robots[1][None, :], np.array([[4, 1.5], [9.5, 1.4]])]
    assert not verify_paths(seed, nf, end_close, radius=0.3).ok


def _old_3d(scenario, path, tol):
    """The per-segment 3D checks the vectorised verifier replaced."""
    ws, obstacles = scenario.inflated(scenario.robot_radius)
    segs = [(path[0], path[0])] if len(path) == 1 else list(zip(path[:-1], path[1:], strict=True))
    hit = None
    for i, (a, b) in enumerate(segs):
        if not ws.covers_points(np.array([a, b]), tol).all():
            hit = (i, "ws")
            break
        if any(segment_enters(a, b, o, tol) for o in obstacles):
            hit = (i, "obs")
            break
    visits = [
        point_inside(path[0], r, tol) or any(segment_enters(a, b, r, tol) for a, b in segs)
        for r in scenario.region_prisms
    ]
    ends = [point_inside(path[-1], r, tol) for r in scenario.region_prisms]
    return hit, visits, ends


def test_3d_verifier_gives_the_old_verdicts(lab3d):
    tol = 1e-9 * lab3d.scale
    geo = RegionGeometry3D(lab3d, tol)
    res = plan_mission(lab3d)
    rng = np.random.default_rng(7)
    lo, hi = np.array([0, 0, 0]), np.array([4, 2.5, 2.8])
    paths = list(res.paths)
    for _ in range(60):  # random polylines, some flat in z, some single points
        n = int(rng.integers(1, 8))
        p = lo + rng.random((n, 3)) * (hi - lo)
        if rng.random() < 0.3:
            p[:, 2] = p[0, 2]
        paths.append(p)
    # planned paths with jitter (as flown)
    for p in res.paths:
        q = np.repeat(p, 5, axis=0) + rng.normal(0, 0.02, (5 * len(p), 3))
        paths.append(q)
    seen = set()
    for p in paths:
        hit, visits, ends = _old_3d(lab3d, p, tol)
        new = geo.collision(p)
        assert (hit is None) == (new is None)
        if hit is not None:
            assert hit[0] == new[0]
            assert ("obstacle" in new[1]) == (hit[1] == "obs")
        assert geo.visits(p) == visits
        assert geo.ends(p) == ends
        seen.add((hit is None, tuple(visits)))
    assert len(seen) > 3  # the cases differ


def test_3d_plan_still_verifies(lab3d):
    res = plan_mission(lab3d, smooth="euclid")
    assert res.verdict.ok
    assert res.path_stats["path_length"] <= (
        res.path_stats["plan_distance"] + res.path_stats["start_end_offset"] + 1e-9
    )


@pytest.mark.parametrize("smooth", ["midpoint", "euclid"])
def test_the_planner_keeps_bodies_out_of_negated_regions(smooth):
    # ten forbidden squares between the robots and their goals: the plan itself must route the
    # bodies around them (the corridor alone could not), and the verifier agrees
    s = load_scenario(EXAMPLES / "rmtool_grid.yaml")
    res = plan_mission(s, smooth=smooth, radius=0.1)
    assert res.verdict.ok
    forbidden = [p for n, p in s.regions.items() if f"!{n} " in f"{s.spec} " or f"!{n}&" in s.spec]
    assert len(forbidden) == 10
    for p in res.paths:
        assert min(LineString(p).distance(f) for f in forbidden) >= 0.1 - 1e-9


def test_a_start_whose_body_touches_a_negated_region_is_bad_input(seed):
    import dataclasses

    from petriplan.errors import ScenarioError

    robots = np.array(seed.robots, dtype=float)
    robots[2] = [8.8, 3.0]  # 0.2 from Y2
    s = dataclasses.replace(seed, robots=robots)
    with pytest.raises(ScenarioError, match="Y2"):
        plan_mission(s, radius=0.3)
    assert plan_mission(s, radius=0.1).verdict.ok
