"""Simulated Crazyflies that speak Bitcraze's CRTP over UDP, for the unmodified ``cflib``.

Layers, lowest first (each imports only the layers listed before it):

* :mod:`~petriplan.crtp.packet` -- :class:`CRTPPacket`, the header/payload codec;
* :mod:`~petriplan.crtp.transport` -- :class:`UdpTransport`, one socket per drone, the wire
  format of cflib >= 0.1.32's ``udpdriver``;
* :mod:`~petriplan.crtp.firmware` -- commander, supervisor (watchdog), high-level commander
  and the parameter/log tables of one drone, around :mod:`petriplan.drone`'s simulator;
* :mod:`~petriplan.crtp.services` -- one packet handler per CRTP port;
* :mod:`~petriplan.crtp.server` -- :class:`CrazyflieServer`, N drones in real time, and its
  broadcast port; :mod:`~petriplan.crtp.broadcast` -- :class:`Broadcaster`, packets to every
  drone of a server at once.

:mod:`~petriplan.crtp.client` (flying planned waypoints and uploaded trajectories through cflib,
from :mod:`~petriplan.crtp.cflib_link`, :mod:`~petriplan.crtp.flight` and
:mod:`~petriplan.crtp.trajectories`) is the only part that imports cflib, lazily; nothing
here imports the planning packages.  Connect cflib with ``udp://127.0.0.1:19850`` (drone 0;
drone i on port 19850 + i).  See ``docs/crtp.md``.
"""

from __future__ import annotations

import importlib

# Public names and the module that defines each.  They are imported on first use (PEP 562),
# so that importing a low layer (``petriplan.crtp.packet``) does not load the higher ones.
_EXPORTS = {
    "CRTPPacket": "packet",
    "Port": "packet",
    "MAX_DATA_SIZE": "packet",
    "Transport": "transport",
    "UdpTransport": "transport",
    "CrazyflieServer": "server",
    "ServerConfig": "server",
    "DroneStatus": "server",
    "DEFAULT_BASE_PORT": "server",
    "Broadcaster": "broadcast",
    "DECKS": "firmware",
    "SupervisorState": "firmware",
    "InfoBit": "firmware",
    "Poly4D": "firmware",
    "CrtpError": "errors",
    "PacketError": "errors",
    "TransportError": "errors",
    "LinkTimeoutError": "errors",
    "FlightError": "errors",
}

__all__ = list(_EXPORTS)


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
