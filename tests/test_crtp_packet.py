"""CRTP codecs without sockets: packet header, TOC encoding, value conversions, quaternion
decompression and the high-level planner's polynomials."""

from __future__ import annotations

import math
import struct

import numpy as np
import pytest

from petriplan.crtp import CRTPPacket, PacketError, Port
from petriplan.crtp.firmware.planner import (
    Planner,
    PlannerState,
    Poly4D,
    decode_poly4d,
    encode_poly4d,
    plan_segment,
    shortest_angle_rad,
)
from petriplan.crtp.packet import MAX_DATA_SIZE, is_null_header
from petriplan.crtp.services.generic_commander import decompress_quaternion, quaternion_yaw_deg
from petriplan.crtp.services.log import _pack
from petriplan.crtp.services.toc import item_reply, toc_crc
from petriplan.errors import InputError


# -- header -------------------------------------------------------------------------------
@pytest.mark.parametrize("port", range(16))
@pytest.mark.parametrize("channel", range(4))
def test_header_layout_round_trips(port, channel):
    for reserved in range(4):
        p = CRTPPacket(port, channel, b"\x01\x02", reserved)
        assert p.header == (port << 4) | (reserved << 2) | channel
        assert CRTPPacket.decode(p.encode()) == p


def test_cflib_headers_decode_with_reserved_bits_ignored_for_routing():
    # cflib sends port 5 channel 1 as 0x5D (reserved bits set), the firmware replies 0x51
    a, b = CRTPPacket.decode(b"\x5d\x05"), CRTPPacket.decode(b"\x51\x05")
    assert (a.port, a.channel, a.data) == (b.port, b.channel, b.data) == (5, 1, b"\x05")
    assert a.reserved == 3 and b.reserved == 0
    assert a.reply(b"\x05\x00\x00").encode() == b"\x51\x05\x00\x00"  # CRTP_HEADER form


def test_null_packets():
    assert is_null_header(0xFF) and is_null_header(0xF3)
    assert not is_null_header(0xF0) and not is_null_header(0xFD)  # link echo / source
    assert CRTPPacket.decode(b"\xff").is_null
    assert not CRTPPacket(Port.LINK, 1).is_null


def test_payload_limit_and_bad_fields():
    CRTPPacket(2, 0, bytes(MAX_DATA_SIZE))
    with pytest.raises(PacketError, match="30"):
        CRTPPacket(2, 0, bytes(MAX_DATA_SIZE + 1))
    with pytest.raises(PacketError):
        CRTPPacket.decode(bytes(32))
    with pytest.raises(PacketError):
        CRTPPacket.decode(b"")
    for kwargs in (
        {"port": 16},
        {"port": -1},
        {"port": 1, "channel": 4},
        {"port": 1, "reserved": 4},
        {"port": True},
        {"port": 1.0},
    ):
        with pytest.raises(PacketError):
            CRTPPacket(**kwargs)
    with pytest.raises(PacketError):
        CRTPPacket(1, 0, "text")
    assert issubclass(PacketError, InputError)


def test_packet_is_immutable_and_normalises_data():
    p = CRTPPacket(3, 0, bytearray(b"ab"))
    assert isinstance(p.data, bytes)
    with pytest.raises(AttributeError):
        p.port = 4  # type: ignore[misc]
    assert "61 62" in repr(p)


# -- TOC ----------------------------------------------------------------------------------
def test_toc_item_has_exactly_one_nul_after_each_name():
    raw = item_reply(258, 0x06, "pid_attitude", "roll_kp")
    assert raw[:4] == struct.pack("<BHB", 2, 258, 6)
    assert raw[4:] == b"pid_attitude\0roll_kp\0"
    naming = raw[4:]  # cflib's log parser: group up to the first NUL, name up to the last byte
    assert naming[naming.find(b"\0") + 1 : -1] == b"roll_kp"


