"""Trajectory memory formats on the sending side: poly4d sizes and a compressed encoder.

The firmware's trajectory memory holds 4096 bytes (``trajectory_memory`` in
``crtp_commander_high_level.c``).  A poly4d piece takes 132 bytes there (``struct
poly4d``: 4 x 8 float coefficients and a float duration, ``pptraj.h``), so at most 31
pieces fit.  The compressed format (``pptraj_compressed.c``, decoded on the drone side by
:mod:`petriplan.crtp.firmware.compressed`) stores every axis of a piece as Bézier control
points in int16 millimetres (yaw: tenths of a degree) and durations in milliseconds, and only
as many control points as the axis needs (none for an axis that stays put), so a mission's
rest-to-rest moves take 17-45 bytes each instead of 132.

:func:`encode_compressed` writes ``(duration_s, coeffs (4, 8))`` pieces (ascending powers of
t [s]) in that format, re-expressed from the layout the firmware reads (no code taken):
``int16 x, y, z, yaw`` start; per piece a ``uint8`` of 2-bit storage types (x, y, z, yaw from
the low bits: 0 constant, 1 line, 2 cubic, 3 7th-order Bézier), a ``uint16`` duration [ms]
and the control points after the first (which is the previous piece's end); a piece of
duration 0 ends the trajectory.  Times are rounded on the cumulative clock (piece ends to
the millisecond, so rounding never accumulates), pieces longer than 65.535 s are split.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Sequence
from math import comb

import numpy as np

from petriplan.errors import InputError

__all__ = [
    "POLY4D_BYTES",
    "TRAJECTORY_MEMORY_BYTES",
    "MAX_POLY4D_PIECES",
    "poly4d_bytes",
    "poly_to_bezier",
    "split_piece",
    "encode_compressed",
]

#: bytes of one poly4d piece in the trajectory memory, and that memory's size
POLY4D_BYTES, TRAJECTORY_MEMORY_BYTES = 132, 4096
#: poly4d pieces that fit the memory
MAX_POLY4D_PIECES = TRAJECTORY_MEMORY_BYTES // POLY4D_BYTES
#: the longest piece a uint16 millisecond duration holds [ms]
_MAX_PIECE_MS = 65535
#: stored units per metre and per radian (pptraj_compressed.c's scales)
_SCALES = (1000.0, 1000.0, 1000.0, 1800.0 / math.pi)
_START = struct.Struct("<hhhh")
_HEADER = struct.Struct("<BH")


def poly4d_bytes(n_pieces: int) -> int:
    """Bytes ``n_pieces`` poly4d pieces take in the trajectory memory."""
    return POLY4D_BYTES * n_pieces


def poly_to_bezier(coeffs: np.ndarray, duration_s: float, degree: int = 7) -> np.ndarray:
    """(degree + 1,) Bézier control points of the polynomial ``coeffs (8,)`` (ascending
    powers of t [s], degree at most ``degree``) over ``[0, duration_s]``: the inverse of
    :func:`~petriplan.crtp.firmware.compressed.bezier_to_poly`.

    With ``b_j = a_j T^j`` the coefficients in normalised time, the control points of the
    degree-n Bernstein form are ``c_i = sum_{j <= i} C(i, j) / C(n, j) b_j``.
    """
    a = np.asarray(coeffs, dtype=float)
    b = a[: degree + 1] * duration_s ** np.arange(degree + 1)
    return np.array(
        [sum(comb(i, j) / comb(degree, j) * b[j] for j in range(i + 1)) for i in range(degree + 1)]
    )


def split_piece(coeffs: np.ndarray, at_s: float) -> np.ndarray:
    """The coefficients of ``p(t + at_s)``: the part of a piece after ``at_s`` on its own
    clock (binomial expansion; the part before is the piece itself)."""
    a = np.asarray(coeffs, dtype=float)
    shifted = np.zeros_like(a)
    for k in range(8):
        for j in range(k, 8):
            shifted[..., k] += comb(j, k) * a[..., j] * at_s ** (j - k)
    return shifted


def _ms_pieces(pieces: Sequence[tuple[float, np.ndarray]]) -> list[tuple[int, np.ndarray]]:
    """The pieces with integer-millisecond durations: piece ends rounded on the cumulative
    clock (each piece stretched by its rounding, under half a millisecond), pieces that
    round to nothing dropped, pieces over 65.535 s split."""
    out: list[tuple[int, np.ndarray]] = []
    t_end, done_ms = 0.0, 0
    for duration, coeffs in pieces:
        t_end += float(duration)
        total_ms = round(t_end * 1000.0) - done_ms
        if total_ms <= 0:
            continue
        stretch = float(duration) / (total_ms / 1000.0)  # p(t' * stretch) on the stored clock
        c = np.asarray(coeffs, dtype=float) * stretch ** np.arange(8)
        left = total_ms
        while left > 0:
            ms = min(left, _MAX_PIECE_MS)
            out.append((ms, c))
            if left > ms:
                c = split_piece(c, ms / 1000.0)
            left -= ms
        done_ms += total_ms
    return out


def _storage(coeffs: np.ndarray, duration_s: float, scale: float, prev: int) -> tuple[int, list]:
    """The storage type and stored values of one axis of a piece (``coeffs (8,)``, stored
    units = ``scale`` x SI, the curve starting at the stored ``prev``): the least of
    constant, line, cubic and 7th-order Bézier whose degree holds the polynomial (to a
    twentieth of a stored unit)."""
    powers = np.abs(coeffs) * duration_s ** np.arange(8) * scale
    for kind, degree in ((0, 0), (1, 1), (2, 3), (3, 7)):
        if kind < 3 and float(np.sum(powers[degree + 1 :])) >= 0.05:
            continue
        if degree == 0:
            if round(coeffs[0] * scale) == prev:
                return 0, []
            continue  # a constant elsewhere: a line from the previous end to it
        points = poly_to_bezier(coeffs, duration_s, degree) * scale
        return kind, [round(v) for v in points[1:]]
    raise AssertionError("unreachable: degree 7 always holds")


def _int16(value: int, axis: int) -> int:
    if not -32768 <= value <= 32767:
        what = "yaw" if axis == 3 else "xyz"[axis]
        raise InputError(
            f"{what} = {value / _SCALES[axis]:g} is outside what the compressed format stores "
            "(int16 millimetres: +-32.767 m; tenths of a degree for yaw)",
            field="pieces",
        )
    return value


def encode_compressed(pieces: Sequence[tuple[float, np.ndarray]]) -> bytes:
    """The compressed trajectory (``pptraj_compressed.c``'s format) of poly4d ``pieces``.

    Parameters
    ----------
    pieces : sequence of (float, array_like)
        ``(duration_s, coeffs (4, 8))``: x, y, z [m] and yaw [rad] polynomials in ascending
        powers of t [s], continuous from piece to piece.

    Returns
    -------
    bytes
        The start, one record per piece (split at 65.535 s) and the terminating piece.

    Raises
    ------
    InputError
        For a coordinate outside the int16 range of the format.
    """
    ms_pieces = _ms_pieces(pieces)
    first = np.asarray(pieces[0][1], dtype=float)[:, 0] if pieces else np.zeros(4)
    prev = [_int16(round(first[k] * _SCALES[k]), k) for k in range(4)]
    out = bytearray(_START.pack(*prev))
    for ms, coeffs in ms_pieces:
        types, values = 0, []
        for axis in range(4):
            kind, stored = _storage(coeffs[axis], ms / 1000.0, _SCALES[axis], prev[axis])
            types |= kind << (2 * axis)
            values += [_int16(v, axis) for v in stored]
            if stored:
                prev[axis] = stored[-1]
        out += _HEADER.pack(types, ms) + struct.pack(f"<{len(values)}h", *values)
    out += _HEADER.pack(0, 0)  # the end (stale bytes after it are never read)
    return bytes(out)
