"""The memory subsystem (CRTP port 4) against the real cflib over UDP on loopback, and raw.

What a Crazyflie 2.x firmware registers (mem.c, eeprom.c, configblockeeprom.c,
crtp_commander_high_level.c, deck_backend_onewire.c, deck_memory.c, deckctrl_dfu_memory.c):
the memories in registration order, the EEPROM config block (defaults, a write that survives
a power cycle, a broken block replaced at boot), the memory tester's patterns, the 1-wire
memories of attached decks, and the bounds of every handler (EIO outside).
"""

from __future__ import annotations

import errno
import struct
import time

import numpy as np
import pytest

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

from cflib.crazyflie.mem import MemoryElement  # noqa: E402
from cflib_support import MemoryClient, connected, run_bounded, wait_for  # noqa: E402

from petriplan.crtp.firmware.high_level import HighLevelCommander  # noqa: E402
from petriplan.crtp.firmware.memory import (  # noqa: E402
    CONFIG_BLOCK_MAGIC,
    EEPROM_SIZE,
    MemorySubsystem,
)
from petriplan.crtp.firmware.planner import Poly4D, encode_poly4d  # noqa: E402

pytestmark = pytest.mark.timeout(120)

MEM = 4
TYPES_WITHOUT_DECKS = [0x00, 0x12, 0x15, 0x19, 0x20]  # EEPROM, trajectories, tester, deck, DFU


@pytest.fixture(scope="module", autouse=True)
def drivers():
    import cflib.crtp

    cflib.crtp.init_drivers()


def eeprom_elements(scf) -> tuple[bool, dict]:
    ee = scf.cf.mem.get_mems(MemoryElement.TYPE_I2C)[0]
    done: list = []
    ee.update(done.append)
    wait_for(done, 3.0, "the EEPROM read")
    return ee.valid, dict(ee.elements)


@pytest.fixture
def raw(servers):
    srv = servers()
    client = MemoryClient(srv.ports[0])
    yield srv, client
    client.close()


# -- the list -------------------------------------------------------------------------------
def test_cflib_lists_the_memories_of_a_crazyflie_without_decks(servers):
    srv = servers()
    with connected(srv.uris[0]) as scf:
        mems = scf.cf.mem.mems
        assert [m.type for m in mems] == TYPES_WITHOUT_DECKS
        assert [m.id for m in mems] == list(range(len(TYPES_WITHOUT_DECKS)))
        sizes = {m.type: m.size for m in mems}
        assert sizes[MemoryElement.TYPE_I2C] == 0x1FFF  # eeprom.h EEPROM_SIZE
        assert sizes[MemoryElement.TYPE_TRAJ] == 4096
        assert sizes[MemoryElement.TYPE_MEMORY_TESTER] == 0x1000
        assert sizes[MemoryElement.TYPE_DECK_MEMORY] == 0x10000000 * 5
        assert len(scf.cf.mem.get_mems(MemoryElement.TYPE_TRAJ)) == 1
        assert len(scf.cf.mem.get_mems(MemoryElement.TYPE_1W)) == 0


def test_attached_decks_have_one_wire_memories(servers):
    srv = servers(decks=("bcFlow2", "bcZRanger2"))
    with connected(srv.uris[0]) as scf:
        types = [m.type for m in scf.cf.mem.mems]
        assert types == [0x00, 0x12, 0x15, 0x01, 0x01, 0x19, 0x20]  # found at deck discovery
        ows = scf.cf.mem.get_mems(MemoryElement.TYPE_1W)
        assert all(o.valid for o in ows)  # header and element CRCs as cflib checks them
        assert [o.elements["Board name"] for o in ows] == ["bcFlow2", "bcZRanger2"]
        assert [(o.vid, o.pid) for o in ows] == [(0xBC, 0x0F), (0xBC, 0x0E)]
        assert scf.cf.mem.ow_search(pid=0x0F) is ows[0]  # (cflib never sets OWElement.name)