def test_toc_crc_depends_on_kind_and_content():
    entries = [(6, "g", "a"), (8, "g", "b")]
    assert toc_crc(b"param", entries) == toc_crc(b"param", list(entries))
    assert toc_crc(b"param", entries) != toc_crc(b"log", entries)
    assert toc_crc(b"param", entries) != toc_crc(b"param", entries[::-1])
    assert 0 <= toc_crc(b"param", entries) < 2**32


# -- log value conversion -------------------------------------------------------------------
def test_log_values_convert_like_the_firmware():
    assert struct.unpack("<f", _pack(1.25, 7))[0] == 1.25
    assert _pack(3.99, 1) == b"\x03"  # float to uint8 truncates
    assert _pack(-1.5, 4) == b"\xff"  # to int8: -1
    assert _pack(300.0, 1) == bytes((300 & 0xFF,))  # wraps
    assert _pack(float("nan"), 2) == b"\0\0"
    assert struct.unpack("<e", _pack(1e9, 8))[0] == 65504.0  # FP16 saturates
    assert struct.unpack("<H", _pack(40000, 2))[0] == 40000
    assert struct.unpack("<f", _pack(7, 7))[0] == 7.0


# -- quaternion -----------------------------------------------------------------------------
def _compress(q):
    """Reference encoder written from the format description (smallest three, 9 bits)."""
    q = np.asarray(q, float)
    largest = int(np.argmax(np.abs(q)))
    if q[largest] < 0:
        q = -q
    comp = largest
    for i in range(4):
        if i == largest:
            continue
        negbit = int(q[i] < 0)
        mag = int(round(((1 << 9) - 1) * abs(q[i]) * math.sqrt(2)))
        comp = (comp << 10) | (negbit << 9) | mag
    return comp


@pytest.mark.parametrize("yaw_deg", [0.0, 30.0, -90.0, 135.0, 179.0])
def test_quaternion_decompression_gives_the_yaw(yaw_deg):
    h = math.radians(yaw_deg) / 2
    q = (0.0, 0.0, math.sin(h), math.cos(h))
    x, y, z, w = decompress_quaternion(_compress(q))
    assert math.isclose(x * x + y * y + z * z + w * w, 1.0, abs_tol=1e-9)
    assert quaternion_yaw_deg(x, y, z, w) == pytest.approx(yaw_deg, abs=0.3)


# -- planner --------------------------------------------------------------------------------
def test_segment_meets_its_boundary_conditions():
    start, goal = np.array([0.0, 1.0, 0.2, 0.0]), np.array([1.0, -1.0, 1.5, 1.0])
    v0, a0 = np.array([0.3, 0.0, 0.1, 0.0]), np.array([0.0, 0.2, 0.0, 0.0])
    seg = plan_segment(5.0, 2.0, start, v0, a0, goal)
    e0 = seg.evaluate(5.0)
    np.testing.assert_allclose(e0.position_m, start[:3], atol=1e-12)
    np.testing.assert_allclose(e0.velocity_mps, v0[:3], atol=1e-12)
    np.testing.assert_allclose(e0.acceleration_mps2, a0[:3], atol=1e-12)
    e1 = seg.evaluate(7.0 - 1e-9)
    np.testing.assert_allclose(e1.position_m, goal[:3], atol=1e-6)
    np.testing.assert_allclose(e1.velocity_mps, 0.0, atol=1e-6)
    after = seg.evaluate(100.0)
    np.testing.assert_allclose(after.position_m, goal[:3])
    assert np.all(after.velocity_mps == 0)
    # velocity is the derivative of position
    h = 1e-6
    fd = (seg.evaluate(6.0 + h).position_m - seg.evaluate(6.0 - h).position_m) / (2 * h)
    np.testing.assert_allclose(seg.evaluate(6.0).velocity_mps, fd, atol=1e-5)


