"""Port 0, console: the firmware's debug prints, as cflib's ``Console`` receives them.

The firmware's ``DEBUG_PRINT`` writes ``"<MODULE>: <text>"`` into a console packet that is
sent when a newline arrives or when it is full (30 bytes: console.c ``consolePutchar``); the
packets wait in the CRTP transmit queue until a client is there.  Here the text comes from
:meth:`~petriplan.crtp.firmware.VirtualCrazyflie.debug_print` (the boot banner, controller and
estimator changes, supervisor messages, the app channel), is cut the same way, and is sent at
most :data:`PACKETS_PER_STEP` packets per 10 ms control step once a client has connected
after the (re)boot (UDP cannot tell that a client left, so nothing goes out before a new
connection: the text waits, as in the firmware's transmit queue).  The boot banner is printed
once per boot: like a real Crazyflie, a client that connects later than the first one sees
no banner (reboot the drone to see it again).  Input (channel 0 from
the client) is ignored, as the firmware does.
"""

from __future__ import annotations

from petriplan.crtp.packet import MAX_DATA_SIZE, CRTPPacket, Port
from petriplan.crtp.services.base import Service

__all__ = ["ConsoleService", "console_packets", "PACKETS_PER_STEP"]

#: console packets sent per 10 ms step at most (the rest wait for the next step)
PACKETS_PER_STEP = 8


def console_packets(text: str) -> tuple[list[bytes], str]:
    """Cut ``text`` into console payloads as ``consolePutchar`` does.

    Returns the complete payloads (each ends with a newline or holds 30 bytes) and the
    unfinished rest (kept until its newline arrives).
    """
    data = text.encode("utf-8", "replace")
    out: list[bytes] = []
    start = 0
    for i, byte in enumerate(data):
        if byte == 0x0A or i + 1 - start >= MAX_DATA_SIZE:
            out.append(data[start : i + 1])
            start = i + 1
    return out, data[start:].decode("utf-8", "replace")


class ConsoleService(Service):
    port = Port.CONSOLE

    def __init__(self, vehicle, send) -> None:
        super().__init__(vehicle, send)
        self._queue: list[bytes] = []
        self._rest = ""
        self._connected = False

    def on_new_connection(self) -> None:
        self._connected = True

    def handle(self, packet: CRTPPacket) -> None:
        """The firmware reads nothing from the console port."""

    def on_step(self) -> None:
        text = self.vehicle.take_console_text()
        if text:
            packets, self._rest = console_packets(self._rest + text)
            self._queue.extend(packets)
        if not self._connected:
            return
        for payload in self._queue[:PACKETS_PER_STEP]:
            self.send(CRTPPacket(int(Port.CONSOLE), 0, payload))
        del self._queue[:PACKETS_PER_STEP]
