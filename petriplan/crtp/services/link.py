"""Port 15, link control, and the nRF51's power switch.

=======  ==================  ===============================================================
channel  request             reply
=======  ==================  ===============================================================
0 echo   any payload         the same payload (cflib's link statistics ping ``[0x00, f64]``),
                             at most 25 per 10 ms step (a USB link's rate), the rest in order
1 source any                 ``"Bitcraze Crazyflie"`` padded with NULs to 30 bytes (cflib
                             checks the first 18 bytes to enable protocol versioning)
2 sink   any                 none
3 null   ``[0xFE, cmd, ...]`` the request itself (the radio's acknowledgement cflib's
                             ``PowerSwitch`` waits for), even with the STM32 off; other null
                             packets are dropped by the transport / router
=======  ==================  ===============================================================

Power commands (cflib/utils/power_switch.py; the nRF51 firmware acts on them, not the STM32):
``0x01`` all off and ``0x02`` STM32 off switch the simulated STM32 off (motors stop, no
service answers: :meth:`~petriplan.crtp.firmware.VirtualCrazyflie.power_off`); ``0x03``
STM32 on boots it again (:meth:`~petriplan.crtp.firmware.VirtualCrazyflie.power_on`: defaults
and persistent parameters, the boot banner, log blocks gone); ``0xF0 [1]`` (reboot to
firmware) does both; ``0xF0 [0]`` (reboot to the bootloader, not simulated) leaves the STM32
off; ``0xFF`` (reset init) only acknowledges.  A simulated power cycle keeps the body where it
is (a drone switched off in the air falls).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable

from petriplan.crtp.packet import MAX_DATA_SIZE, CRTPPacket, Port
from petriplan.crtp.services.base import SendFn, Service

__all__ = ["LinkService", "SOURCE_STRING", "POWER_ALL_OFF", "POWER_STM_OFF", "POWER_STM_ON"]

SOURCE_STRING = b"Bitcraze Crazyflie"
CH_ECHO, CH_SOURCE, CH_SINK, CH_NULL = 0, 1, 2, 3
POWER_PREFIX = 0xFE
POWER_ALL_OFF, POWER_STM_OFF, POWER_STM_ON = 0x01, 0x02, 0x03
POWER_RESET_INIT, POWER_RESET = 0xFF, 0xF0
#: echoes answered per 10 ms control step (2,500 a second: about what a Crazyflie's USB link
#: carries; cflib's sys_test asks for more than 1,500); the rest wait their turn, in order
ECHOES_PER_STEP = 25
#: echo requests kept waiting at most (the firmware's queues are finite: more are dropped)
MAX_WAITING_ECHOES = 8192


class LinkService(Service):
    port = Port.LINK

    def __init__(self, vehicle, send: SendFn, *, radio_send: SendFn | None = None) -> None:
        super().__init__(vehicle, send)
        #: sends even while the STM32 is off (the nRF51's acknowledgements)
        self._radio_send = radio_send or send
        #: called after a simulated power-on (the services forget the old connection's state)
        self.on_boot: Callable[[], None] | None = None
        self._echo_budget = ECHOES_PER_STEP
        self._waiting: deque[CRTPPacket] = deque()

    def on_new_connection(self) -> None:
        self._waiting.clear()

    def on_step(self) -> None:
        self._echo_budget = ECHOES_PER_STEP
        while self._waiting and self._echo_budget > 0:
            self._echo(self._waiting.popleft())

    def _echo(self, packet: CRTPPacket) -> None:
        self._echo_budget -= 1
        self.send(packet.reply(packet.data))

    def handle(self, packet: CRTPPacket) -> None:
        if packet.channel == CH_NULL:
            if packet.data[:1] == bytes((POWER_PREFIX,)) and len(packet.data) >= 2:
                self._power(packet)
        elif packet.channel == CH_ECHO:
            if self._echo_budget > 0 and not self._waiting:
                self._echo(packet)
            elif len(self._waiting) < MAX_WAITING_ECHOES:
                self._waiting.append(packet)
        elif packet.channel == CH_SOURCE:
            self.send(packet.reply(SOURCE_STRING.ljust(MAX_DATA_SIZE, b"\0")))

    def _power(self, packet: CRTPPacket) -> None:
        cmd = packet.data[1]
        v = self.vehicle
        self._radio_send(CRTPPacket(packet.port, packet.channel, packet.data, 3))
        if cmd in (POWER_ALL_OFF, POWER_STM_OFF):
            v.power_off()
        elif cmd == POWER_STM_ON and not v.powered:
            self._boot()
        elif cmd == POWER_RESET:
            v.power_off()
            if packet.data[2:3] == b"\x01":
                self._boot()

    def _boot(self) -> None:
        self.vehicle.power_on()
        if self.on_boot is not None:
            self.on_boot()
