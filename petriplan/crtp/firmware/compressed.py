"""Compressed trajectories: the firmware's ``pptraj_compressed.c`` format, decoded.

cflib writes them with ``CompressedStart`` followed by ``CompressedSegment`` objects
(``cflib/crazyflie/mem/trajectory_memory.py``); the firmware decodes them while flying.  This
module re-expresses the decoding (no code taken): the bytes become ordinary
:class:`~petriplan.crtp.firmware.planner.Poly4D` pieces, which the planner then flies.

Layout, little-endian:

* start: ``int16 x, y, z`` [mm] and ``int16 yaw`` [1/10 degree];
* each piece: ``uint8`` storage types (2 bits each: x, y, z, yaw from the low bits), ``uint16``
  duration [ms], then per axis its control points as ``int16`` (mm, or 1/10 degree): 0 for a
  constant (the previous end), 1 for a line, 3 for a cubic Bézier, 7 for a 7th-order Bézier;
  the first control point of every axis is the previous piece's end, which is not stored;
* a piece of duration 0 ends the trajectory (after it the drone holds the last end point).

Bézier control points become polynomial coefficients as ``polybezier`` (``pptraj.c``) does:
the Bernstein form in normalised time converted to powers of t, then stretched to the
piece's duration.
"""

from __future__ import annotations

import math
import struct
from math import comb

import numpy as np

from petriplan.crtp.firmware.planner import Poly4D

__all__ = [
    "CompressedTrajectory",
    "decode_compressed",
    "bezier_to_poly",
    "STORED_DISTANCE_SCALE",
    "STORED_ANGLE_SCALE",
]

#: stored distances are millimetres
STORED_DISTANCE_SCALE = 1000.0
#: stored angles are tenths of a degree
STORED_ANGLE_SCALE = 1800.0 / math.pi
#: control points stored per storage type (constant, linear, cubic Bézier, 7th-order Bézier)
_STORED_POINTS = (0, 1, 3, 7)
_START = struct.Struct("<hhhh")
_HEADER = struct.Struct("<BH")


def bezier_to_poly(points: np.ndarray, duration_s: float) -> np.ndarray:
    """(8,) coefficients (ascending powers of t [s]) of the Bézier curve with ``points``
    (1, 2, 4 or 8 control points) over ``duration_s``: a constant, a line, or the Bernstein
    polynomial of degree ``len(points) - 1`` rewritten in powers of ``t / duration_s``."""
    x = np.asarray(points, dtype=float)
    out = np.zeros(8)
    if len(x) == 1:
        out[0] = x[0]
        return out
    if len(x) == 2:
        out[0], out[1] = x[0], (x[1] - x[0]) / duration_s
        return out
    n = len(x) - 1
    for j in range(n + 1):
        # coefficient of tau^j: C(n, j) * sum_i (-1)^(j - i) C(j, i) x_i
        s = sum((-1) ** (j - i) * comb(j, i) * x[i] for i in range(j + 1))
        out[j] = comb(n, j) * s / duration_s**j
    return out


def _poly_end(coeffs: np.ndarray, duration_s: float) -> np.ndarray:
    """(4,) value of ``coeffs (4, 8)`` at ``duration_s``."""
    return coeffs @ (duration_s ** np.arange(8))


class CompressedTrajectory:
    """A decoded compressed trajectory: ``start (4,)`` (x, y, z [m], yaw [rad]) and its
    ``pieces`` (:class:`Poly4D`, coefficients in seconds)."""

    def __init__(self, start: np.ndarray, pieces: tuple[Poly4D, ...]) -> None:
        self.start = start
        self.pieces = pieces

    @property
    def duration_s(self) -> float:
        return float(sum(p.duration_s for p in self.pieces))

    def flyable_pieces(self) -> tuple[Poly4D, ...]:
        """The pieces with a duration (after the last, the drone holds its end point), or
        one constant piece at the start when there are none."""
        moving = tuple(p for p in self.pieces if p.duration_s > 0)
        if moving:
            return moving
        hold = np.zeros((4, 8))
        hold[:, 0] = self.start
        return (Poly4D(hold, 0.0),)


def decode_compressed(data: bytes, offset: int = 0) -> CompressedTrajectory | None:
    """Decode the compressed trajectory at ``offset`` of ``data`` (the trajectory memory),
    up to its terminating piece or the end of ``data``; None when not even the start fits."""
    if offset < 0 or offset + _START.size > len(data):
        return None
    x, y, z, yaw = _START.unpack_from(data, offset)
    prev = np.array(
        [
            x / STORED_DISTANCE_SCALE,
            y / STORED_DISTANCE_SCALE,
            z / STORED_DISTANCE_SCALE,
            yaw / STORED_ANGLE_SCALE,
        ]
    )
    start = prev.copy()
    pos = offset + _START.size
    pieces: list[Poly4D] = []
    scales = (STORED_DISTANCE_SCALE,) * 3 + (STORED_ANGLE_SCALE,)
    while pos + _HEADER.size <= len(data):
        types, duration_ms = _HEADER.unpack_from(data, pos)
        pos += _HEADER.size
        kinds = [(types >> (2 * k)) & 0x03 for k in range(4)]
        if duration_ms == 0:
            break
        n_values = sum(_STORED_POINTS[k] for k in kinds)
        if pos + 2 * n_values > len(data):
            break
        duration = duration_ms / 1000.0
        coeffs = np.zeros((4, 8))
        for axis, kind in enumerate(kinds):
            n = _STORED_POINTS[kind]
            stored = struct.unpack_from(f"<{n}h", data, pos)
            pos += 2 * n
            points = np.array([prev[axis], *(v / scales[axis] for v in stored)])
            coeffs[axis] = bezier_to_poly(points, duration)
        pieces.append(Poly4D(coeffs, duration))
        prev = _poly_end(coeffs, duration)
    return CompressedTrajectory(start, tuple(pieces))
