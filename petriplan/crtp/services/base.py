"""The service base class and the port router (the service modules import these; the
package's ``__init__`` assembles them, so no service module imports its package)."""

from __future__ import annotations

import logging
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterable
from typing import ClassVar

from petriplan.crtp.firmware import VirtualCrazyflie
from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.errors import InternalError

__all__ = ["Service", "Router", "SendFn", "POWER_COMMAND"]

logger = logging.getLogger("petriplan.crtp.services")

SendFn = Callable[[CRTPPacket], object]

#: First payload byte of the null packets that carry power-switch commands to the nRF51.
POWER_COMMAND = b"\xfe"


class Service(ABC):
    """Handler of one CRTP port for one drone."""

    port: ClassVar[Port]

    def __init__(self, vehicle: VirtualCrazyflie, send: SendFn) -> None:
        self.vehicle = vehicle
        self._send = send

    def send(self, packet: CRTPPacket) -> None:
        self._send(packet)

    @abstractmethod
    def handle(self, packet: CRTPPacket) -> None:
        """Process one packet addressed to this port."""

    def on_new_connection(self) -> None:  # noqa: B027 - optional hook, empty by default
        """A new client took over the link (reset per-connection state)."""

    def on_step(self) -> None:  # noqa: B027 - optional hook, empty by default
        """Called after each 10 ms control step (periodic output)."""


class Router:
    """Dispatches packets to services by port; unknown ports are dropped."""

    def __init__(self, services: Iterable[Service]) -> None:
        self._services: dict[int, Service] = {}
        for s in services:
            if int(s.port) in self._services:
                raise InternalError(f"two services for port {int(s.port)}")
            self._services[int(s.port)] = s

    def service(self, port: int) -> Service | None:
        return self._services.get(int(port))

    def dispatch(self, packet: CRTPPacket) -> None:
        # a null packet is ignored, except the nRF51's power commands ``[0xFE, cmd, ...]``
        # (cflib's PowerSwitch), which the link service answers
        if packet.is_null and packet.data[:1] != POWER_COMMAND:
            return
        service = self._services.get(packet.port)
        if service is None:
            logger.debug("no service on port %d; dropped %r", packet.port, packet)
            return
        service.handle(packet)

    def new_connection(self) -> None:
        for s in self._services.values():
            s.on_new_connection()

    def step(self) -> None:
        for s in self._services.values():
            s.on_step()