def test_planner_state_machine():
    p = Planner()
    assert p.state == PlannerState.IDLE and p.current_goal(0.0) is None
    assert p.takeoff(np.zeros(3), 0.0, 1.0, 0.0, 2.0, 0.0) == 0
    assert p.takeoff(np.zeros(3), 0.0, 1.0, 0.0, 2.0, 0.0) == 1  # only from idle
    assert p.current_goal(1.0).position_m[2] == pytest.approx(0.5)
    assert p.land(np.array([0, 0, 1.0]), 0.0, 0.0, 0.0, 1.0, 3.0) == 0
    assert p.land(np.array([0, 0, 1.0]), 0.0, 0.0, 0.0, 1.0, 3.0) == 1
    assert p.state == PlannerState.LANDING
    assert p.current_goal(4.5).position_m[2] == pytest.approx(0.0)
    assert p.state == PlannerState.IDLE  # a finished landing returns to idle


def test_yaw_takes_the_short_way():
    assert shortest_angle_rad(math.radians(170), math.radians(-170)) == pytest.approx(
        math.radians(20)
    )
    p = Planner()
    p.takeoff(np.zeros(3), math.radians(170), 1.0, math.radians(-170), 1.0, 0.0)
    assert math.degrees(p.current_goal(1.0).yaw_rad) == pytest.approx(190.0)


def test_poly4d_memory_layout_round_trips():
    coeffs = np.arange(32, dtype=float).reshape(4, 8) / 7
    data = encode_poly4d([Poly4D(coeffs, 1.5), Poly4D(-coeffs, 0.5)])
    assert len(data) == 2 * 132
    back = decode_poly4d(data, 2)
    np.testing.assert_allclose(back[0].coeffs, coeffs, rtol=1e-6)
    assert back[1].duration_s == 0.5


# -- layering -------------------------------------------------------------------------------
def _loaded_after_import(module: str) -> list[str]:
    import json
    import subprocess
    import sys

    code = (
        f"import importlib, json, sys; importlib.import_module({module!r}); "
        "print(json.dumps(sorted(sys.modules)))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120
    )
    return json.loads(out.stdout)


@pytest.mark.parametrize(
    "module, forbidden",
    [
        (
            "petriplan.crtp.packet",
            [
                "petriplan.crtp.services",
                "petriplan.crtp.transport",
                "petriplan.crtp.server",
                "petriplan.drone",
            ],
        ),
        (
            "petriplan.crtp.transport",
            [
                "petriplan.crtp.services",
                "petriplan.crtp.firmware",
                "petriplan.crtp.server",
                "petriplan.drone",
            ],
        ),
        (
            "petriplan.crtp.firmware",
            ["petriplan.crtp.services", "petriplan.crtp.transport", "petriplan.crtp.server"],
        ),
        (
            "petriplan.crtp.server",
            [
                "cflib",
                "petriplan.crtp.client",
                "petriplan.crtp.cflib_link",
                "petriplan.crtp.flight",
                "petriplan.crtp.trajectories",
                "petriplan.geometry",
                "petriplan.petri",
                "petriplan.spec",
                "petriplan.solve",
                "petriplan.planners",
                "petriplan.paths",
                "petriplan.pipeline",
                "petriplan.viz",
                "petriplan.cli",
            ],
        ),
        ("petriplan.crtp", ["cflib", "petriplan.crtp.client"]),
        ("petriplan.crtp.client", ["cflib"]),  # imported lazily, inside the functions
        ("petriplan.crtp.cflib_link", ["cflib"]),
        ("petriplan.crtp.flight", ["cflib"]),
        ("petriplan.crtp.trajectories", ["cflib"]),
        ("petriplan.crtp.broadcast", ["cflib", "petriplan.crtp.server"]),
    ],
)
def test_crtp_layers(module, forbidden):
    loaded = _loaded_after_import(module)
    bad = [m for m in loaded for f in forbidden if m == f or m.startswith(f + ".")]
    assert not bad, f"{module} imports {bad}"
