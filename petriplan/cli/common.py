"""Helpers shared by the command modules: option types, summaries, output files."""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import sys
import tempfile
import time
from pathlib import Path

from petriplan.cli.flags import flag_wording
from petriplan.errors import InputError

__all__ = [
    "refuse",
    "positive_float",
    "positive_int",
    "nonnegative_float",
    "check_output_path",
    "Printer",
]


#: the help of ``--task`` (plan, fly, mission)
TASK_HELP = (
    "a robot's own task, e.g. g1:'F (Pick & F Drop)' (repeatable; planned with the mission, "
    "Boolean or temporal; overrides the scenario's task for that robot; needs petriplan[ltl])"
)


def refuse(args: argparse.Namespace, flags: dict[str, str], reason: str) -> None:
    """Exit 2 (InputError) when one of ``flags`` (attribute -> flag) was given: ``reason`` says
    where it applies.  An option that would be ignored is refused, never dropped silently."""
    for attr, flag in flags.items():
        if getattr(args, attr, None) is not None:
            raise InputError(f"{flag} {reason}", field=flag)


def add_task_option(p) -> None:
    """``--task ROBOT:LTL`` (repeatable)."""
    p.add_argument("--task", action="append", metavar="ROBOT:LTL", help=TASK_HELP)


def robot_tasks(args: argparse.Namespace, scenario) -> dict[str, str]:
    """The robots' own tasks: the scenario's, then ``--task ROBOT:LTL`` (which wins)."""
    tasks = dict(getattr(scenario, "tasks", {}) or {})
    for given in getattr(args, "task", None) or ():
        name, sep, text = given.partition(":")
        if not sep or not name.strip() or not text.strip():
            raise InputError(
                f"expected ROBOT:LTL, e.g. g1:'F (Pick & F Drop)', not {given!r}", field="task"
            )
        tasks[name.strip()] = text
    return tasks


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
    from petriplan.cli.choices import DECOMPOSITION_METHODS as METHODS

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
    from petriplan.cli.choices import DEFAULT_MAX_CELLS

    p.add_argument(
        "--max-cells",
        type=positive_int,
        metavar="N",
        help=f"refuse decompositions of more than N cells (default {DEFAULT_MAX_CELLS:,})",
    )


def check_output_path(
    path: str | None, option: str, suffixes: tuple[str, ...] | None = None
) -> None:
    """Fail early (before any work) on an output path that cannot be written.

    The folder is really tried: a temporary file is created there and removed again, since a
    permission check (``os.access``) says yes to root even on ``/proc`` or ``/sys``.  ``None``
    and ``-`` (standard output, where the option accepts it) are not checked.  Raises
    :class:`InputError` (exit code 2) saying ``cannot write PATH: reason``.
    """
    if path is None or path == "-":
        return
    p = Path(path).expanduser()
    if suffixes is not None and p.suffix.lower() not in suffixes:
        raise InputError(
            f"unsupported file type '{p.suffix or '(none)'}' for {path} "
            f"(use one of {', '.join(suffixes)})",
            field=option,
        )
    folder = p.parent if str(p.parent) else Path(".")
    if not folder.exists():
        raise InputError(f"cannot write {path}: the folder {folder} does not exist", field=option)
    if not folder.is_dir():
        raise InputError(f"cannot write {path}: {folder} is not a folder", field=option)
    if p.is_dir():
        raise InputError(f"cannot write {path}: it is a folder", field=option)
    if p.exists() and not p.is_file():  # /dev/null: an atomic rename would replace the device
        raise InputError(f"cannot write {path}: it is not a regular file", field=option)
    try:
        fd, probe = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".probe", dir=folder)
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise InputError(
            f"cannot write {path}: the folder {folder} does not accept new files ({reason})",
            field=option,
        ) from None
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(probe)


class _Progress:
    """``progress(done, total)``: one line on stderr every ``every_s`` seconds of wall clock,
    the first once the work has run ``after_s`` (short runs print nothing)."""

    def __init__(self, label: str, unit: str, after_s: float, every_s: float, enabled: bool):
        self.label = label
        self.unit = unit
        self.every_s = every_s
        self.enabled = enabled
        self.started = time.monotonic()
        self.next_at = self.started + after_s
        self.lines = 0

    def __call__(self, done: float, total: float) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if now < self.next_at:
            return
        self.next_at = now + self.every_s
        share = f" ({100 * done / total:.0f} %)" if total > 0 else ""
        print(
            f"petriplan: {self.label} {done:,.0f} of {total:,.0f} {self.unit}{share}, "
            f"{now - self.started:.0f} s elapsed",
            file=sys.stderr,
            flush=True,
        )
        self.lines += 1


class Printer:
    """Human-readable output: stdout, or stderr when stdout carries JSON.  :meth:`progress`
    reports long runs on stderr; ``quiet`` silences both."""

    def __init__(self, to_stderr: bool = False, quiet: bool = False):
        self.stream = sys.stderr if to_stderr else sys.stdout
        self.quiet = quiet

    def progress(
        self, label: str, unit: str = "s", *, after_s: float = 2.0, every_s: float = 2.0
    ) -> _Progress:
        """A ``progress(done, total)`` callback for a long run (``label``: "simulating"),
        silent for runs shorter than ``after_s`` and when quiet."""
        return _Progress(label, unit, after_s, every_s, enabled=not self.quiet)

    def __call__(self, *lines: str) -> None:
        if self.quiet:
            return
        for line in lines:
            print(flag_wording(line), file=self.stream)

    def warn(self, message: str) -> None:
        print(f"petriplan: warning: {flag_wording(message)}", file=sys.stderr)
