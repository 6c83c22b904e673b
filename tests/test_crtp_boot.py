"""A high-level command that arrives before the first control step after boot plans from where
the drone is (a broadcast-first swarm's first packet may be its take-off)."""

from __future__ import annotations

import time

import pytest

from petriplan.crtp import CrazyflieServer, ServerConfig
from petriplan.crtp.broadcast import Broadcaster


def test_a_take_off_before_the_first_step_starts_where_each_drone_is():
    cfg = ServerConfig(
        n_drones=2, base_port=0, realtime=False, initial_positions_m=((0, 0, 0), (1.0, 0.5, 0))
    )
    with CrazyflieServer(cfg) as srv:
        assert srv.broadcast_uri is not None
        with Broadcaster(srv.broadcast_uri) as bc:
            bc.takeoff(0.5, 1.0)
        deadline = time.monotonic() + 5.0
        while srv.broadcast_stats().received < 1:
            assert time.monotonic() < deadline, "the broadcast never arrived"
            time.sleep(0.01)
        srv.advance(2.0)
        for i, (x0, y0) in enumerate(((0.0, 0.0), (1.0, 0.5))):
            x, y, z = srv.status()[i].position_m
            assert (x, y) == pytest.approx((x0, y0), abs=0.03)
            assert z == pytest.approx(0.5, abs=0.1)


def test_a_persistent_filter_setting_takes_effect_at_the_next_boot():
    """The firmware reads the attitude filter switch at boot (pidInit): a stored
    ``pid_attitude.attFiltEn`` = 1 is on after a power cycle, not before."""
    from petriplan.drone.registry import P_FILT_ON

    cfg = ServerConfig(n_drones=1, base_port=0, realtime=False)
    with CrazyflieServer(cfg) as srv:
        v = srv.vehicle(0)
        pid = [s.full_name for s in v.param_specs].index("pid_attitude.attFiltEn")
        v.set_param(pid, 1)
        assert v.persistent_store(pid)
        assert srv.simulator._prm[P_FILT_ON, 0] == 0.0  # set, but not read until a boot
        srv.reboot(0)
        assert v.get_param(pid) == 1
        assert srv.simulator._prm[P_FILT_ON, 0] == 1.0
