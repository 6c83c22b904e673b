"""Exceptions of the CRTP layer, rooted in :mod:`petriplan.errors`.

Bad arguments (a port out of range, a payload too long) are :class:`~petriplan.errors.InputError`
subclasses; socket and link failures subclass :class:`OSError` / :class:`TimeoutError` so that
callers who only know the builtins still catch them.
"""

from __future__ import annotations

from petriplan.errors import InputError, PetriplanError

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


class TransportError(CrtpError, OSError):
    """A socket that cannot be opened, bound or used."""


class LinkTimeoutError(CrtpError, TimeoutError):
    """A client-side wait (connect, parameters, flight) that ran out of time."""


class FlightError(CrtpError, RuntimeError):
    """A flight that could not be carried out (link lost, drone locked, bad plan)."""
