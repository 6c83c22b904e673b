"""The fast log paths give the old results: :meth:`Simulator.log_snapshot` (all drones at
once) equals :meth:`Simulator.log_variables` (one drone's dictionary), a vehicle's
:meth:`~petriplan.crtp.firmware.vehicle.VirtualCrazyflie.log_row` equals its
``log_values()``, and the log packets a server streams over real UDP sockets carry exactly
the values of the per-drone path.  No timing: equality only.
"""

from __future__ import annotations

import socket
import struct

import numpy as np
import pytest

from petriplan.crtp import CrazyflieServer, CRTPPacket, ServerConfig
from petriplan.crtp.firmware.vehicle import SwarmLog, VirtualCrazyflie
from petriplan.crtp.services.log import LOG_TYPES
from petriplan.drone import LOG_VARIABLES, Simulator
from petriplan.drone.setpoints import AttitudeSetpoint, PositionSetpoint, VelocityWorldSetpoint
from petriplan.errors import InputError

pytestmark = pytest.mark.timeout(60)

COMMANDER, LOG = 3, 5


def _flying_simulator(noise: float) -> Simulator:
    """Four drones doing different things, one on external positions."""
    sim = Simulator(
        4,
        position_noise_std_m=noise,
        rng=3,
        initial_positions=[(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)],
        initial_yaw_deg=[0.0, 170.0, -175.0, 90.0],
    )
    sim.set_setpoint(0, PositionSetpoint(0.3, 0.2, 1.0, 45.0))
    sim.set_setpoint(1, VelocityWorldSetpoint(0.4, -0.2, 0.3, 30.0))
    sim.set_setpoint(2, AttitudeSetpoint(5.0, -4.0, 20.0, 42000))
    sim.set_external_position(3, (3.0, 0.0, 0.0))
    sim.step(0.7)
    return sim


def _assert_equal(got, want, where: str) -> None:
    assert type(got) is type(want), where
    assert got == want or (got != got and want != want), where  # NaN equals NaN here


@pytest.mark.parametrize("noise", [0.0, 0.02])
def test_snapshot_equals_each_drones_dictionary(noise):
    sim = _flying_simulator(noise)
    for _ in range(3):
        snap = sim.log_snapshot()
        assert set(snap) == {name for name, _ in LOG_VARIABLES}
        for i in range(sim.n_drones):
            for name, want in sim.log_variables(i).items():
                assert snap[name].shape == (sim.n_drones,)
                _assert_equal(snap[name][i].item(), want, f"drone {i} {name}")
        sim.step(0.13)


def test_snapshot_of_some_names_and_unknown_names():
    sim = _flying_simulator(0.0)
    part = sim.log_snapshot(["stateEstimate.qw", "motor.m2"])
    assert set(part) == {"stateEstimate.qw", "motor.m2"}
    assert part["motor.m2"].dtype == np.int64
    assert np.array_equal(part["stateEstimate.qw"], sim.log_snapshot()["stateEstimate.qw"])
    with pytest.raises(InputError, match="no log variable"):
        sim.log_snapshot(["stateEstimate.nope"])


def test_log_row_equals_log_values_with_a_shared_swarm_log():
    sim = _flying_simulator(0.0)
    shared = SwarmLog(sim)
    vehicles = [VirtualCrazyflie(sim, i, swarm_log=shared) for i in range(sim.n_drones)]
    for v in vehicles:
        v.boot()
    names = tuple(e.full_name for e in vehicles[0].log_entries)
    halves = (names[::2], names[1::2], names[5:9])  # each asks for other variables
    for _ in range(4):
        for v in vehicles:
            v.control_step(sim.state[v.index], sim.motor_pwm[v.index])
        sim.step(0.01)
        for v in vehicles:
            values = v.log_values()
            for part in halves:
                for name, got in zip(part, v.log_row(part), strict=True):
                    _assert_equal(got, values[name], f"drone {v.index} {name}")
                for name, got in zip(part, v.log_row(part, fresh=True), strict=True):
                    _assert_equal(got, values[name], f"fresh drone {v.index} {name}")


