"""Single-robot routes: exact end points, Dijkstra's costs, inflated obstacles, the visibility
graph reference, and the ``petriplan route`` command."""

from __future__ import annotations

import json
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
import shapely
import yaml

from petriplan.cli import main
from petriplan.errors import InputError, ScenarioError
from petriplan.geometry import METHODS, decompose
from petriplan.io.plan_json import read_plan
from petriplan.paths.route import ROUTE_COSTS, RouteStatus, cell_path, route, route_scenario
from petriplan.paths.visibility import reflex_vertices, shortest_path
from petriplan.scenario import scenario_from_dict

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SEED = str(EXAMPLES / "seed.yaml")


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("cost", ROUTE_COSTS)
def test_routes_start_and_end_exactly_at_the_given_points(seed_scenario, method, cost):
    d = decompose(seed_scenario, method)
    start, goal = np.array([1.0, 1.0]), np.array([18.3, 8.7])
    r = route(d, start, goal, cost=cost, smooth="euclid")
    assert r.found
    pts = r.trajectory.points
    assert np.array_equal(pts[0], start) and np.array_equal(pts[-1], goal)
    assert r.cells[0] == d.locate(start[None])[0] and r.cells[-1] == d.locate(goal[None])[0]
    for a, b in zip(r.cells[:-1], r.cells[1:], strict=True):
        d.edge_index(int(a), int(b))  # consecutive cells are adjacent
    free = seed_scenario.free_space.buffer(1e-9 * seed_scenario.scale)
    assert free.covers(shapely.LineString(pts))
    ref = shortest_path(seed_scenario.free_space, start, goal)
    assert r.length >= ref.length * (1 - 1e-12)


@pytest.mark.parametrize("cost", ["hops", "centroid", "edge-midpoint"])
def test_dijkstra_costs_match_networkx(seed_scenario, cost):
    d = decompose(seed_scenario, "trapezoidal")
    g = nx.Graph()
    for (a, b), mid in zip(d.edges, d.edge_midpoints, strict=True):
        ca, cb = d.centroids[a], d.centroids[b]
        w = {
            "hops": 1.0,
            "centroid": float(np.linalg.norm(ca - cb)),
            "edge-midpoint": float(np.linalg.norm(ca - mid) + np.linalg.norm(mid - cb)),
        }[cost]
        g.add_edge(int(a), int(b), weight=w)
    for src, dst in ((0, d.n_cells - 1), (3, 17), (10, 5)):
        cells, total = cell_path(d, src, dst, cost)
        assert total == pytest.approx(nx.shortest_path_length(g, src, dst, weight="weight"))
        assert cells[0] == src and cells[-1] == dst
        # the returned sequence costs what Dijkstra says
        walked = sum(
            g[int(a)][int(b)]["weight"] for a, b in zip(cells[:-1], cells[1:], strict=True)
        )
        assert walked == pytest.approx(total)


def test_portals_follow_the_geometry_better(seed_scenario):
    # around the two obstacles, the portal graph's distance is within a few percent of the
    # true one and never below it
    d = decompose(seed_scenario, "triangular")
    for start, goal in (([1, 1], [19, 9]), ([6, 1], [6, 9]), ([13, 5], [15, 0.5])):
        r = route(d, start, goal, cost="portals")
        ref = shortest_path(seed_scenario.free_space, start, goal)
        assert ref.length * (1 - 1e-12) <= r.graph_cost <= ref.length * 1.05


def _corridor_world():
    return scenario_from_dict(
        {
            "workspace": [0, 0, 10, 6],
            "obstacles": [
                {"box": [3, 0, 4, 4]},
                {"box": [6, 2, 7, 6]},
                [[4.8, 4.6], [5.4, 5.2], [4.8, 5.6]],
            ],
            "robots": [[1, 1]],
            "robot_radius": 0.3,
        }
    )


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("smooth", ["midpoint", "l1", "euclid"])
def test_routes_keep_the_radius_from_obstacles_and_walls(method, smooth):
    s = _corridor_world()
    r = route_scenario(s, [1, 1], [9, 5], decomposition=method, smooth=smooth)
    assert r.found and r.decomposition.parameters["robot_radius"] == 0.3
    line = shapely.LineString(r.trajectory.points)
    tol = 1e-9 * s.scale
    for o in s.obstacles:
        assert line.distance(o) >= 0.3 - tol
    assert line.distance(s.workspace.exterior) >= 0.3 - tol
    # a point robot's euclid route cuts closer than that
    if smooth == "euclid":
        bare = route_scenario(s, [1, 1], [9, 5], decomposition=method, smooth=smooth, radius=0)
        gap = min(shapely.LineString(bare.trajectory.points).distance(o) for o in s.obstacles)
        assert gap < 0.3
        assert bare.length < r.length


def test_a_start_too_close_to_an_obstacle_is_refused():
    s = _corridor_world()
    with pytest.raises(InputError, match="closer than the robot radius"):
        route_scenario(s, [2.9, 1], [9, 5])
    with pytest.raises(InputError, match="not in the free space"):
        route_scenario(s, [3.5, 1], [9, 5])  # inside an obstacle
    with pytest.raises(ScenarioError, match=r"robots\[0\].*closer than the robot radius 0.2"):
        scenario_from_dict({"workspace": [0, 0, 4, 4], "robots": [[0.1, 1]], "robot_radius": 0.2})
    with pytest.raises(ScenarioError, match="must be >= 0"):
        scenario_from_dict({"workspace": [0, 0, 4, 4], "robots": [[1, 1]], "robot_radius": -1})


