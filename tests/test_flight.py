"""Time laws, and flying a planned 3D mission on the simulated Crazyflies."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from petriplan.cli import main
from petriplan.paths import Trajectory, sample, synchronised_times, timed_waypoints
from petriplan.paths.timing import phase_boundaries
from petriplan.pipeline import plan_mission
from petriplan.pipeline.flight import (
    FlightOptions,
    FlightResult,
    fly_mission,
    reference_trajectories,
)
from petriplan.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent
LAB = ROOT / "examples" / "lab3d.yaml"
SEED = ROOT / "examples" / "seed.yaml"


def two_robots():
    a = Trajectory(np.array([[0.0, 0], [1, 0], [1, 1], [2, 1]]), np.array([0, 1, 2, 3]))
    b = Trajectory(np.array([[0.0, 5], [3, 5], [3, 6]]), np.array([0, 1, 3]))
    return [a, b]


def test_phases_wait_for_the_slowest_robot():
    trajs = two_robots()
    bounds = phase_boundaries(trajs, speed=1.0)
    # phase 1: a moves 1, b moves 3 -> 3 s; phase 2: a moves 1 -> 1 s; phase 3: both 1 -> 1 s
    assert np.allclose(bounds, [0, 3, 4, 5])
    times = synchronised_times(trajs, speed=1.0)
    assert np.allclose(times[0], [0, 1, 4, 5])  # waits at (1, 0) until t = 3
    assert np.allclose(times[1], [0, 3, 5])


def test_timed_waypoints_and_sampling():
    trajs = two_robots()
    timed = timed_waypoints(trajs, speed=1.0)
    for tw in timed:
        assert (np.diff(tw[:, 0]) >= -1e-12).all()
        assert tw[-1, 0] == pytest.approx(5.0)  # everyone holds until the end
        # constant speed while moving
        d = np.linalg.norm(np.diff(tw[:, 1:], axis=0), axis=1)
        dt = np.diff(tw[:, 0])
        moving = d > 1e-12
        assert np.allclose(d[moving] / dt[moving], 1.0)
    pos = sample(timed[0], np.array([0.5, 2.0, 3.5, 10.0]))
    assert np.allclose(pos, [[0.5, 0], [1, 0], [1, 0.5], [2, 1]])


def test_minimum_jerk_reference_stops_at_waypoints():
    trajs = two_robots()
    t = np.linspace(0, 20, 2001)
    pos, vel, end, ends = reference_trajectories(trajs, 1.0, t)
    assert np.abs(np.linalg.norm(vel, axis=2)).max() <= 1.0 + 1e-6  # peak speed respected
    for r, tr in enumerate(trajs):
        assert np.allclose(pos[r, 0], tr.points[0]) and np.allclose(pos[r, -1], tr.points[-1])
        for p in tr.points:  # it passes through every waypoint, at rest
            j = np.argmin(np.linalg.norm(pos[r] - p, axis=1))
            assert np.linalg.norm(pos[r, j] - p) < 1e-3 and np.linalg.norm(vel[r, j]) < 0.05
    assert end == pytest.approx(max(ends))


def test_plan_trajectories_carry_steps(seed_scenario):
    res = plan_mission(seed_scenario)
    for tr, run in zip(res.trajectories, res.plan.runs, strict=True):
        assert tr.steps[0] == 0 and tr.steps[-1] == res.plan.k + 1
        assert (np.diff(tr.steps) >= 0).all()
        moves = int((run[1:] != run[:-1]).sum())
        assert (tr.steps[1:-1] <= res.plan.k).all() and len(set(tr.steps[1:-1])) == moves


@pytest.fixture(scope="module")
def flight():
    res = fly_mission(load_scenario(LAB))
    assert isinstance(res, FlightResult)
    return res


def test_flight_meets_the_mission(flight):
    assert flight.verified, flight.verdict.problems
    sc = flight.mission.scenario
    # the drones end inside the regions the mission names, hovering
    assert set(flight.verdict.final) >= {"A", "C", "D"}
    assert flight.stats.max_error < sc.clearance + 0.05
    assert flight.stats.min_obstacle_distance > sc.robot_radius
    assert flight.stats.min_separation > 2 * sc.robot_radius
    for ds in flight.drone_stats:
        assert ds.final_error < 0.01 and ds.rms_error < 0.05


def test_lead_compensation_reduces_tracking_error(flight):
    plain = fly_mission(flight.mission.scenario, options=FlightOptions(lead=False))
    assert plain.stats.rms_error > 1.5 * flight.stats.rms_error


def test_fly_cli_writes_a_flight_file(tmp_path, capsys):
    out, png = tmp_path / "f.json", tmp_path / "f.png"
    code = main(["fly", str(LAB), "--speed", "0.4", "--out", str(out), "--plot", str(png)])
    assert code == 0, capsys.readouterr().err
    doc = json.loads(out.read_text())
    assert doc["format"] == "petriplan-flight/1" and doc["verified"] is True
    assert doc["dt"] == 0.01 and len(doc["drones"]) == 3
    d0 = doc["drones"][0]
    assert len(d0["t"]) == len(d0["xyz"]) and len(d0["xyz"][0]) == 3
    for key in ("rms_error", "max_error", "min_separation", "duration"):
        assert key in doc["stats"]
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_fly_needs_a_3d_scenario(capsys):
    assert main(["fly", str(SEED)]) == 2
    assert "3D scenario" in capsys.readouterr().err


def test_fly_infeasible_mission_exits_3(capsys):
    assert main(["fly", str(LAB), "--spec", "final(A) & !A"]) == 3
    assert "infeasible" in capsys.readouterr().out
