"""cflib links with bounded waits: connect a swarm in parallel, close it, keep cflib quiet.

cflib's ``SyncCrazyflie.open_link`` waits forever for a silent peer, so :func:`sync_crazyflie`
returns a ``SyncCrazyflie`` subclass whose ``open_link``, ``wait_for_params`` and
``close_link`` give up after a timeout with :class:`~petriplan.crtp.errors.LinkTimeoutError`;
:func:`connect_all` opens many such links at once with cflib's ``Swarm``, :func:`close_all`
closes them at once.  cflib is imported lazily, inside the functions (split from
``client.py``; the flights are in :mod:`petriplan.crtp.flight` and
:mod:`petriplan.crtp.trajectories`).
"""

from __future__ import annotations

import contextlib
import logging
import threading
import time
from collections.abc import Iterator
from typing import Any

from petriplan.crtp.errors import FlightError, LinkTimeoutError
from petriplan.errors import OptionalDependencyError

__all__ = [
    "BoundedLink",
    "import_cflib",
    "link_failure_reason",
    "cflib_output_captured",
    "bounded_class",
    "sync_crazyflie",
    "connect_all",
    "close_all",
    "check_unlocked",
    "INTERRUPT_CLOSE_S",
    "CLOSE_S",
]


def import_cflib() -> tuple[Any, Any, Any, Any, Any]:
    """cflib's ``crtp`` module and its ``Crazyflie``, ``LogConfig``, ``Swarm`` and
    ``SyncCrazyflie`` classes; :class:`OptionalDependencyError` without cflib."""
    try:
        import cflib.crtp
        from cflib.crazyflie import Crazyflie
        from cflib.crazyflie.log import LogConfig
        from cflib.crazyflie.swarm import Swarm
        from cflib.crazyflie.syncCrazyflie import SyncCrazyflie
    except ImportError as exc:
        raise OptionalDependencyError(
            "cflib", "flying Crazyflies through CRTP", extra="crazyflie"
        ) from exc
    return cflib.crtp, Crazyflie, LogConfig, Swarm, SyncCrazyflie


def link_failure_reason(message: str) -> str:
    """The one line that says why in a cflib link-error message (cflib appends the receive
    thread's whole traceback): ``"[Errno 111] Connection refused"``."""
    lines = [ln.strip() for ln in str(message).splitlines() if ln.strip()]
    for ln in lines:
        if ln.startswith("Exception:"):
            return ln[len("Exception:") :].strip() or lines[0]
    return lines[0] if lines else "unknown error"