def test_fresh_row_sees_a_change_within_the_tick():
    sim = _flying_simulator(0.0)
    vehicle = VirtualCrazyflie(sim, 0)
    names = ("ctrltarget.z",)
    before = vehicle.log_row(names)
    sim.set_setpoint(0, PositionSetpoint(0.3, 0.2, 1.7, 45.0))  # no tick passes
    assert vehicle.log_row(names, fresh=True) == [1.7]
    assert vehicle.log_row(names) == before  # the tick's periodic columns stay as sampled


# -- end to end: real sockets, the server streaming to a raw CRTP client ----------------------
_BLOCKS = (  # one block per drone: floats, integers of several types, firmware variables
    ("stateEstimate.x", "stateEstimate.vz", "stabilizer.roll", "stabilizer.thrust", "pm.vbat"),
    ("motor.m1", "motor.m4", "pm.state", "pm.batteryLevel", "supervisor.info", "sys.canfly"),
    ("stateEstimate.qx", "stateEstimate.qw", "ctrltarget.z", "kalman.varPX", "baro.pressure"),
)


def _block_request(vehicle: VirtualCrazyflie, block_id: int, names) -> bytes:
    entries = vehicle.log_entries
    index = {e.full_name: k for k, e in enumerate(entries)}
    body = bytes((6, block_id))
    for name in names:
        code = {v[0]: c for c, v in LOG_TYPES.items()}[entries[index[name]].c_type]
        body += struct.pack("<BH", code | (code << 4), index[name])
    return body


def _expected_payload(vehicle: VirtualCrazyflie, block_id: int, names) -> bytes:
    """The data packet the per-drone dictionary path gives for the block now."""
    values = vehicle.log_values()
    entries = {e.full_name: e.c_type for e in vehicle.log_entries}
    codes = {v[0]: c for c, v in LOG_TYPES.items()}
    fmt = "<" + "".join(LOG_TYPES[codes[entries[n]]][1][1:] for n in names)
    ts = vehicle.now_ms & 0xFFFFFF
    return bytes((block_id, ts & 0xFF, (ts >> 8) & 0xFF, ts >> 16)) + struct.pack(
        fmt, *(values[n] for n in names)
    )


def _receive(sock: socket.socket, want_port: int, want_channel: int) -> CRTPPacket:
    for _ in range(200):
        packet = CRTPPacket.decode(sock.recv(64))
        if (packet.port, packet.channel) == (want_port, want_channel):
            return packet
    raise AssertionError("no such packet")


def test_streamed_log_packets_equal_the_per_drone_values():
    config = ServerConfig(n_drones=len(_BLOCKS), base_port=0, realtime=False)
    with CrazyflieServer(config) as server:
        socks = []
        try:
            for port in server.ports:
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                s.connect(("127.0.0.1", port))
                s.settimeout(2.0)
                socks.append(s)
            for i, (s, names) in enumerate(zip(socks, _BLOCKS, strict=True)):
                s.send(CRTPPacket(LOG, 1, _block_request(server.vehicle(i), 7, names)).encode())
                assert _receive(s, LOG, 1).data == bytes((6, 7, 0))
                s.send(CRTPPacket(LOG, 1, bytes((3, 7, 1))).encode())  # start, 10 ms
                assert _receive(s, LOG, 1).data == bytes((3, 7, 0))
            for step in range(30):
                for s in socks[:2]:  # two drones climb on raw thrust, one stays down
                    thrust = 45000 if step < 20 else 0
                    s.send(
                        CRTPPacket(COMMANDER, 0, struct.pack("<fffH", 2, -1, 5, thrust)).encode()
                    )
                for s in socks[:2]:  # wait until the setpoints are handled (an echo)
                    s.send(CRTPPacket(15, 0, b"sync").encode())
                    _receive(s, 15, 0)
                server.advance(0.01)
                for i, (s, names) in enumerate(zip(socks, _BLOCKS, strict=True)):
                    got = _receive(s, LOG, 2).data
                    with server.lock:
                        want = _expected_payload(server.vehicle(i), 7, names)
                    assert got == want, f"step {step} drone {i}"
        finally:
            for s in socks:
                s.close()
