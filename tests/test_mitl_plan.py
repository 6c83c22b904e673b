"""The MITL planner through the command line: deadlines met and missed on one map, stays,
windows, patrols, unbounded operators, hard collisions, and bad input (docs/mitl.md)."""

from __future__ import annotations

import heapq
import json
import math
from pathlib import Path

import numpy as np
import pytest
import shapely

from petriplan.cli import main
from petriplan.geometry import decompose
from petriplan.scenario import load_scenario

STRIP = (Path(__file__).resolve().parent / "data" / "mitl_strip.yaml").read_text()
GRID = ["--decomposition", "grid", "--cell-size", "2"]


@pytest.fixture
def strip(tmp_path):
    p = tmp_path / "strip.yaml"
    p.write_text(STRIP)
    return p


def plan(capsys, scenario, formula, out=None, *extra):
    args = ["plan", str(scenario), "--mitl", formula, *GRID, *extra]
    if out is not None:
        args += ["--out", str(out)]
    rc = main(args)
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err
    return rc, captured.out, captured.err


def verify(capsys, scenario, out):
    rc = main(["verify", str(scenario), str(out)])
    capsys.readouterr()
    return rc


def fastest_entry(scenario_path, region, speed):
    """The fastest arrival of any robot into ``region`` on the centroid / edge-midpoint graph
    (start -> start cell's centroid -> midpoint -> centroid ...), and the moves it takes:
    computed here from the cells, independently of the planner."""
    sc = load_scenario(str(scenario_path))
    d = decompose(sc.for_planning(), "grid", cell_size=2)
    poly = sc.region_polygons[sc.region_names.index(region)]
    inside = [poly.buffer(1e-9).covers(c) for c in d.cells]
    nbrs: dict[int, list[tuple[int, int]]] = {}
    for e, (a, b) in enumerate(d.edges):
        nbrs.setdefault(int(a), []).append((int(b), e))
        nbrs.setdefault(int(b), []).append((int(a), e))
    best = (math.inf, 0)
    for p in np.asarray(sc.robots, dtype=float):
        c0 = int(d.locate(p[None])[0])
        if inside[c0]:
            return 0.0, 0
        start = float(np.linalg.norm(p - d.centroids[c0])) / speed
        dist, heap = {c0: (start, 0)}, [(start, 0, c0)]
        while heap:
            t, k, c = heapq.heappop(heap)
            if (t, k) != dist[c]:
                continue
            for n, e in nbrs.get(c, []):
                half = float(np.linalg.norm(d.centroids[c] - d.edge_midpoints[e])) / speed
                if inside[n]:
                    best = min(best, (t + half, k + 1))
                    continue
                full = half + float(np.linalg.norm(d.edge_midpoints[e] - d.centroids[n])) / speed
                if t + full < dist.get(n, (math.inf, 0))[0]:
                    dist[n] = (t + full, k + 1)
                    heapq.heappush(heap, (t + full, k + 1, n))
    return best


def test_deadline_met_and_missed_on_the_same_map(strip, tmp_path, capsys):
    speed, dt = 0.7, 0.5
    t_star, moves = fastest_entry(strip, "Goal", speed)
    assert 0 < t_star < math.inf and moves > 0
    # the documented grid slack: one step per half-move, one for the start leg, one for the
    # deadline rounded down
    slack = dt * (2 * moves + 1)
    out = tmp_path / "met.json"
    rc, text, _ = plan(
        capsys,
        strip,
        f"F[0,{t_star + slack + 0.01:.2f}] Goal",
        out,
        "--speed",
        str(speed),
        "--dt",
        str(dt),
    )
    assert rc == 0, text
    doc = json.loads(out.read_text())
    assert doc["mitl"]["fastest_arrivals"]["Goal"] == pytest.approx(t_star)
    assert doc["mitl"]["verdict"]["ok"] is True
    assert verify(capsys, strip, out) == 0
    rc, text, err = plan(
        capsys,
        strip,
        f"F[0,{t_star - 0.01:.2f}] Goal",
        None,
        "--speed",
        str(speed),
        "--dt",
        str(dt),
    )
    assert rc == 3
    assert "Goal" in text and f"{t_star:.1f} s away" in text, text


