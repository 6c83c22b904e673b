"""Exceptions of the CRTP layer, rooted in :mod:`petriplan.errors`.

Bad arguments (a port out of range, a payload too long) are :class:`~petriplan.errors.InputError`
subclasses (exit code 2).  Socket and link failures (a port already in use, a drone nobody
serves, a link lost in flight) are :class:`~petriplan.errors.EnvironmentFault` subclasses
(exit code 5), so also :class:`OSError` (and :class:`TimeoutError` for timeouts): callers who
only know the builtins still catch them.
"""

from __future__ import annotations

from petriplan.errors import EnvironmentFault, InputError, PetriplanError

__all__ = [
    "CrtpError",
    "PacketError",
    "TransportError",
    "LinkTimeoutError",
    "FlightError",
]


class CrtpError(PetriplanError):
    """Base class of the errors raised by :mod:`petriplan.crtp`."""


class PacketError(CrtpError, InputError):
    """A CRTP packet that cannot be built or decoded (bad port, channel or size)."""


class TransportError(CrtpError, EnvironmentFault):
    """A socket that cannot be opened, bound or used."""

    def __str__(self) -> str:  # the message alone, without OSError's "[Errno 98]" prefix
        return str(self.strerror) if self.strerror else super().__str__()


class LinkTimeoutError(CrtpError, EnvironmentFault, TimeoutError):
    """A client-side wait (connect, parameters, flight) that ran out of time."""


class FlightError(CrtpError, EnvironmentFault):
    """A flight that could not be carried out (connection refused, link lost, drone locked)."""
