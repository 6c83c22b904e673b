"""``petriplan studio``: serve the studio on this machine's loopback and open the browser."""

from __future__ import annotations

import argparse
import contextlib
import socket
import sys
import threading
from pathlib import Path
from typing import Any

from petriplan.errors import EnvironmentFault, InputError, OptionalDependencyError

__all__ = ["add_parser", "run"]

#: the studio listens here and nowhere else
HOST = "127.0.0.1"
DEFAULT_PORT = 8765


def _port(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a port number, found {text!r}") from None
    if not 0 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"a port is 0 to 65535, found {value}")
    return value


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "studio",
        help="draw, plan and watch missions in the browser (needs petriplan[studio])",
        description="Serve the studio (a local web app: draw the workspace, obstacles, regions "
        "and robots, type a mission, plan it, watch the team, fly 3D missions) on "
        f"{HOST} only, and open it in the browser.  Scenario files are read from and saved "
        "to one folder: SCENARIO's, else --folder, else the current one.  Ctrl-C stops it.  "
        "Exit codes: 0 stopped, 2 invalid input, 5 the port is taken.",
    )
    p.add_argument("scenario", nargs="?", help="a scenario file to open (.yaml, .yml, .json)")
    p.add_argument(
        "--port",
        type=_port,
        default=DEFAULT_PORT,
        help=f"port on {HOST} (default {DEFAULT_PORT}; 0: any free port)",
    )
    p.add_argument("--folder", metavar="DIR", help="the folder of scenario files")
    p.add_argument("--no-browser", action="store_true", help="do not open a browser")
    p.set_defaults(func=run)


def _listen(port: int) -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((HOST, port))
    except OSError as exc:
        sock.close()
        raise EnvironmentFault(
            f"cannot listen on {HOST}:{port}: {exc.strerror} (another studio? try --port 0)"
        ) from None
    sock.listen(128)
    return sock


def _where(args: argparse.Namespace) -> tuple[Any, str | None]:
    """The folder and the scenario file to open in it."""
    from petriplan.studio.folder import Folder

    scenario = None
    if args.scenario is not None:
        path = Path(args.scenario)
        if not path.is_file():
            raise InputError(f"{args.scenario}: no such file", field="scenario")
        if args.folder is not None and path.resolve().parent != Path(args.folder).resolve():
            raise InputError(f"{args.scenario} is not in --folder {args.folder}", field="scenario")
        folder = Folder.at(path.resolve().parent)
        folder.path_of(path.name)
        scenario = path.name
    else:
        folder = Folder.at(args.folder or ".")
    return folder, scenario


def run(args: argparse.Namespace) -> int:
    try:
        import uvicorn

        from petriplan.studio.app import Studio, create_app
    except ImportError as exc:
        raise OptionalDependencyError(exc.name or "starlette", "the studio", "studio") from None
    folder, scenario = _where(args)
    sock = _listen(args.port)
    port = sock.getsockname()[1]
    url = f"http://{HOST}:{port}/" + (f"?scenario={scenario}" if scenario else "")
    studio = Studio(folder, scenario)
    config = uvicorn.Config(
        create_app(studio),
        log_level="warning",
        access_log=False,
        timeout_graceful_shutdown=2,
        lifespan="on",
    )
    server = uvicorn.Server(config)
    print(f"petriplan studio on {url} (this machine only: {HOST}); Ctrl-C stops it", flush=True)
    print(f"folder    {folder.root}", flush=True)
    if not args.no_browser:
        threading.Timer(0.5, _open, args=(url,)).start()
    try:
        server.run(sockets=[sock])
    except KeyboardInterrupt:  # uvicorn shut down cleanly, then passed Ctrl-C on
        pass
    finally:
        studio.jobs.close()
        with contextlib.suppress(OSError):
            sock.close()
    print("petriplan studio stopped", file=sys.stderr, flush=True)
    return 0


def _open(url: str) -> None:
    import webbrowser

    with contextlib.suppress(Exception):  # no browser here: the URL is printed already
        webbrowser.open(url)