def _longest_stay(rows, poly, step=0.01):
    """The longest time the piecewise-linear ``rows`` stay in the closed ``poly``."""
    t = np.asarray(rows, dtype=float)
    ts = np.arange(0.0, t[-1, 0] + 20.0, step)
    xs = np.column_stack([np.interp(ts, t[:, 0], t[:, i]) for i in range(1, t.shape[1])])
    inside = shapely.covers(poly.buffer(1e-9), shapely.points(xs))
    best = run = 0
    for v in inside:
        run = run + 1 if v else 0
        best = max(best, run)
    return (best - 1) * step


def test_a_stay_lasts_its_whole_interval(strip, tmp_path, capsys):
    out = tmp_path / "stay.json"
    rc, text, _ = plan(capsys, strip, "F (Goal & G[0,10] Goal)", out, "--dt", "1")
    assert rc == 0, text
    assert verify(capsys, strip, out) == 0
    doc = json.loads(out.read_text())
    sc = load_scenario(str(strip))
    goal = sc.region_polygons[sc.region_names.index("Goal")]
    stays = [_longest_stay(r["timed"], goal) for r in doc["robots"]]
    assert max(stays) >= 10.0 - 0.02


def test_a_window_forces_a_detour(strip, tmp_path, capsys):
    plain, window = tmp_path / "plain.json", tmp_path / "window.json"
    rc, text, _ = plan(capsys, strip, "F[0,30] Goal", plain, "--dt", "1")
    assert rc == 0, text
    rc, text, _ = plan(capsys, strip, "F[0,30] Goal & G[0,30] !Y2", window, "--dt", "1")
    assert rc == 0, text
    assert verify(capsys, strip, window) == 0
    d_plain = json.loads(plain.read_text())["stats"]["distance"]
    d_window = json.loads(window.read_text())["stats"]["distance"]
    assert d_window > d_plain + 1.0


def test_patrol_with_two_robots(strip, tmp_path, capsys):
    out = tmp_path / "patrol.json"
    rc, text, _ = plan(capsys, strip, "G[0,60] (F[0,20] Goal & F[0,20] Home)", out, "--dt", "2")
    assert rc == 0, text
    assert verify(capsys, strip, out) == 0
    assert len(json.loads(out.read_text())["robots"]) == 2


def test_unbounded_operators(strip, tmp_path, capsys):
    out = tmp_path / "unbounded.json"
    rc, text, _ = plan(capsys, strip, "F Goal & G !Y2 & G F Home", out, "--dt", "1")
    assert rc == 0, text
    assert verify(capsys, strip, out) == 0


def test_until(strip, tmp_path, capsys):
    out = tmp_path / "until.json"
    rc, text, _ = plan(capsys, strip, "!Y2 U Goal", out, "--dt", "2")
    assert rc == 0, text
    assert verify(capsys, strip, out) == 0


def test_hard_collisions(strip, tmp_path, capsys):
    out = tmp_path / "hard.json"
    formula = "F[0,30] (Goal@r0) & F[0,30] (Goal@r1) & F[0,30] Home"
    rc, text, _ = plan(capsys, strip, formula, out, "--dt", "1", "--collisions", "hard")
    assert rc == 0, text
    assert verify(capsys, strip, out) == 0
    cells = np.array([r["cells"] for r in json.loads(out.read_text())["robots"]])
    assert (cells[0] != cells[1]).all()  # never in one cell in the same unit interval


def test_a_verified_file_fails_when_its_rows_are_changed(strip, tmp_path, capsys):
    out = tmp_path / "p.json"
    rc, _, _ = plan(capsys, strip, "F[0,30] Goal", out, "--dt", "1")
    assert rc == 0
    doc = json.loads(out.read_text())
    doc["mitl"]["formula"] = "G !Goal"
    (tmp_path / "bad.json").write_text(json.dumps(doc))
    assert verify(capsys, strip, tmp_path / "bad.json") == 3


