"""The whole architecture: planner -> cflib on the PC -> CRTP over UDP -> simulated drones."""

from __future__ import annotations

import json
import threading
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("cflib", reason="the CRTP mission needs Bitcraze's cflib")

from petriplan.cli import main  # noqa: E402
from petriplan.io.mission_json import read_mission  # noqa: E402
from petriplan.paths.trajectories import Trajectory  # noqa: E402
from petriplan.pipeline.mission import judged_segment, step_aligned_waypoints  # noqa: E402

pytestmark = pytest.mark.timeout(240)

SMALL = Path(__file__).resolve().parent.parent / "examples" / "small3d.yaml"


def test_step_aligned_waypoints_wait_for_each_other():
    a = Trajectory(np.array([[0.0, 0, 1], [1, 0, 1], [1, 1, 1], [2, 1, 1]]), np.array([0, 1, 1, 3]))
    b = Trajectory(np.array([[0.0, 5, 1], [3, 5, 1], [3, 6, 1]]), np.array([0, 2, 3]))
    wa, wb = step_aligned_waypoints([a, b])
    assert len(wa) == len(wb)
    # step 1: a makes two moves while b waits twice at its start; step 2: a waits, b moves
    assert np.allclose(wb[:2], [[0, 5, 1], [0, 5, 1]])
    assert np.allclose(wa[2], wa[1]) and np.allclose(wb[2], [3, 5, 1])
    assert np.allclose(wa[-1], [2, 1, 1]) and np.allclose(wb[-1], [3, 6, 1])


def test_judged_segment_cuts_take_off_and_landing():
    z = np.r_[np.linspace(0, 0.5, 6), np.full(5, 0.5), np.linspace(0.5, 0, 6)]
    x = np.r_[np.zeros(6), np.linspace(0, 1, 5), np.ones(6)]
    p = np.c_[x, np.zeros_like(x), z]
    seg = judged_segment(p, np.array([0, 0, 0.5]), np.array([1, 0, 0.5]), 0.01)
    assert np.allclose(seg[0], [0, 0, 0.5]) and np.allclose(seg[-1], [1, 0, 0.5])
    assert len(seg) == 7


def test_three_drones_fly_a_planned_mission_over_crtp(tmp_path, capsys):
    out = tmp_path / "mission.json"
    code = main(["mission", str(SMALL), "--out", str(out)])
    printed = capsys.readouterr()
    assert code == 0, printed.out + printed.err
    doc = json.loads(out.read_text())
    assert doc["verified"] is True and doc["problems"] == []
    assert len(doc["drones"]) == 3
    for d in doc["drones"]:
        t = np.array(d["t"])
        assert len(t) > 50 and (np.diff(t) > 0).all()  # logged over CRTP, in firmware time
    assert doc["stats"]["reached_all_waypoints"] is True
    assert doc["stats"]["min_separation_m"] > 0.14
    assert "meets the mission" in printed.out
    # its own document, read back validated and judged by verify as the mission judged it
    assert doc["format"] == "petriplan-crtp-mission/1"
    m = read_mission(out)
    assert m.verified and len(m.uris) == 3 and m.tolerance_m == 0.1
    for d in m.drones:
        a, b = d.judged
        assert 0 < a < b <= len(d.t)  # take-off and landing are not judged
        assert np.linalg.norm(d.judged_xyz[0] - d.start) <= m.tolerance_m
    assert main(["verify", str(SMALL), str(out)]) == 0
    assert "meets the mission" in capsys.readouterr().out
    doc["drones"][0]["judged"] = [0, len(doc["drones"][0]["t"])]  # judge the take-off too
    tampered = tmp_path / "tampered.json"
    tampered.write_text(json.dumps(doc))
    assert main(["verify", str(SMALL), str(tampered)]) == 3


def test_mission_needs_a_3d_scenario(capsys):
    seed = Path(__file__).resolve().parent.parent / "examples" / "seed.yaml"
    assert main(["mission", str(seed)]) == 2
    assert "3D scenario" in capsys.readouterr().err


SWARM20 = Path(__file__).resolve().parent / "data" / "swarm20_3d.yaml"


def test_rest_to_rest_pieces_reach_each_waypoint_at_its_time_on_the_segment():
    from petriplan.pipeline.mission import rest_to_rest_pieces

    timed = np.array([[0.0, 0, 0, 1], [2.0, 1, 0, 1], [3.0, 1, 0, 1], [5.0, 1, 2, 0.5]])
    pieces = rest_to_rest_pieces(timed)
    assert [d for d, _ in pieces] == [2.0, 1.0, 2.0]  # move, hold, move
    for (d, c), a, b in zip(pieces, timed[:-1], timed[1:], strict=True):
        t = np.linspace(0.0, d, 41)
        p = np.array([[np.polyval(c[k][::-1], tt) for k in range(3)] for tt in t])
        v = np.array([[np.polyval(np.polyder(c[k][::-1]), tt) for k in range(3)] for tt in t])
        assert np.allclose(p[0], a[1:]) and np.allclose(p[-1], b[1:])
        assert np.allclose(v[0], 0) and np.allclose(v[-1], 0)
        s = (p - a[1:]) @ (b[1:] - a[1:]) / max(np.dot(b[1:] - a[1:], b[1:] - a[1:]), 1e-12)
        assert np.allclose(p, a[1:] + np.outer(s, b[1:] - a[1:]))  # on the straight segment


