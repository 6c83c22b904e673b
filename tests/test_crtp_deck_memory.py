"""The deck drivers' memories (CRTP port 4) against the real cflib over UDP on loopback.

What the firmware's deck drivers register at deck init (ledring12.c, lighthouse_core.c /
lighthouse_position_est.c, lighthouse_storage.c): the LED ring's LED-colour and LED-timing
memories, the Lighthouse deck's geometry/calibration memory, listed after the deck-ctrl DFU
memory in deck order; what cflib writes is kept and read back; the Lighthouse blocks survive a
reboot only once persisted (LH_PERSIST_DATA), as the firmware's storage does.
"""

from __future__ import annotations

import errno
import struct
from pathlib import Path

import pytest

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

from cflib.crazyflie.mem import (  # noqa: E402
    LighthouseBsCalibration,
    LighthouseBsGeometry,
    LighthouseMemHelper,
    MemoryElement,
)
from cflib_support import MemoryClient, connected, wait_for  # noqa: E402

from petriplan.crtp.firmware.deck_memories import (  # noqa: E402
    LH_CALIB_START,
    LH_MAX_BS,
    LH_PAGE_SIZE,
)

pytestmark = pytest.mark.timeout(120)

MEM = 4
BASE_TYPES = [0x00, 0x12, 0x15]  # EEPROM, trajectories, tester
RING, LH = "bcLedRing", "bcLighthouse4"


@pytest.fixture(scope="module", autouse=True)
def drivers():
    import cflib.crtp

    cflib.crtp.init_drivers()


def call_and_wait(start, what: str, timeout_s: float = 5.0):
    """Call ``start(callback)`` and return the first value the callback gets."""
    box: list = []
    start(lambda *args: box.append(args[-1] if args else None))
    return wait_for(box, timeout_s, what)


@pytest.fixture
def raw(servers):
    srv = servers(decks=(RING, LH))
    client = MemoryClient(srv.ports[0])
    yield srv, client
    client.close()


def near(got: tuple, want: tuple, tol: int = 8) -> bool:
    """RGB565 keeps 5/6/5 bits: a colour comes back within a quantisation step."""
    return all(abs(g - w) <= tol for g, w in zip(got, want, strict=True))


# -- the list -------------------------------------------------------------------------------
def test_deck_driver_memories_are_listed_after_dfu_in_deck_order(servers):
    srv = servers(decks=(LH, RING))
    with connected(srv.uris[0]) as scf:
        mems = scf.cf.mem.mems
        types = [m.type for m in mems]
        # 1-wire per deck, deck memory, DFU, then the drivers' init: Lighthouse, LED ring
        assert types == BASE_TYPES + [0x01, 0x01, 0x19, 0x20, 0x14, 0x10, 0x17]
        sizes = {m.type: m.size for m in mems}
        assert sizes[MemoryElement.TYPE_DRIVER_LED] == 24  # 12 LEDs x RGB565
        assert sizes[MemoryElement.TYPE_DRIVER_LEDTIMING] == 44  # hash + 10 timings
        assert sizes[MemoryElement.TYPE_LH] == 0x1000 + 4 * 61
        assert len(scf.cf.mem.get_mems(MemoryElement.TYPE_LH)) == 1


def test_no_driver_memories_without_their_decks(servers):
    srv = servers(decks=("bcFlow2",))
    with connected(srv.uris[0]) as scf:
        types = [m.type for m in scf.cf.mem.mems]
        assert not {0x10, 0x14, 0x17} & set(types)


# -- LED ring -------------------------------------------------------------------------------
def test_led_ring_colours_written_by_cflib_are_kept_and_cleared_at_boot(servers):
    srv = servers(decks=(RING,))
    want = {0: (0, 100, 0), 3: (0, 0, 100), 6: (100, 0, 0), 9: (100, 100, 100), 11: (255, 8, 200)}
    with connected(srv.uris[0]) as scf:
        ring = scf.cf.mem.get_mems(MemoryElement.TYPE_DRIVER_LED)[0]
        for i, rgb in want.items():
            ring.leds[i].set(*rgb)
        call_and_wait(ring.write_data, "the LED ring write")
    colors = srv.vehicle(0).memory.led_ring.colors()
    for i in range(12):
        assert near(colors[i], want.get(i, (0, 0, 0))), (i, colors[i])
    client = MemoryClient(srv.ports[0])
    try:
        ring_id = [h.mem_type for h in srv.vehicle(0).memory.handlers].index(0x10)
        reply = client.read(ring_id, 0, 24)
        assert reply[5] == 0 and bytes(reply[6:]) == bytes(srv.vehicle(0).memory.led_ring.data)
        assert any(reply[6:])
        srv.reboot(0)
        reply = client.read(ring_id, 0, 24)
        assert reply[5] == 0 and not any(reply[6:])  # RAM: black after a power cycle
    finally:
        client.close()


