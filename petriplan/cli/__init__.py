"""The ``petriplan`` command line: a thin layer over the library.

Each sub-command lives in its own module of this package and exposes
``add_parser(subparsers)``, which registers an :mod:`argparse` parser whose ``func`` default is a
handler ``(args) -> int``.  Handlers print; the library never does.  This module is the only place
that maps exceptions to exit codes:

====  =========================================================================
code  meaning
====  =========================================================================
0     success (plan found / plan meets the mission / command done)
1     internal error (a bug: the message says so)
2     invalid input (file, field and what is wrong are named)
3     mission infeasible (``verify``: the plan does not meet the mission)
4     solver limit reached without a plan
5     the environment failed (a port in use, a link that nobody answers)
130   interrupted (Ctrl-C, SIGINT)
143   terminated (SIGTERM)
====  =========================================================================
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import signal
import sys
from collections.abc import Iterator, Sequence
from typing import NoReturn

from petriplan.cli.flags import error_text, flag_wording
from petriplan.errors import EnvironmentFault, InputError, OptionalDependencyError, PetriplanError

EXIT_OK = 0
EXIT_INTERNAL = 1
EXIT_INPUT = 2
EXIT_INFEASIBLE = 3
EXIT_LIMIT = 4
EXIT_ENVIRONMENT = 5
EXIT_INTERRUPTED = 130
EXIT_TERMINATED = 143


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised in the main thread like Ctrl-C so that every interruptible wait (a HiGHS
    solve, a simulation, a server loop) stops the same way and nothing is left half-written."""


@contextlib.contextmanager
def _sigterm_as_interrupt() -> Iterator[None]:
    """Turn SIGTERM into :class:`Terminated` for the duration (main thread only)."""

    def handler(signum, frame):  # noqa: ARG001 - the signal module's signature
        raise Terminated()

    try:
        previous = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread (an embedding application): leave signals alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


#: Sub-command modules, in the order ``--help`` lists them.  A module that fails to import is
#: a bug, so it is not hidden.
COMMAND_MODULES = (
    "petriplan.cli.plan",
    "petriplan.cli.verify",
    "petriplan.cli.check",
    "petriplan.cli.fly",
    "petriplan.cli.drone",
    "petriplan.cli.crazyflie",
    "petriplan.cli.mission",
    "petriplan.cli.route",
    "petriplan.cli.animate",
    "petriplan.cli.movingai",
    "petriplan.cli.sweep",
    "petriplan.cli.rmtool",
    "petriplan.studio.command",  # the studio sits above the command line (it calls its parser)
)


class _Parser(argparse.ArgumentParser):
    """argparse exits with 2 on bad arguments already; keep its message short and clear."""

    def error(self, message: str) -> NoReturn:  # pragma: no cover - exercised through main()
        self.print_usage(sys.stderr)
        self.exit(EXIT_INPUT, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    from petriplan import __version__

    parser = _Parser(
        prog="petriplan",
        description="Plan missions for robot teams on Petri-net models.",
    )
    parser.add_argument("--version", action="version", version=f"petriplan {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name in COMMAND_MODULES:
        importlib.import_module(name).add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args_given = sys.argv[1:] if argv is None else list(argv)
    if args_given == ["--version"]:  # without building every subcommand's parser
        from petriplan import __version__

        print(f"petriplan {__version__}")
        return EXIT_OK
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version, or a bad option (argparse printed why)
        return exc.code if isinstance(exc.code, int) else EXIT_INPUT
    try:
        with _sigterm_as_interrupt():
            return int(args.func(args))
    except InputError as exc:
        print(f"petriplan: error: {error_text(exc)}", file=sys.stderr)
        return EXIT_INPUT
    except OptionalDependencyError as exc:
        print(f"petriplan: error: {flag_wording(str(exc))}", file=sys.stderr)
        return EXIT_INPUT
    except EnvironmentFault as exc:
        print(f"petriplan: error: {flag_wording(str(exc))}", file=sys.stderr)
        return EXIT_ENVIRONMENT
    except Terminated:
        print("petriplan: terminated", file=sys.stderr)
        return EXIT_TERMINATED
    except KeyboardInterrupt:
        print("petriplan: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        return EXIT_OK
    except PetriplanError as exc:
        print(f"petriplan: internal error: {exc}", file=sys.stderr)
        return EXIT_INTERNAL
    except Exception as exc:  # a bug: say so, with a traceback on request only
        import os
        import traceback

        print(
            f"petriplan: internal error ({type(exc).__name__}): {exc}\n"
            "This is a bug in petriplan; set PETRIPLAN_DEBUG=1 to see the traceback.",
            file=sys.stderr,
        )
        if os.environ.get("PETRIPLAN_DEBUG"):
            traceback.print_exc()
        return EXIT_INTERNAL


def run() -> None:
    """Entry point of ``python -m petriplan``."""
    sys.exit(main())