def _fly_uploaded(scenario: Path, out: Path, capsys, *extra: str) -> dict:
    code = main(["mission", str(scenario), "--trajectories", "--out", str(out), *extra])
    printed = capsys.readouterr()
    assert code == 0, printed.out + printed.err
    assert "uploaded trajectories (started by one broadcast)" in printed.out
    assert "meets the mission" in printed.out
    doc = json.loads(out.read_text())
    assert doc["verified"] is True and doc["problems"] == []
    assert doc["stats"]["reached_all_waypoints"] is True
    assert doc["stats"]["started_by_broadcast"] is True
    assert main(["verify", str(scenario), str(out)]) == 0  # judged again from the file
    return doc


def test_three_drones_fly_uploaded_trajectories(tmp_path, capsys):
    doc = _fly_uploaded(SMALL, tmp_path / "m.json", capsys)
    assert len(doc["drones"]) == 3 and doc["stats"]["min_separation_m"] > 0.14


class StartWatch:
    """Records, from the served drones' high-level planners (polled under the server's
    lock), the start time of every uploaded trajectory each drone flies."""

    def __init__(self, srv) -> None:
        from petriplan.crtp.firmware.planner import PiecewiseTrajectory

        self.srv, self.kind = srv, PiecewiseTrajectory
        self.starts: list[set[float]] = [set() for _ in srv.uris]
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True, name="start-watch")

    def _run(self) -> None:
        while not self._stop.wait(0.01):
            with self.srv.lock:
                for i, seen in enumerate(self.starts):
                    traj = self.srv.vehicle(i).high_level.planner.trajectory
                    if isinstance(traj, self.kind):
                        seen.add(traj.t_begin_s)

    def __enter__(self) -> StartWatch:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join(5.0)


@pytest.mark.slow
def test_twenty_drones_fly_uploaded_trajectories_started_in_one_tick(tmp_path, capsys):
    from petriplan.crtp import CrazyflieServer, ServerConfig
    from petriplan.scenario import load_scenario

    floor = np.array(load_scenario(SWARM20).robots, dtype=float)
    floor[:, 2] = 0.0
    config = ServerConfig(
        n_drones=len(floor), base_port=0, initial_positions_m=tuple(map(tuple, floor))
    )
    srv = CrazyflieServer(config).start()
    try:
        links = [a for uri in srv.uris for a in ("--uri", uri)]
        with StartWatch(srv) as watch:
            doc = _fly_uploaded(
                SWARM20, tmp_path / "m.json", capsys, *links, "--broadcast-uri", srv.broadcast_uri
            )
        stats = srv.broadcast_stats()
    finally:
        srv.stop()
    assert len(doc["drones"]) == 20
    moved = [np.ptp(np.array(d["xyz"]), axis=0) for d in doc["drones"]]
    assert sum(float(np.linalg.norm(m[:2])) > 1.0 for m in moved) >= 4  # the four goals
    assert stats is not None and stats.received == 1
    assert all(len(s) == 1 for s in watch.starts), watch.starts
    assert len(set.union(*watch.starts)) == 1, watch.starts  # all in the same control step


@pytest.mark.slow
def test_a_mission_path_past_31_pieces_is_uploaded_compressed(tmp_path, capsys):
    from petriplan.paths.timing import timed_waypoints
    from petriplan.pipeline.boolean import plan_mission
    from petriplan.pipeline.mission import rest_to_rest_pieces
    from petriplan.scenario import load_scenario

    serpent = Path(__file__).resolve().parent / "data" / "serpent3d.yaml"
    mission = plan_mission(load_scenario(serpent), None)
    assert mission.trajectories is not None
    (timed,) = timed_waypoints(list(mission.trajectories), 1.0)
    assert len(rest_to_rest_pieces(timed)) > 4096 // 132  # 31 poly4d pieces fit
    out = tmp_path / "m.json"
    code = main(["mission", str(serpent), "--trajectories", "--speed", "1.0", "--out", str(out)])
    printed = capsys.readouterr()
    assert code == 0, printed.out + printed.err
    assert "(started by one broadcast, 1 compressed)" in printed.out
    doc = json.loads(out.read_text())
    assert doc["verified"] is True and doc["stats"]["compressed_trajectories"] == 1
    assert doc["stats"]["reached_all_waypoints"] is True
    xy = np.array(doc["drones"][0]["xyz"])[:, :2]
    assert np.ptp(xy[:, 0]) > 4.0 and np.ptp(xy[:, 1]) > 1.0  # through the serpentine


@pytest.mark.parametrize(
    ("extra", "says"),
    [
        (["--broadcast-uri", "udp://127.0.0.1:19849"], "trajectories"),
        (["--trajectories", "--broadcast-uri", "udp://127.0.0.1:19849"], "drones' URIs"),
        (
            ["--trajectories", "--uri", "udp://127.0.0.1:9", "--broadcast-uri", "tcp://a:1"],
            "UDP",
        ),
    ],
)
def test_broadcast_uri_is_checked_before_anything_connects(extra, says, capsys):
    args = ["mission", str(SMALL), *extra]
    if "--uri" in extra:  # one URI per robot
        args += ["--uri", "udp://127.0.0.1:10", "--uri", "udp://127.0.0.1:11"]
    assert main(args) == 2
    assert says in capsys.readouterr().err