def test_a_file_whose_robots_go_faster_than_their_speed_fails(strip, tmp_path, capsys):
    out = tmp_path / "p.json"
    rc, _, _ = plan(capsys, strip, "F[0,30] Goal", out, "--dt", "1")
    assert rc == 0
    doc = json.loads(out.read_text())
    for robot in doc["robots"]:  # the same paths in half the time: twice the speed
        robot["timed"] = [[row[0] / 2, *row[1:]] for row in robot["timed"]]
    (tmp_path / "fast.json").write_text(json.dumps(doc))
    assert main(["verify", str(strip), str(tmp_path / "fast.json")]) == 3
    assert "faster than its speed 1" in capsys.readouterr().out
    doc["mitl"]["speed"] = 2.0  # planned for robots twice as fast: it holds
    (tmp_path / "fast2.json").write_text(json.dumps(doc))
    assert verify(capsys, strip, tmp_path / "fast2.json") == 0


@pytest.mark.parametrize(
    ("formula", "expected"),
    [
        ("F[0,20 Goal", "column"),
        ("F[5,3] Goal", "column"),
        ("F[-1,3] Goal", "column"),
        ("F[0,20] Nowhere", "Nowhere"),
    ],
)
def test_bad_formulas_exit_2(strip, capsys, formula, expected):
    rc, _, err = plan(capsys, strip, formula)
    assert rc == 2
    assert expected in err and "--mitl" in err


@pytest.mark.parametrize(
    "flags",
    [
        ["--k", "3"],
        ["--k-max", "3"],
        ["--mu", "1"],
        ["--planner", "product", "--mip-gap", "0.1"],
        ["--stages", "2"],
        ["--formulation", "seed"],
        ["--max-states", "10"],
        ["--smooth", "l1"],
        ["--task", "r0:F Goal"],
    ],
)
def test_flags_that_do_nothing_exit_2(strip, capsys, flags):
    rc, _, err = plan(capsys, strip, "F[0,20] Goal", None, *flags)
    assert rc == 2
    assert flags[-2] in err


def test_hard_collisions_need_distinct_start_cells(tmp_path, capsys):
    p = tmp_path / "two.yaml"
    p.write_text(STRIP.replace("[1, 3]", "[1.5, 1.5]"))
    rc, _, err = plan(capsys, p, "F[0,20] Goal", None, "--collisions", "hard")
    assert rc == 2 and "different cells" in err


def test_a_small_size_cap_is_a_limit(strip, capsys):
    rc, text, _ = plan(capsys, strip, "F[0,20] Goal", None, "--max-variables", "100")
    assert rc == 4
    assert "--max-variables" in text


def test_a_robot_that_never_moves_stays_at_its_start(tmp_path, capsys):
    starts = [[0.5, 1.5], [0.7, 3.2]]  # off their cells' centroids
    scenario = tmp_path / "off.yaml"
    scenario.write_text(STRIP.replace("[1, 1]", str(starts[0])).replace("[1, 3]", str(starts[1])))
    out = tmp_path / "plan.json"
    rc, _, _ = plan(capsys, scenario, "F[0,30] Goal", out)
    assert rc == 0
    robots = json.loads(out.read_text())["robots"]
    idle = [r for r, doc in enumerate(robots) if len({tuple(x[1:]) for x in doc["timed"]}) == 1]
    assert len(idle) == 1  # one robot reaches Goal, the other has nothing to do
    assert [row[1:] for row in robots[idle[0]]["timed"]] == [starts[idle[0]]]
    assert verify(capsys, scenario, out) == 0


def test_a_mitl_plan_is_animated_on_its_own_clock(strip, tmp_path, capsys):
    out = tmp_path / "p.json"
    rc, _, _ = plan(capsys, strip, "F[0,30] Goal", out, "--dt", "1")
    assert rc == 0
    doc = json.loads(out.read_text())
    end = max(row[0] for r in doc["robots"] for row in r["timed"])
    gif = tmp_path / "p.gif"
    assert main(["animate", str(strip), str(out), "--out", str(gif), "--frames", "5"]) == 0
    said = capsys.readouterr().out
    assert f"recorded time law, {end:.2f} s of motion on the plan's own clock" in said
    assert gif.stat().st_size > 0
    assert main(["animate", str(strip), str(out), "--out", str(gif), "--law", "auto"]) == 2
