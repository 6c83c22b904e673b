"""Time laws (synchronised, unsynchronised, auto) and the GIF of a team moving."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from petriplan.cli import main
from petriplan.errors import InputError
from petriplan.geometry import decompose
from petriplan.paths.optimize import OBJECTIVES, steps_from_run
from petriplan.paths.robots import time_law, unsynchronised_safe
from petriplan.paths.timing import timed_waypoints
from petriplan.paths.trajectories import Trajectory
from petriplan.pipeline import plan_mission
from petriplan.viz.animate import frame_times

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SEED = str(EXAMPLES / "seed.yaml")


@pytest.fixture(scope="module")
def seed_plan(seed_scenario):
    return plan_mission(seed_scenario, smooth="euclid")


def test_synchronised_law_is_the_existing_one_for_one_speed(seed_plan):
    law = time_law(seed_plan.trajectories, 1.5, "synchronised")
    ref = timed_waypoints(seed_plan.trajectories, 1.5)
    for a, b in zip(law.timed, ref, strict=True):
        assert np.allclose(a, b)


def test_synchronised_robots_meet_at_every_marking(seed_plan):
    trajs = seed_plan.trajectories
    speeds = [1.0, 0.5, 2.0]
    law = time_law(trajs, speeds, "synchronised")
    ends = law.phase_ends
    for r, (t, times) in enumerate(zip(trajs, law.waypoint_times, strict=True)):
        seg = np.linalg.norm(np.diff(t.points, axis=0), axis=1)
        moving = np.diff(times)
        # it moves at its own speed, or waits (a waypoint's time minus travel is a wait)
        assert np.all(moving >= seg / speeds[r] - 1e-9)
        for j in range(1, len(times)):
            phase = t.steps[j]
            assert times[j] <= ends[phase] + 1e-9  # done before the phase ends...
            assert times[j] - seg[j - 1] / speeds[r] >= ends[phase - 1] - 1e-9  # ...not before
    # the team is where the plan says at the end of every phase: each robot's position at
    # T_i is its last waypoint of a step <= i
    for i in range(1, len(ends)):
        pos = law.positions(ends[i])[:, 0, :]
        for r, t in enumerate(trajs):
            last = np.flatnonzero(t.steps <= i).max()
            assert np.allclose(pos[r], t.points[last])
    assert law.team_step(0.0) == 1
    assert law.team_step(ends[-1]) == len(ends) - 1


def test_unsynchronised_law_and_its_safety(seed_plan):
    runs = seed_plan.plan.runs
    trajs = seed_plan.trajectories
    assert not unsynchronised_safe(runs)  # the seed's robots share cells
    with pytest.raises(InputError, match="both pass through cell"):
        time_law(trajs, 1.0, "unsynchronised", runs=runs)
    with pytest.raises(InputError, match="needs the plan's runs"):
        time_law(trajs, 1.0, "unsynchronised")
    assert time_law(trajs, 1.0, "auto", runs=runs).law == "synchronised"
    # two robots in cells of their own
    a = Trajectory(np.array([[0.0, 0.0], [3.0, 4.0]]), np.array([0, 2]))
    b = Trajectory(np.array([[10.0, 0.0], [10.0, 1.0], [10.0, 3.0]]), np.array([0, 1, 2]))
    disjoint = np.array([[1, 2], [5, 6]])
    law = time_law([a, b], [1.0, 2.0], "auto", runs=disjoint)
    assert law.law == "unsynchronised" and law.phase_ends is None
    assert law.waypoint_times[0][-1] == pytest.approx(5.0)
    assert np.allclose(law.waypoint_times[1], [0.0, 0.5, 1.5])
    assert law.duration == pytest.approx(5.0)
    assert np.allclose(law.positions(2.5)[:, 0], [[1.5, 2.0], [10.0, 3.0]])
    sync = time_law([a, b], [1.0, 2.0], "synchronised")
    assert sync.duration >= law.duration
    with pytest.raises(InputError, match="positive"):
        time_law([a, b], [1.0, 0.0])
    with pytest.raises(InputError, match="unknown time law"):
        time_law([a, b], 1.0, "eventually")


@pytest.mark.parametrize("smooth", OBJECTIVES)
def test_steps_are_recovered_from_a_plan_file(seed_scenario, smooth):
    import shapely

    res = plan_mission(seed_scenario, decomposition="grid", smooth=smooth)
    d = decompose(seed_scenario, "grid")
    tol = 1e-9 * d.scale
    for r, t in enumerate(res.trajectories):
        run = res.plan.runs[r]
        steps = steps_from_run(d, run, t.points)
        if smooth == "midpoint":
            assert np.array_equal(steps, t.steps)
        assert steps[0] == 0 and steps[-1] == len(run) and np.all(np.diff(steps) >= 0)
        # what the synchronised law needs: when step i is over, the robot is in cell run[i]
        law = time_law([Trajectory(t.points, steps)], 1.0, "synchronised")
        for i in range(1, len(run)):
            p = law.positions(law.phase_ends[i])[0, 0]
            assert d.cells[run[i]].buffer(tol).covers(shapely.Point(p)), (r, i)


def test_frame_times():
    t = frame_times(12.0, 10.0, 50)
    assert len(t) == 50 and t[0] == 0.0 and t[-1] == 12.0
    assert len(frame_times(1.0, 10.0, 500)) == 11


def test_gif_for_the_shipped_example(tmp_path, capsys):
    plan = tmp_path / "plan.json"
    gif = tmp_path / "plan.gif"
    assert main(["plan", SEED, "--smooth", "euclid", "--out", str(plan), "-q"]) == 0
    assert main(["animate", SEED, str(plan), "--out", str(gif), "--frames", "8", "--fps", "4"]) == 0
    assert "synchronised time law" in capsys.readouterr().out
    with Image.open(gif) as im:
        assert im.format == "GIF"
        assert im.n_frames == 8
        im.seek(3)
        first = np.asarray(im.convert("RGB"))
        im.seek(7)
        last = np.asarray(im.convert("RGB"))
    assert (first != last).any()  # the robots moved


def test_mp4_for_the_shipped_example(tmp_path, capsys):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    plan = tmp_path / "plan.json"
    video = tmp_path / "plan.mp4"
    assert main(["plan", SEED, "--out", str(plan), "-q"]) == 0
    assert main(["animate", SEED, str(plan), "--out", str(video), "--frames", "12"]) == 0
    assert "in 12 frames" in capsys.readouterr().out
    reader = imageio_ffmpeg.read_frames(str(video))
    meta = next(reader)
    frames = [np.frombuffer(f, dtype=np.uint8) for f in reader]
    assert meta["codec"] == "h264" and len(frames) == 12
    assert all(v % 2 == 0 for v in meta["size"])  # yuv420p needs even sides
    assert (frames[0] != frames[-1]).any()  # the robots moved
    assert set(tmp_path.iterdir()) == {plan, video}  # no temporary file left behind


def test_animate_refuses_bad_input(tmp_path, capsys):
    plan = tmp_path / "plan.json"
    assert main(["plan", SEED, "--out", str(plan), "-q"]) == 0
    assert main(["animate", SEED, str(plan), "--out", str(tmp_path / "x.png")]) == 2
    assert "unsupported file type" in capsys.readouterr().err
    grid = str(EXAMPLES / "rmtool_grid.yaml")
    assert main(["animate", grid, str(plan), "--out", str(tmp_path / "x.gif")]) == 2
    assert "not this scenario's plan" in capsys.readouterr().err
    lab = str(EXAMPLES / "lab3d.yaml")
    assert main(["animate", lab, str(plan), "--out", str(tmp_path / "x.gif")]) == 2
