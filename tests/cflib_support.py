"""Helpers of the tests that drive simulated Crazyflies with the real cflib over UDP: bounded
waits (a hung cflib call fails the test instead of hanging it), a bare connection, and a raw
port-4 (memory) client."""

from __future__ import annotations

import socket
import struct
import threading
import time
from contextlib import contextmanager

import pytest
from cflib.crazyflie import Crazyflie
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie

MEM = 4


def run_bounded(fn, timeout_s: float, what: str):
    box: dict = {}

    def target():
        try:
            box["value"] = fn()
        except BaseException as exc:  # handed to the test thread
            box["error"] = exc

    t = threading.Thread(target=target, daemon=True, name=f"bounded-{what}")
    t.start()
    t.join(timeout_s)
    if t.is_alive():
        pytest.fail(f"{what} did not return within {timeout_s} s")
    if "error" in box:
        raise box["error"]
    return box.get("value")


@contextmanager
def connected(uri: str):
    scf = SyncCrazyflie(uri, cf=Crazyflie(rw_cache=None))
    run_bounded(scf.open_link, 10.0, "open_link")
    try:
        yield scf
    finally:
        run_bounded(scf.close_link, 10.0, "close_link")


def wait_for(box: list, timeout_s: float, what: str):
    end = time.monotonic() + timeout_s
    while not box:
        if time.monotonic() > end:
            pytest.fail(f"timed out after {timeout_s} s waiting for {what}")
        time.sleep(0.01)
    return box[0]


class MemoryClient:
    """A bare UDP client speaking CRTP port 4 (memory) to one drone."""

    def __init__(self, port: int) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.settimeout(1.0)
        self.addr = ("127.0.0.1", port)

    def request(self, channel: int, data: bytes) -> bytes:
        self.sock.sendto(bytes(((MEM << 4) | channel,)) + data, self.addr)
        while True:
            reply = self.sock.recv(64)
            if reply[0] >> 4 == MEM:
                return reply[1:]

    def read(self, mem_id: int, addr: int, length: int) -> bytes:
        return self.request(1, struct.pack("<BIB", mem_id, addr, length))

    def write(self, mem_id: int, addr: int, data: bytes) -> bytes:
        return self.request(2, struct.pack("<BI", mem_id, addr) + data)

    def close(self) -> None:
        self.sock.close()
