"""Helpers shared by the command modules: option types, summaries, output files."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from petriplan.errors import InputError

__all__ = ["positive_float", "positive_int", "nonnegative_float", "check_output_path", "Printer"]


def positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, found {text!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"expected a positive number, found {text!r}")
    return v


def nonnegative_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, found {text!r}") from None
    if not (math.isfinite(v) and v >= 0):
        raise argparse.ArgumentTypeError(f"expected a number >= 0, found {text!r}")
    return v


def positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, found {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, found {text!r}")
    return v


def add_decomposition_options(p) -> None:
    """``--decomposition`` and ``--cell-size``, as ``plan`` and ``route`` take them."""
    from petriplan.geometry import METHODS

    p.add_argument(
        "--decomposition",
        choices=METHODS,
        help="cell decomposition (default: the scenario's, else triangular)",
    )
    p.add_argument(
        "--cell-size",
        type=positive_float,
        metavar="L",
        help="rectangular: largest cell side; grid: the squares' side (refused by the others)",
    )
    from petriplan.geometry import DEFAULT_MAX_CELLS

    p.add_argument(
        "--max-cells",
        type=positive_int,
        metavar="N",
        help=f"refuse decompositions of more than N cells (default {DEFAULT_MAX_CELLS:,})",
    )


def check_output_path(
    path: str | None, option: str, suffixes: tuple[str, ...] | None = None
) -> None:
    """Fail early (before any work) on an output path that cannot be written."""
    if path is None or path == "-":
        return
    p = Path(path)
    if suffixes is not None and p.suffix.lower() not in suffixes:
        raise InputError(
            f"unsupported file type '{p.suffix or '(none)'}' for {path} "
            f"(use one of {', '.join(suffixes)})",
            field=option,
        )
    folder = p.parent if str(p.parent) else Path(".")
    if not folder.is_dir():
        raise InputError(f"the folder {folder} does not exist", field=option)
    if p.is_dir():
        raise InputError(f"{path} is a folder", field=option)


class Printer:
    """Human-readable output: stdout, or stderr when stdout carries JSON."""

    def __init__(self, to_stderr: bool = False, quiet: bool = False):
        self.stream = sys.stderr if to_stderr else sys.stdout
        self.quiet = quiet

    def __call__(self, *lines: str) -> None:
        if self.quiet:
            return
        for line in lines:
            print(line, file=self.stream)

    def warn(self, message: str) -> None:
        print(f"petriplan: warning: {message}", file=sys.stderr)