def test_planning_geometry_is_inflated():
    s = _corridor_world()
    p = s.for_planning()
    assert p.robot_radius == 0 and s.for_planning(0) is s
    assert p.workspace.equals(shapely.box(0.3, 0.3, 9.7, 5.7))
    assert p.free_space.area < s.free_space.area
    # the grown boxes stay boxes (mitred corners)
    grown = shapely.box(2.7, 0.3, 4.3, 4.3)
    assert any(o.symmetric_difference(grown).area < 1e-9 for o in p.obstacles)


def test_an_unreachable_goal_is_a_status():
    s = scenario_from_dict(
        {"workspace": [0, 0, 10, 4], "obstacles": [{"box": [4, 0, 6, 4]}], "robots": [[1, 1]]}
    )
    r = route(decompose(s), [1, 1], [9, 1])
    assert r.status == RouteStatus.UNREACHABLE and not r.found
    assert r.trajectory is None and r.length == float("inf")
    assert not shortest_path(s.free_space, [1, 1], [9, 1]).found


def test_visibility_graph_by_hand():
    # around one box: via its two top (or bottom) corners
    s = scenario_from_dict(
        {"workspace": [-5, -5, 15, 5], "obstacles": [{"box": [4, -1, 6, 1]}], "robots": [[0, 0]]}
    )
    ref = shortest_path(s.free_space, [0, 0], [10, 0])
    assert ref.length == pytest.approx(2 * np.sqrt(17) + 2, rel=1e-12)
    assert len(ref.points) == 4
    assert shortest_path(s.free_space, [0, 2], [10, 2]).length == pytest.approx(10.0)
    # the reflex vertices of an L-shaped workspace: its inner corner, and the box's corners
    L = shapely.Polygon([(0, 0), (4, 0), (4, 1), (1, 1), (1, 4), (0, 4)])
    assert sorted(map(tuple, reflex_vertices(L))) == [(1.0, 1.0)]
    assert len(reflex_vertices(s.free_space)) == 4
    assert shortest_path(L, [3.5, 0.5], [0.5, 3.5]).length == pytest.approx(
        2 * np.hypot(2.5, 0.5), rel=1e-12
    )


def test_cli_route_writes_a_one_robot_plan(tmp_path, capsys):
    out = tmp_path / "route.json"
    png = tmp_path / "route.png"
    rc = main(
        [
            "route",
            SEED,
            "--from",
            "1",
            "1",
            "--to",
            "18",
            "9",
            "--smooth",
            "euclid",
            "--decomposition",
            "grid",
            "--radius",
            "0.2",
            "--out",
            str(out),
            "--plot",
            str(png),
        ]
    )
    assert rc == 0
    text = capsys.readouterr().out
    assert "verified" in text and "grid" in text
    doc = read_plan(str(out))
    assert doc.status == "feasible" and len(doc.robots) == 1
    rob = doc.robots[0]
    assert np.allclose(rob.path[0], [1, 1]) and np.allclose(rob.path[-1], [18, 9])
    raw = json.loads(out.read_text())
    assert raw["decomposition"]["method"] == "grid"
    assert raw["decomposition"]["robot_radius"] == 0.2
    steps = raw["robots"][0]["steps"]
    assert steps[0] == 0 and steps == sorted(steps) and len(steps) == len(rob.path)
    timed = np.asarray(raw["robots"][0]["timed"])  # one robot at speed 1: t is arc length
    assert np.allclose(timed[:, 1:], rob.path)
    assert np.allclose(np.diff(timed[:, 0]), np.linalg.norm(np.diff(rob.path, axis=0), axis=1))
    assert png.stat().st_size > 0
    # the route plan is a plan: the verifier accepts it on a one-robot scenario starting there
    one = tmp_path / "one.yaml"
    doc_in = yaml.safe_load((EXAMPLES / "seed.yaml").read_text())
    assert doc_in["robots"][0] == [1, 1] and len(doc_in["robots"]) > 1
    doc_in["robots"] = doc_in["robots"][:1]
    one.write_text(yaml.safe_dump(doc_in))
    assert main(["verify", str(one), str(out), "-q"]) == 0
    assert main(["verify", SEED, str(out), "-q"]) == 3  # three robots, one path


def test_cli_route_exit_codes(tmp_path, capsys):
    assert main(["route", SEED, "--to", "6", "5"]) == 2  # inside an obstacle
    assert "not in the free space" in capsys.readouterr().err
    assert main(["route", SEED, "--to", "19", "9", "--cost", "bogus"]) == 2
    blocked = tmp_path / "wall.yaml"
    blocked.write_text(
        "workspace: [0, 0, 10, 4]\nobstacles: [{box: [4, 0, 6, 4]}]\nrobots: [[1, 1]]\n"
    )
    out = tmp_path / "none.json"
    assert main(["route", str(blocked), "--to", "9", "1", "--out", str(out), "-q"]) == 3
    doc = read_plan(str(out))
    assert doc.status == "infeasible" and doc.robots == ()