def test_led_timings_written_by_cflib_are_kept(servers):
    srv = servers(decks=(RING,))
    with connected(srv.uris[0]) as scf:
        mem = scf.cf.mem.get_mems(MemoryElement.TYPE_DRIVER_LEDTIMING)[0]
        mem.add(25, {"r": 100, "g": 0, "b": 0})
        mem.add(3, {"r": 0, "g": 100, "b": 0}, leds=3, rotate=1)
        mem.add(50, {"r": 0, "g": 0, "b": 100}, leds=0, fade=True)
        call_and_wait(mem.write_data, "the LED timing write")
    timings = srv.vehicle(0).memory.led_timing.timings()
    assert [(t.duration, t.leds, t.fade, t.rotate) for t in timings] == [
        (25, 0, False, 0),
        (3, 3, False, 1),
        (50, 0, True, 0),
    ]
    assert near(timings[0].rgb, (100, 0, 0)) and near(timings[1].rgb, (0, 100, 0))
    assert near(timings[2].rgb, (0, 0, 100))


def test_led_memory_bounds(raw):
    srv, client = raw
    types = [h.mem_type for h in srv.vehicle(0).memory.handlers]
    ring, timing = types.index(0x10), types.index(0x17)
    assert client.write(ring, 23, b"\1\2")[5] == errno.EIO  # past the 24 bytes
    assert client.write(ring, 22, b"\1\2")[5] == 0
    assert client.read(ring, 20, 5)[5] == errno.EIO
    assert client.write(timing, 36, b"\1\2\3\4")[5] == 0  # the tenth timing
    assert client.write(timing, 40, b"\1")[5] == errno.EIO  # the listed size counts the hash
    assert client.read(timing, 40, 4)[5] == errno.EIO
    assert client.read(timing, 36, 4)[6:] == b"\1\2\3\4"


# -- Lighthouse -----------------------------------------------------------------------------
def geometry(k: float) -> LighthouseBsGeometry:
    g = LighthouseBsGeometry()
    g.origin = [k + 1.0, k + 2.0, k + 3.0]
    g.rotation_matrix = [[k + 4.0 + 3 * r + c for c in range(3)] for r in range(3)]
    g.valid = True
    return g


def calibration(k: float, uid: int) -> LighthouseBsCalibration:
    c = LighthouseBsCalibration()
    for s, sweep in enumerate(c.sweeps):
        for j, name in enumerate(("phase", "tilt", "curve", "gibmag", "gibphase")):
            setattr(sweep, name, k + 0.5 * s + 0.25 * j)
        sweep.ogeemag, sweep.ogeephase = k - 1.0, k - 2.0 - s
    c.uid, c.valid = uid, True
    return c


def read_all(scf) -> tuple[dict, dict]:
    helper = LighthouseMemHelper(scf.cf)
    geos = call_and_wait(helper.read_all_geos, "the geometry read")
    calibs = call_and_wait(helper.read_all_calibs, "the calibration read")
    return geos, calibs


def write_all(scf, geos: dict, calibs: dict) -> tuple[bool, bool]:
    helper = LighthouseMemHelper(scf.cf)
    ok_geo = call_and_wait(lambda cb: helper.write_geos(geos, cb), "the geometry write")
    ok_cal = call_and_wait(lambda cb: helper.write_calibs(calibs, cb), "the calibration write")
    return ok_geo, ok_cal


def same_geometry(a: LighthouseBsGeometry, b: LighthouseBsGeometry) -> bool:
    return (a.origin, a.rotation_matrix, a.valid) == (b.origin, b.rotation_matrix, b.valid)


def same_calibration(a: LighthouseBsCalibration, b: LighthouseBsCalibration) -> bool:
    sweeps = [s.as_file_object() for s in a.sweeps] == [s.as_file_object() for s in b.sweeps]
    return sweeps and (a.uid, a.valid) == (b.uid, b.valid)


def test_lighthouse_blocks_written_by_cflib_read_back(servers):
    srv = servers(decks=(LH,))
    geos = {0: geometry(0.0), 1: geometry(20.0)}
    calibs = {0: calibration(1.0, 1234), 1: calibration(1.5, 9876)}
    with connected(srv.uris[0]) as scf:
        before_geo, before_cal = read_all(scf)
        assert sorted(before_geo) == list(range(LH_MAX_BS))  # pages 4..15 fail: not there
        assert not any(g.valid for g in before_geo.values())
        assert not any(c.valid for c in before_cal.values())
        assert write_all(scf, geos, calibs) == (True, True)
        got_geo, got_cal = read_all(scf)
    assert all(same_geometry(got_geo[i], geos[i]) for i in geos)
    assert all(same_calibration(got_cal[i], calibs[i]) for i in calibs)
    assert not got_geo[2].valid and not got_cal[3].valid
    state = srv.vehicle(0).memory.lighthouse
    assert state.geometry_valid(1) and state.calibration_valid(0) and not state.geometry_valid(2)


