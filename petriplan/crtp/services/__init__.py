"""CRTP services: one module per port, each a packet handler of one simulated drone.

A service receives packets through :meth:`Service.handle` and answers only through the
``send`` callable it was given; it never sees a socket.  It acts on the drone through the
firmware object (:class:`~petriplan.crtp.firmware.VirtualCrazyflie`).  :class:`Router`
dispatches packets by port and forwards the per-connection reset and the 100 Hz tick.

=====  ======================================  ===========================================
port   module                                  what
=====  ======================================  ===========================================
0      :mod:`.console`                         debug prints (boot banner, messages)
2      :mod:`.param`                           parameter TOC v2, read, write, misc
3      :mod:`.commander`                       roll/pitch/yaw-rate/thrust setpoints
4      :mod:`.memory`                          memory list (empty)
5      :mod:`.log`                             log TOC v2, blocks, periodic data
6      :mod:`.localization`                    legacy emergency stop (generic channel)
7      :mod:`.generic_commander`               generic setpoints, notify-setpoint-stop
8      :mod:`.high_level`                      high-level commander
9      :mod:`.supervisor`                      state bitfield, arming, emergency stop
13     :mod:`.platform`                        protocol/firmware version, platform commands
15     :mod:`.link`                            echo, source string, sink, power switch
=====  ======================================  ===========================================
"""

from __future__ import annotations

from petriplan.crtp.firmware import VirtualCrazyflie
from petriplan.crtp.packet import CRTPPacket
from petriplan.crtp.services.base import Router, SendFn, Service

__all__ = ["Service", "Router", "SendFn", "default_services"]


def default_services(vehicle: VirtualCrazyflie, send: SendFn) -> list[Service]:
    """Every service of the simulated Crazyflie, for ``vehicle``, answering through ``send``."""
    from petriplan.crtp.services.commander import CommanderService
    from petriplan.crtp.services.console import ConsoleService
    from petriplan.crtp.services.generic_commander import GenericCommanderService
    from petriplan.crtp.services.high_level import HighLevelService
    from petriplan.crtp.services.link import LinkService
    from petriplan.crtp.services.localization import LocalizationService
    from petriplan.crtp.services.log import LogService
    from petriplan.crtp.services.memory import MemoryService
    from petriplan.crtp.services.param import ParamService
    from petriplan.crtp.services.platform import PlatformService
    from petriplan.crtp.services.supervisor import SupervisorService

    classes = (
        ConsoleService,
        PlatformService,
        MemoryService,
        ParamService,
        LogService,
        CommanderService,
        GenericCommanderService,
        HighLevelService,
        SupervisorService,
        LocalizationService,
    )

    def powered_send(packet: CRTPPacket) -> object:
        # with the STM32 switched off only the nRF51 (the link's power commands) answers
        return send(packet) if vehicle.powered else None

    link = LinkService(vehicle, powered_send, radio_send=send)
    services: list[Service] = [link, *(cls(vehicle, powered_send) for cls in classes)]
    for service in services:
        _count_and_gate(service, vehicle, gate=service is not link)

    def forget_connection() -> None:
        for service in services:
            service.on_new_connection()

    link.on_boot = forget_connection
    return services


def _count_and_gate(service: Service, vehicle: VirtualCrazyflie, *, gate: bool) -> None:
    """Every packet ``service`` gets counts in ``vehicle.packets_seen``; with ``gate`` it
    reaches the service only while the STM32 is powered."""
    handle = service.handle

    def gated(packet: CRTPPacket) -> None:
        vehicle.packets_seen += 1
        if vehicle.powered or not gate:
            handle(packet)

    setattr(service, "handle", gated)  # noqa: B010 - an instance attribute shadows the method