# -- EEPROM ---------------------------------------------------------------------------------
def test_eeprom_config_block_is_written_and_survives_a_reboot(servers):
    srv = servers()
    with connected(srv.uris[0]) as scf:
        valid, el = eeprom_elements(scf)
        assert valid and el["version"] == 1  # the default block the firmware writes at boot
        assert (el["radio_channel"], el["radio_speed"]) == (80, 2)
        assert el["radio_address"] == 0xE7E7E7E7E7
        assert (el["pitch_trim"], el["roll_trim"]) == (0.0, 0.0)
        ee = scf.cf.mem.get_mems(MemoryElement.TYPE_I2C)[0]
        ee.elements.update(radio_channel=42, pitch_trim=0.5, radio_address=0xE7E7E7E701)
        done: list = []
        ee.write_data(lambda mem, addr: done.append(addr))
        wait_for(done, 3.0, "the EEPROM write")
    srv.reboot(0)
    with connected(srv.uris[0]) as scf:
        valid, el = eeprom_elements(scf)
        assert valid and el["radio_channel"] == 42 and el["pitch_trim"] == 0.5
        assert el["radio_address"] == 0xE7E7E7E701


def test_broken_config_block_is_replaced_by_the_default_at_boot(raw):
    srv, client = raw
    block = client.read(0, 0, 21)
    assert block[5] == 0 and struct.unpack_from("<I", block, 6)[0] == CONFIG_BLOCK_MAGIC
    assert block[6 + 5] == 80  # radio channel (after magic and version)
    assert client.write(0, 5, bytes((33,)))[5] == 0  # channel 33, checksum now wrong
    assert client.read(0, 5, 1)[6] == 33  # the EEPROM holds what was written ...
    srv.reboot(0)
    assert client.read(0, 5, 1)[6] == 80  # ... until configblockInit rejects the checksum


def test_version_0_config_block_is_upgraded_at_boot(raw):
    srv, client = raw
    body = struct.pack("<IBBBff", CONFIG_BLOCK_MAGIC, 0, 17, 1, 0.25, -0.5)
    v0 = body + bytes((sum(body) & 0xFF,))
    assert client.write(0, 0, v0)[5] == 0
    srv.reboot(0)
    block = client.read(0, 0, 21)[6:]
    magic, version, channel, speed, pitch, roll, upper, lower = struct.unpack_from(
        "<IBBBffBI", block
    )
    assert (version, channel, speed, pitch, roll) == (1, 17, 1, 0.25, -0.5)
    assert (upper << 32 | lower) == 0xE7E7E7E7E7  # the new field from the default
    assert block[20] == sum(block[:20]) & 0xFF


# -- memory tester --------------------------------------------------------------------------
def test_memory_tester_read_and_write_patterns_through_cflib(servers):
    srv = servers()
    with connected(srv.uris[0]) as scf:
        tester = scf.cf.mem.get_mems(MemoryElement.TYPE_MEMORY_TESTER)[0]
        got: list = []
        tester.read_data(5, 1000, got.append)
        wait_for(got, 5.0, "the tester read")
        assert tester.readValidationSuccess
        wrote: list = []
        tester.write_data(5, 1000, lambda mem, addr: wrote.append(addr))
        wait_for(wrote, 5.0, "the tester write")


def test_memory_tester_error_count_through_the_param_and_log_tocs(servers, raw):
    """cflib's sys_test test_memory_map: ``memTst.resetW`` is a parameter and
    ``memTst.errCntW`` a log variable of the drone (mem.c), wired to its memory tester."""
    from cflib.crazyflie.log import LogConfig
    from cflib.crazyflie.syncLogger import SyncLogger

    srv, client = raw
    client.write(2, 100, b"\x00\x00")  # breaks the tester's pattern: one error counted
    with connected(srv.uris[0]) as scf:

        def err_count() -> int:
            conf = LogConfig(name="memtester", period_in_ms=100)
            conf.add_variable("memTst.errCntW", "uint32_t")
            with SyncLogger(scf, conf) as logger:
                for entry in logger:
                    return int(entry[1]["memTst.errCntW"])
            raise AssertionError("no log entry")

        assert run_bounded(err_count, 10.0, "the errCntW log") == 1
        scf.cf.param.set_value("memTst.resetW", "1")
        run_bounded(lambda: scf.wait_for_params() or time.sleep(0.2), 5.0, "the param write")
        tester = scf.cf.mem.get_mems(MemoryElement.TYPE_MEMORY_TESTER)[0]
        wrote: list = []
        tester.write_data(5, 1000, lambda mem, addr: wrote.append(addr))
        wait_for(wrote, 5.0, "the tester write")
        assert run_bounded(err_count, 10.0, "the errCntW log") == 0