def test_lighthouse_write_beyond_the_base_stations_fails(servers):
    srv = servers(decks=(LH,))
    with connected(srv.uris[0]) as scf:
        ok_geo, _ = write_all(scf, {LH_MAX_BS: geometry(5.0)}, {0: calibration(0.0, 7)})
        assert ok_geo is False


def test_lighthouse_blocks_survive_a_reboot_only_when_persisted(servers):
    srv = servers(decks=(LH,))
    geos, calibs = {0: geometry(0.0), 1: geometry(20.0)}, {1: calibration(1.5, 9876)}
    with connected(srv.uris[0]) as scf:
        write_all(scf, geos, calibs)
    srv.reboot(0)
    with connected(srv.uris[0]) as scf:
        got_geo, got_cal = read_all(scf)
        assert not got_geo[0].valid and not got_cal[1].valid  # RAM only: gone
        write_all(scf, geos, calibs)
    # LH_PERSIST_DATA (crtp_localization_service.c) for geometry 0 and calibration 1 only
    assert srv.vehicle(0).memory.lighthouse.persist(0b0001, 0b0010)
    srv.reboot(0)
    with connected(srv.uris[0]) as scf:
        got_geo, got_cal = read_all(scf)
    assert same_geometry(got_geo[0], geos[0]) and not got_geo[1].valid
    assert same_calibration(got_cal[1], calibs[1]) and not got_cal[0].valid


def test_lighthouse_system_type_change_clears_ram_and_is_stored(servers):
    srv = servers(decks=(LH,))
    with connected(srv.uris[0]) as scf:
        write_all(scf, {0: geometry(0.0)}, {0: calibration(0.0, 1)})
    state = srv.vehicle(0).memory.lighthouse
    state.set_system_type(2)  # the default: nothing changes
    assert state.geometry_valid(0) and state.calibration_valid(0)
    state.set_system_type(1)
    assert not state.geometry_valid(0) and not state.calibration_valid(0)
    srv.reboot(0)
    assert srv.vehicle(0).memory.lighthouse.system_type == 1


def test_lighthouse_bounds_and_partial_writes(raw):
    srv, client = raw
    lh = [h.mem_type for h in srv.vehicle(0).memory.handlers].index(0x14)
    full = struct.pack("<12f?", *range(12), True)
    for off in range(0, len(full), 20):
        assert client.write(lh, LH_PAGE_SIZE + off, full[off : off + 20])[5] == 0
    assert srv.vehicle(0).memory.lighthouse.geometry_valid(1)
    assert client.write(lh, LH_PAGE_SIZE, full[:4])[5] == 0  # a partial write: invalid
    assert not srv.vehicle(0).memory.lighthouse.geometry_valid(1)
    assert client.read(lh, LH_PAGE_SIZE + 40, 9)[5] == 0  # the last byte of the geometry
    assert client.read(lh, LH_PAGE_SIZE + 40, 10)[5] == errno.EIO  # one past it
    assert client.read(lh, LH_MAX_BS * LH_PAGE_SIZE, 4)[5] == errno.EIO  # no 5th station
    assert client.read(lh, LH_CALIB_START + 3 * LH_PAGE_SIZE + 57, 4)[5] == 0
    assert client.read(lh, LH_CALIB_START + 3 * LH_PAGE_SIZE + 58, 4)[5] == errno.EIO
    assert client.write(lh, LH_CALIB_START + LH_MAX_BS * LH_PAGE_SIZE, b"\0")[5] == errno.EIO


def test_lighthouse_config_writer_persists_over_a_reboot(servers):
    """cflib's LighthouseConfigWriter (lighthouse_mass_upload.py) sets lighthouse.systemType,
    writes the blocks and asks the drone to persist them (localization LH_PERSIST_DATA), then
    waits for the drone's answer; what it stored survives a power cycle."""
    from cflib.localization import LighthouseConfigFileManager, LighthouseConfigWriter

    path = str(Path(__file__).parent / "data" / "lighthouse.yaml")
    geos, calibs, system_type = LighthouseConfigFileManager.read(path)
    srv = servers(decks=("bcLighthouse4",))
    with connected(srv.uris[0]) as scf:
        done: list = []
        LighthouseConfigWriter(scf.cf).write_and_store_config_from_file(done.append, path)
        wait_for(done, 10.0, "the persist reply")
        assert int(scf.cf.param.get_value("lighthouse.systemType")) == system_type
    srv.reboot(0)
    lh = srv.vehicle(0).memory.lighthouse
    assert lh.system_type == system_type
    for bs in geos:
        if bs < 4:
            assert lh.geometry_valid(bs)
    for bs in calibs:
        if bs < 4:
            assert lh.calibration_valid(bs)