@contextlib.contextmanager
def cflib_output_captured() -> Iterator[list[str]]:
    """Keep cflib's own output off the terminal for the duration, and yield the list that
    collects it instead (one string per message).

    cflib reports a refused or lost link as a ``logging`` warning carrying the receive
    thread's traceback, which Python's last-resort handler prints to stderr; petriplan turns
    the same event into one :class:`~petriplan.crtp.errors.FlightError`.  Inside this block
    the ``cflib`` logger does not propagate (its records are collected), and exceptions that
    escape a thread (``threading.excepthook``) are collected rather than printed.  Both are
    restored on exit.  Meant for a command-line run, which owns the process.
    """
    captured: list[str] = []

    class _Collect(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            with contextlib.suppress(Exception):
                captured.append(f"{record.name}: {record.levelname}: {record.getMessage()}")

    def _thread_hook(hook_args) -> None:
        name = getattr(hook_args.thread, "name", "?")
        captured.append(f"thread {name}: {hook_args.exc_type.__name__}: {hook_args.exc_value}")

    cflib_logger = logging.getLogger("cflib")
    handler = _Collect()
    old_propagate = cflib_logger.propagate
    old_hook = threading.excepthook
    cflib_logger.addHandler(handler)
    cflib_logger.propagate = False
    threading.excepthook = _thread_hook
    try:
        yield captured
    finally:
        threading.excepthook = old_hook
        cflib_logger.propagate = old_propagate
        cflib_logger.removeHandler(handler)


class BoundedLink:
    """The bounded waits of a ``SyncCrazyflie`` (own events and callbacks on ``cf``), mixed
    in before cflib's class by :func:`bounded_class`; it relies on the base class only for
    ``cf``, so ``SyncLogger``, ``MotionCommander`` and ``Swarm`` accept the result."""

    cf: Any  # cflib's Crazyflie, set by SyncCrazyflie.__init__

    def _bound(
        self,
        link_uri: str,
        cf: Any,
        connect_timeout_s: float,
        params_timeout_s: float,
        close_timeout_s: float,
    ) -> None:
        self._uri = link_uri
        self._connect_timeout_s = connect_timeout_s
        self._params_timeout_s = params_timeout_s
        self._close_timeout_s = close_timeout_s
        self._connected_ev = threading.Event()
        self._failed_ev = threading.Event()
        self._params_ev = threading.Event()
        self._closed_ev = threading.Event()
        self._open = False
        self._failure = ""
        self._cancelled = False
        self.lost = threading.Event()
        cf.connected.add_callback(self._on_connected)
        cf.connection_failed.add_callback(self._on_failed)
        cf.fully_connected.add_callback(self._on_params)
        cf.disconnected.add_callback(self._on_disconnected)
        cf.connection_lost.add_callback(self._on_lost)

    def _on_connected(self, uri: str) -> None:
        self._open = True
        self._connected_ev.set()

    def _on_failed(self, uri: str, msg: str) -> None:
        self._failure = link_failure_reason(msg)
        self._failed_ev.set()
        self._connected_ev.set()

    def _on_params(self, uri: str) -> None:
        self._params_ev.set()

    def _on_disconnected(self, uri: str) -> None:
        self._open = False
        self._closed_ev.set()

    def _on_lost(self, uri: str, msg: str) -> None:
        self._failure = link_failure_reason(msg)
        self.lost.set()

    def cancel(self) -> None:
        """Wake a waiting :meth:`open_link` or :meth:`wait_for_params` in another thread
        (Ctrl-C in the main thread): it closes the link and raises at once."""
        self._cancelled = True
        self._connected_ev.set()
        self._params_ev.set()

    def open_link(self) -> None:
        """Connect; :class:`LinkTimeoutError` or :class:`FlightError` instead of hanging."""
        if self._open:
            raise FlightError(f"{self._uri}: link already open")
        for ev in (
            self._connected_ev,
            self._failed_ev,
            self._params_ev,
            self._closed_ev,
            self.lost,
        ):
            ev.clear()
        self._cancelled = False
        self.cf.open_link(self._uri)
        if not self._connected_ev.wait(self._connect_timeout_s):
            self.cf.close_link()
            raise LinkTimeoutError(
                f"{self._uri}: no connection within "
                f"{self._connect_timeout_s:g} s (is a drone served "
                "there?)"
            )
        if self._cancelled:  # close in the background: cflib's close waits up to 1 s
            self._open = False
            threading.Thread(
                target=self.cf.close_link, daemon=True, name="petriplan-cancel-link"
            ).start()
            raise FlightError(f"{self._uri}: connection cancelled")
        if self._failed_ev.is_set() and not self._open:
            self.cf.close_link()
            raise FlightError(
                f"{self._uri}: connection failed: {self._failure} (is a drone served there?)"
            )

    def wait_for_params(self, timeout_s: float | None = None) -> None:
        """Wait for the parameter values (at most ``timeout_s``, default the bound's)."""
        t = self._params_timeout_s if timeout_s is None else timeout_s
        if not self._params_ev.wait(t):
            raise LinkTimeoutError(f"{self._uri}: parameter values not received within {t:g} s")
        if self._cancelled:
            raise FlightError(f"{self._uri}: cancelled")

    def is_link_open(self) -> bool:
        return self._open

    def is_params_updated(self) -> bool:
        return self._params_ev.is_set()

    def close_link(self) -> None:
        if self._open:
            self._closed_ev.clear()
            self.cf.close_link()
            self._closed_ev.wait(self._close_timeout_s)
        self._open = False


def bounded_class(sync_crazyflie: Any) -> Any:
    """cflib's ``SyncCrazyflie`` class with the waits of :class:`BoundedLink`."""

    class BoundedSyncCrazyflie(BoundedLink, sync_crazyflie):
        def __init__(
            self,
            link_uri: str,
            cf: Any,
            *,
            connect_timeout_s: float,
            params_timeout_s: float,
            close_timeout_s: float = 5.0,
        ) -> None:
            sync_crazyflie.__init__(self, link_uri, cf=cf)
            self._bound(link_uri, cf, connect_timeout_s, params_timeout_s, close_timeout_s)

    return BoundedSyncCrazyflie


def sync_crazyflie(
    uri: str,
    *,
    cache_dir: str | None = None,
    connect_timeout_s: float = 10.0,
    params_timeout_s: float = 10.0,
) -> Any:
    """A cflib ``SyncCrazyflie`` for ``uri`` whose waits are bounded.

    Use it as a context manager; ``open_link`` raises instead of hanging.

    Parameters
    ----------
    uri : str
        The link URI.
    cache_dir : str, optional
        Where to cache the TOCs (cflib's ``rw_cache``).
    connect_timeout_s, params_timeout_s : float
        Longest waits for the connection and for the parameter values.

    Returns
    -------
    SyncCrazyflie
        A subclass of cflib's, with the waits of :class:`BoundedLink`.

    Raises
    ------
    OptionalDependencyError
        Without cflib.
    """
    crtp, Crazyflie, _, _, SyncCrazyflie = import_cflib()
    crtp.init_drivers()
    cls = bounded_class(SyncCrazyflie)
    return cls(
        uri,
        Crazyflie(rw_cache=cache_dir),
        connect_timeout_s=connect_timeout_s,
        params_timeout_s=params_timeout_s,
    )


#: How long an interrupted run waits for the links to close (cflib's UDP receive threads stop
#: within their 1 s socket timeout; they are daemon threads, so the process need not wait).
INTERRUPT_CLOSE_S = 0.3
CLOSE_S = 6.0  # otherwise: each link's own close timeout (5 s), all links at once


def close_all(scfs, timeout_s: float) -> None:
    """Close every link at once and wait at most ``timeout_s`` in all.  cflib's
    ``Swarm.close_links`` closes one link after the other, each waiting up to a second for
    its receive thread."""

    def close(scf) -> None:
        with contextlib.suppress(Exception):  # a link that is already gone
            scf.close_link()

    threads = [
        threading.Thread(target=close, args=(scf,), daemon=True, name=f"petriplan-close-{i}")
        for i, scf in enumerate(scfs)
    ]
    for t in threads:
        t.start()
    end = time.monotonic() + timeout_s
    for t in threads:
        t.join(max(0.0, end - time.monotonic()))


def connect_all(
    uris: list[str],
    *,
    cache_dir: str | None = None,
    connect_timeout_s: float = 10.0,
    params_timeout_s: float = 10.0,
) -> list[BoundedLink]:
    """Open every link in parallel (cflib ``Swarm`` with a bounded factory).

    Parameters
    ----------
    uris : list of str
        The links, distinct.
    cache_dir : str, optional
        cflib's TOC cache.
    connect_timeout_s, params_timeout_s : float
        The bounds of every link (:class:`BoundedLink`).

    Returns
    -------
    list of BoundedLink
        The open links, in ``uris`` order.

    Raises
    ------
    LinkTimeoutError, FlightError
        When a link does not open (every link is closed first on Ctrl-C).
    """
    crtp, Crazyflie, _, Swarm, SyncCrazyflie = import_cflib()
    crtp.init_drivers()
    bounded = bounded_class(SyncCrazyflie)
    made: dict[str, BoundedLink] = {}

    class _Factory:
        def construct(self, uri: str) -> BoundedLink:
            made[uri] = scf = bounded(
                uri,
                Crazyflie(rw_cache=cache_dir),
                connect_timeout_s=connect_timeout_s,
                params_timeout_s=params_timeout_s,
            )
            return scf

    swarm = Swarm(uris, factory=_Factory())
    scfs = [made[u] for u in uris]
    try:
        swarm.open_links()
    except Exception as exc:  # Swarm wraps the first thread's error in a bare Exception
        cause = exc.__cause__ or exc
        if isinstance(cause, (LinkTimeoutError, FlightError)):
            raise cause from None
        raise FlightError(f"could not connect: {cause}") from exc
    except BaseException:  # Ctrl-C while connecting: wake the connecting threads, close
        for scf in scfs:
            scf.cancel()
        close_all(scfs, INTERRUPT_CLOSE_S)
        raise
    return scfs


def check_unlocked(uris: list[str], scfs: list[BoundedLink]) -> None:
    """:class:`FlightError` naming the first drone whose supervisor reports it locked."""
    for uri, scf in zip(uris, scfs, strict=True):
        supervisor = getattr(scf.cf, "supervisor", None)
        if supervisor is not None and supervisor.is_locked:
            raise FlightError(f"{uri} is locked by its supervisor (it needs a reboot)")
