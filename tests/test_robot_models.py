"""Unicycle and car-like robots following paths with pure pursuit."""

from __future__ import annotations

import math

import numpy as np
import pytest

from petriplan.errors import InputError
from petriplan.paths.robots import CarLike, PurePursuit, TrackingStatus, Unicycle, track
from petriplan.paths.route import route_scenario
from petriplan.scenario import scenario_from_dict

L_PATH = np.array([[0.0, 0.0], [5.0, 0.0], [5.0, 5.0], [10.0, 5.0]])


@pytest.mark.parametrize("model", [Unicycle(), CarLike()])
def test_a_straight_path_is_followed_exactly(model):
    r = track([[0, 0], [6, 3]], model)
    assert r.reached
    assert r.max_deviation_m < 1e-9
    assert r.final_error_m <= PurePursuit().goal_tolerance_m


@pytest.mark.parametrize(
    "model",
    [
        Unicycle(max_speed_mps=0.8, max_turn_rate_radps=1.5),
        CarLike(wheelbase_m=0.4, max_steer_rad=0.5),
    ],
)
def test_inputs_respect_the_limits_and_the_kinematics(model):
    ctl = PurePursuit(lookahead_m=0.6, dt_s=0.02)
    r = track(L_PATH, model, ctl)
    assert r.reached
    v, u = r.inputs[:-1, 0], r.inputs[:-1, 1]
    assert np.all(v >= 0) and np.all(v <= model.max_speed_mps + 1e-12)
    if isinstance(model, Unicycle):
        omega = u
        assert np.all(np.abs(omega) <= model.max_turn_rate_radps + 1e-12)
    else:
        assert np.all(np.abs(u) <= model.max_steer_rad + 1e-12)
        omega = v * np.tan(u) / model.wheelbase_m
    # the states follow x' = v cos th, y' = v sin th, th' = w over each step (arcs)
    st = r.state
    dth = (st[1:, 2] - st[:-1, 2] + np.pi) % (2 * np.pi) - np.pi
    assert np.allclose(dth, omega * ctl.dt_s, atol=1e-12)
    chord = np.linalg.norm(np.diff(st[:, :2], axis=0), axis=1)
    expected = np.where(
        np.abs(omega) > 1e-9,
        2 * v / np.maximum(np.abs(omega), 1e-300) * np.abs(np.sin(omega * ctl.dt_s / 2)),
        v * ctl.dt_s,
    )
    assert np.allclose(chord, expected, atol=1e-12)
    assert np.all(np.diff(r.t_s) > 0)


def test_the_car_swings_wider_than_the_unicycle():
    uni = track(L_PATH, Unicycle(max_turn_rate_radps=4.0))
    car = track(L_PATH, CarLike(wheelbase_m=0.5, max_steer_rad=0.35))
    assert uni.reached and car.reached
    assert car.model.min_turning_radius_m == pytest.approx(0.5 / math.tan(0.35))
    assert car.max_deviation_m > uni.max_deviation_m
    # a unicycle can turn on the spot: a path that starts backwards is followed from rest
    back = track([[0, 0], [-3, 0]], Unicycle(), initial_heading=0.0)
    assert back.reached and back.inputs[0, 0] == 0.0


def test_deviation_is_bounded_by_the_lookahead_on_a_route():
    s = scenario_from_dict(
        {
            "workspace": [0, 0, 12, 8],
            "obstacles": [{"box": [3, 0, 4, 5]}, {"box": [7, 3, 8, 8]}],
            "robots": [[1, 1]],
        }
    )
    r = route_scenario(s, [1, 1], [11, 7], smooth="euclid", radius=0.3)
    for model in (Unicycle(), CarLike()):
        t = track(r.trajectory.points, model, PurePursuit(lookahead_m=0.4))
        assert t.reached
        assert t.max_deviation_m < 0.4
        assert t.reference.shape[1] == 2


def test_timeout_and_bad_parameters():
    r = track(L_PATH, Unicycle(), PurePursuit(max_time_s=1.0))
    assert r.status == TrackingStatus.TIMEOUT and not r.reached
    assert r.t_s[-1] == pytest.approx(1.0, abs=0.03)
    with pytest.raises(InputError, match="max_steer_rad"):
        CarLike(max_steer_rad=2.0)
    with pytest.raises(InputError, match="lookahead_m"):
        PurePursuit(lookahead_m=0.0)
    with pytest.raises(InputError, match="max_speed_mps"):
        Unicycle(max_speed_mps=-1.0)


def test_tracking_plot(tmp_path, seed_scenario):
    from petriplan.viz.robots import plot_tracking

    paths = [np.array([[1.0, 1.0], [4.0, 1.5], [4.5, 8.0]]), np.array([[9, 9.0], [15, 8]])]
    runs = [track(paths[0], Unicycle()), track(paths[1], CarLike())]
    out = tmp_path / "track.png"
    plot_tracking(out, seed_scenario, runs, title="tracking")
    assert out.stat().st_size > 1000