def test_memory_tester_counts_writes_that_break_the_pattern():
    hl = HighLevelCommander()
    mem = MemorySubsystem(lambda: hl)
    tester_id = 2
    assert mem.write(tester_id, 5, bytes(range(5, 29)))
    assert mem.tester.write_error_count == 0
    assert mem.write(tester_id, 5, bytes(24))  # a write always succeeds ...
    assert mem.write(tester_id, 100, b"\x64\x00")
    assert mem.tester.write_error_count == 2  # ... but counts one error per bad packet
    mem.tester.write_reset = 1  # memTst.resetW
    assert mem.write(tester_id, 0, b"\x00\x01")
    assert mem.tester.write_error_count == 0 and mem.tester.write_reset == 0


# -- bounds ---------------------------------------------------------------------------------
def test_reads_and_writes_outside_a_memory_answer_eio(raw):
    _, client = raw
    last = EEPROM_SIZE - 1
    assert client.read(0, last, 1)[5] == 0 and len(client.read(0, last, 1)) == 7
    assert client.read(0, last, 2) == struct.pack("<BI", 0, last) + bytes((errno.EIO,))
    assert client.write(0, last, b"\x01\x02")[5] == errno.EIO
    assert client.write(1, 4095, b"\x01")[5] == 0
    assert client.write(1, 4095, b"\x01\x02")[5] == errno.EIO
    assert client.read(1, 4090, 7)[5] == errno.EIO
    tester = client.read(2, 0xFFFFFFF0, 4)  # the tester has no bounds
    assert tester[5] == 0 and tester[6:] == bytes((0xF0, 0xF1, 0xF2, 0xF3))
    assert client.read(3, 0, 1)[6] == 3  # deck memory: version 3 ...
    assert client.read(3, 0x10000000, 4)[5] == errno.EIO  # ... no deck section behind it
    assert client.read(4, 0, 3)[6:] == bytes((1, 0, 2))  # DFU: version, 0 decks, can enable
    assert client.read(4, 0x10000, 4)[5] == errno.EIO  # no deck-ctrl deck answers
    assert client.read(0, 0, 25)[5] == errno.EIO  # the reply would not fit a packet
    assert client.read(9, 0, 1)[5] == errno.EIO  # no such memory
    assert client.write(9, 0, b"\x01")[5] == errno.EIO
    assert client.request(0, b"\x01") == b"\x01\x05"
    assert client.request(0, b"\x02\x09") == b"\x02\x09"
    info = client.request(0, b"\x02\x01")
    assert info[2] == 0x12 and struct.unpack_from("<I", info, 3)[0] == 4096
    assert len(info) == 7 + 8  # the firmware pads the serial number to 8 bytes


# -- trajectory memory ----------------------------------------------------------------------
def test_trajectory_memory_upload_reads_back(servers):
    from cflib.crazyflie.mem import Poly4D as CfPoly4D

    srv = servers()
    rng = np.random.default_rng(3)
    coeffs = rng.normal(size=(3, 4, 8)).astype(np.float32).astype(float)
    ours = encode_poly4d([Poly4D(c, 0.5 + k) for k, c in enumerate(coeffs)])
    with connected(srv.uris[0]) as scf:
        traj = scf.cf.mem.get_mems(MemoryElement.TYPE_TRAJ)[0]
        traj.trajectory = [
            CfPoly4D(0.5 + k, *(CfPoly4D.Poly(list(c[a])) for a in range(4)))
            for k, c in enumerate(coeffs)
        ]
        assert run_bounded(lambda: traj.write_data_sync(start_addr=100), 10.0, "upload")
        with srv.lock:
            stored = bytes(srv.vehicle(0).high_level.memory[100 : 100 + len(ours)])
        assert stored == ours
        back: list = []
        scf.cf.mem.mem_read_cb.add_callback(lambda mem, addr, data: back.append(bytes(data)))
        scf.cf.mem.read(traj, 100, len(ours))
        assert wait_for(back, 5.0, "the read-back") == ours
        traj.trajectory = traj.trajectory * 12  # 36 pieces: past the 4 KiB memory
        assert not run_bounded(traj.write_data_sync, 10.0, "too long an upload")
