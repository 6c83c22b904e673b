"""The studio's HTTP API (docs/studio.md) on Starlette.

Every answer under ``/api/`` is JSON; every error is ``{"error", "field", "line", "column"}``
with a 4xx status and the command line's message, never a traceback.  Requests are bounded
(:data:`MAX_BODY_BYTES`), a ``Host`` that is not this machine's loopback name is refused
(a page elsewhere cannot reach the studio through DNS rebinding), and files are read and written
only in the studio's folder, by bare name (:class:`~petriplan.studio.folder.Folder`).
"""

from __future__ import annotations

import contextlib
import json
import math
from collections.abc import AsyncIterator, Awaitable, Callable
from pathlib import Path
from typing import Any

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import BaseRoute, Mount, Route
from starlette.staticfiles import StaticFiles
from starlette.types import ASGIApp, Receive, Scope, Send

from petriplan.errors import InputError
from petriplan.studio import documents, worker
from petriplan.studio.folder import Folder, NameRefused
from petriplan.studio.jobs import Job, Jobs

__all__ = ["MAX_BODY_BYTES", "Studio", "create_app"]

#: the largest request body accepted (a scenario document with its file text)
MAX_BODY_BYTES = 8 * 1024 * 1024
#: the built browser code
STATIC = Path(__file__).resolve().parent / "static"
#: what a job's downloads are called, and their media types
DOWNLOADS = {
    "plan.json": "application/json",
    "flight.json": "application/json",
    "scenario.yaml": "application/yaml",
    "figure.png": "image/png",
    "figure.svg": "image/svg+xml",
    "animation.gif": "image/gif",
    "animation.mp4": "video/mp4",
}
#: seconds a download waits for its file to be made
DOWNLOAD_WAIT_S = 180.0
#: the names a request's Host may give (any port)
LOOPBACK_HOSTS = ("127.0.0.1", "localhost", "[::1]")


class ApiError(Exception):
    """A request the API refuses: ``status`` and the error's fields."""

    def __init__(self, status: int, message: str, field: str | None = None) -> None:
        super().__init__(message)
        self.status = status
        self.info = {"error": message, "field": field, "line": None, "column": None}


def _error(status: int, info: dict[str, Any]) -> JSONResponse:
    return JSONResponse(info, status_code=status)


class _LoopbackOnly:
    """Refuse requests whose Host is not a loopback name (403)."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http":
            host = dict(scope["headers"]).get(b"host", b"").decode("latin-1")
            name = host.rsplit(":", 1)[0] if not host.endswith("]") else host
            if name not in LOOPBACK_HOSTS:
                response = _error(
                    403,
                    {
                        "error": f"the studio answers only on this machine (Host {host!r})",
                        "field": None,
                        "line": None,
                        "column": None,
                    },
                )
                await response(scope, receive, send)
                return
        await self.app(scope, receive, send)


async def _body(request: Request) -> dict[str, Any]:
    """The request's JSON object, within :data:`MAX_BODY_BYTES`."""
    length = request.headers.get("content-length")
    if length is not None and length.isdigit() and int(length) > MAX_BODY_BYTES:
        raise ApiError(
            413, f"the request has {int(length):,} bytes; the limit is {MAX_BODY_BYTES:,}"
        )
    chunks: list[bytes] = []
    size = 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > MAX_BODY_BYTES:
            raise ApiError(413, f"the request has more than {MAX_BODY_BYTES:,} bytes")
        chunks.append(chunk)
    raw = b"".join(chunks)
    try:
        data = json.loads(raw.decode("utf-8"), parse_constant=_no_constant)
    except UnicodeDecodeError:
        raise ApiError(400, "malformed JSON: the body is not UTF-8 text") from None
    except json.JSONDecodeError as exc:
        raise ApiError(
            400, f"malformed JSON: {exc.msg} (line {exc.lineno}, column {exc.colno})"
        ) from None
    except RecursionError:
        raise ApiError(400, "malformed JSON: nested too deeply") from None
    if not isinstance(data, dict):
        raise ApiError(400, f"expected a JSON object, found {type(data).__name__}")
    return data


def _no_constant(name: str) -> Any:
    raise json.JSONDecodeError(f"{name} is not JSON", name, 0)


def _text(data: dict[str, Any], key: str, *, default: str | None = None) -> str:
    value = data.get(key, default)
    if not isinstance(value, str):
        raise ApiError(400, f"'{key}' must be a text", key)
    return value


def _scalars(data: dict[str, Any], key: str) -> dict[str, Any]:
    value = data.get(key) or {}
    if not isinstance(value, dict):
        raise ApiError(400, f"'{key}' must be an object", key)
    for k, v in value.items():
        ok = (
            v is None
            or isinstance(v, (str, bool, int))
            or (isinstance(v, float) and math.isfinite(v))
        )
        if not ok:
            raise ApiError(400, f"'{key}.{k}' must be a number, a text or null", f"{key}.{k}")
    return value


def _names(data: dict[str, Any], key: str) -> list[str]:
    value = data.get(key) or []
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ApiError(400, f"'{key}' must be a list of names", key)
    return value


class Studio:
    """The state behind the API: the folder, the jobs, the scenario given at start."""

    def __init__(self, folder: Folder, scenario: str | None = None, spares: int = 2) -> None:
        self.folder = folder
        self.opened = scenario
        self.jobs = Jobs(spares=spares)

    # -- session ---------------------------------------------------------------------------
    async def info(self, request: Request) -> Response:
        from petriplan import __version__
        from petriplan.cli.choices import COLLISIONS, DECOMPOSITION_METHODS, OBJECTIVES, PLANNERS

        try:
            import spot  # noqa: F401

            ltl = True
        except ImportError:
            ltl = False
        return JSONResponse(
            {
                "version": __version__,
                "folder": str(self.folder.root),
                "scenario": self.opened,
                "defaults": {
                    "kind": "boolean",
                    "decomposition": "triangular",
                    "smooth": "midpoint",
                    "collisions": "soft",
                    "planner": "petri",
                    "speed": 1.0,
                },
                "choices": {
                    "kind": list(documents.MISSION_KINDS),
                    "decomposition": list(DECOMPOSITION_METHODS),
                    "smooth": list(OBJECTIVES),
                    "collisions": list(COLLISIONS),
                    "planner": list(PLANNERS),
                },
                "ltl": ltl,
                "max_request_bytes": MAX_BODY_BYTES,
            }
        )

    async def files(self, request: Request) -> Response:
        listing = await run_in_threadpool(self.folder.listing)
        return JSONResponse({"folder": str(self.folder.root), "files": listing})

    # -- scenarios ---------------------------------------------------------------------------
    async def scenario(self, request: Request) -> Response:
        name = request.query_params.get("name", "")
        try:
            answer = await run_in_threadpool(documents.read_scenario, self.folder, name)
        except FileNotFoundError:
            raise ApiError(404, f"{name}: no such file in the studio's folder", "name") from None
        return JSONResponse(answer)

    async def parse(self, request: Request) -> Response:
        data = await _body(request)
        name, text = _text(data, "name"), _text(data, "text")
        self.folder.path_of(name)  # a plain scenario file name, as for a file of the folder
        return JSONResponse(await run_in_threadpool(documents.parse_scenario, text, name))

    async def check(self, request: Request) -> Response:
        data = await _body(request)
        name = _text(data, "name", default="scenario.yaml")
        answer = await run_in_threadpool(documents.check_document, data.get("document"), name)
        return JSONResponse(answer)

    async def save(self, request: Request) -> Response:
        data = await _body(request)
        name = _text(data, "name")
        self.folder.path_of(name)
        checked = await run_in_threadpool(documents.check_document, data.get("document"), name)
        if not checked["ok"]:
            return _error(422, {k: checked[k] for k in ("error", "field", "line", "column")})
        document = data["document"]
        if name.lower().endswith(".json"):
            text = json.dumps(document, indent=2) + "\n"
        else:
            text = documents.scenario_yaml(document)
        await run_in_threadpool(self.folder.write, name, text)
        return JSONResponse({"saved": name})

    async def yaml(self, request: Request) -> Response:
        data = await _body(request)
        document = data.get("document")
        if not isinstance(document, dict):
            raise ApiError(400, "'document' must be an object", "document")
        name = Path(_text(data, "name", default="scenario.yaml")).stem or "scenario"
        return Response(
            documents.scenario_yaml(document),
            media_type="application/yaml",
            headers={"Content-Disposition": f'attachment; filename="{_safe(name)}.yaml"'},
        )

    async def movingai(self, request: Request) -> Response:
        data = await _body(request)
        agents = data.get("agents", 4)
        if not isinstance(agents, int) or isinstance(agents, bool):
            raise ApiError(400, "'agents' must be a whole number", "agents")
        scen = data.get("scen")
        if scen is not None and not isinstance(scen, str):
            raise ApiError(400, "'scen' must be a text or null", "scen")
        name = _safe(_text(data, "name", default="map")) or "map"
        answer = await run_in_threadpool(
            documents.import_movingai, _text(data, "map"), scen, agents, name
        )
        return JSONResponse(answer)

    async def mission(self, request: Request) -> Response:
        data = await _body(request)
        answer = await run_in_threadpool(
            documents.check_mission,
            _text(data, "kind", default="boolean"),
            _text(data, "text"),
            _names(data, "regions"),
            _names(data, "robots"),
            _names(data, "types"),
        )
        return JSONResponse(answer)

    # -- jobs ----------------------------------------------------------------------------------
    async def _submit(self, request: Request, kind: str) -> Response:
        data = await _body(request)
        name = _text(data, "name", default="scenario.yaml")
        self.folder.path_of(name)
        if not isinstance(data.get("document"), dict):
            raise ApiError(400, "'document' must be an object", "document")
        spec = {
            "name": name,
            "document": data["document"],
            "mission": _scalars(data, "mission"),
            "options": _scalars(data, "options"),
        }
        allowed = worker.PLAN_FLAGS if kind == "plan" else worker.FLY_FLAGS
        for key in spec["options"]:
            if key not in allowed:
                raise ApiError(
                    422, f"unknown option '{key}' (choose {', '.join(allowed)})", f"options.{key}"
                )
        job = self.jobs.submit(kind, spec)
        return JSONResponse({"job": job.id}, status_code=202)

    async def plan(self, request: Request) -> Response:
        return await self._submit(request, "plan")

    async def fly(self, request: Request) -> Response:
        return await self._submit(request, "fly")

    def _job(self, request: Request) -> Job:
        job = self.jobs.get(request.path_params["job"])
        if job is None or job.kind == "render":
            raise ApiError(404, "no such job (it may have been forgotten: plan again)", "job")
        return job

    async def job(self, request: Request) -> Response:
        return JSONResponse(self.jobs.view(self._job(request)))

    async def cancel(self, request: Request) -> Response:
        return JSONResponse({"state": self.jobs.cancel(self._job(request))})

    async def download(self, request: Request) -> Response:
        job = self._job(request)
        name = request.path_params["file"]
        if name not in DOWNLOADS:
            raise ApiError(404, f"no download '{name}' (choose {', '.join(DOWNLOADS)})", "file")
        data = await run_in_threadpool(self._file, job, name)
        stem = _safe(Path(str(job.spec.get("name"))).stem) or "scenario"
        return Response(
            data,
            media_type=DOWNLOADS[name],
            headers={"Content-Disposition": f'attachment; filename="{stem}-{name}"'},
        )

    def _file(self, job: Job, name: str) -> bytes:
        if name == "scenario.yaml":
            return documents.scenario_yaml(job.spec["document"]).encode("utf-8")
        if job.state in ("queued", "running"):
            raise ApiError(409, "the job is not done yet", "job")
        if job.state != "done" or not (job.result or {}).get("has_plan", False):
            raise ApiError(409, f"the job has no plan ({job.state}): nothing to download", "job")
        if name.startswith("animation."):
            return self._animation(job, name)
        data = self.jobs.wait_file(job, name, DOWNLOAD_WAIT_S)
        if data is None:
            raise ApiError(404, f"this job has no {name}", "file")
        return data

    def _animation(self, job: Job, name: str) -> bytes:
        if name in job.files:
            return job.files[name]
        if job.kind != "plan" or job.result.get("dim") != 2:
            raise ApiError(409, "animations are drawn for 2D plans", "file")
        render = self.jobs.submit(
            "render",
            {
                "name": job.spec["name"],
                "document": job.spec["document"],
                "plan": job.result["plan"],
                "format": name.rsplit(".", 1)[1],
            },
        )
        data = self.jobs.wait_file(render, name, DOWNLOAD_WAIT_S)
        if data is None:
            error = render.error or {"error": f"{name} was not made in time"}
            raise ApiError(422, str(error.get("error")), "file")
        with self.jobs.lock:  # the job's files are the listener threads' too
            job.files[name] = data
        return data

    # -- pages -----------------------------------------------------------------------------------
    async def index(self, request: Request) -> Response:
        page = STATIC / "index.html"
        if not page.is_file():
            return _error(
                500,
                {
                    "error": "the studio's page is not built (web/: npm ci && npm run build)",
                    "field": None,
                    "line": None,
                    "column": None,
                },
            )
        return FileResponse(page, headers={"Cache-Control": "no-store"})


def _safe(name: str) -> str:
    return "".join(c for c in name if c.isalnum() or c in "-_.")[:80]


def _handlers() -> dict[Any, Callable[[Request, Exception], Awaitable[Response]]]:
    async def api_error(request: Request, exc: Exception) -> Response:
        assert isinstance(exc, ApiError)
        return _error(exc.status, exc.info)

    async def input_error(request: Request, exc: Exception) -> Response:
        return _error(400 if isinstance(exc, NameRefused) else 422, documents.error_info(exc))

    async def http_error(request: Request, exc: Exception) -> Response:
        assert isinstance(exc, HTTPException)
        info = {"error": exc.detail, "field": None, "line": None, "column": None}
        return _error(exc.status_code, info)

    async def internal(request: Request, exc: Exception) -> Response:
        info = {
            "error": f"internal error ({type(exc).__name__}): {exc}. This is a bug in petriplan.",
            "field": None,
            "line": None,
            "column": None,
        }
        return _error(500, info)

    return {
        ApiError: api_error,
        InputError: input_error,
        HTTPException: http_error,
        Exception: internal,
    }


def create_app(studio: Studio) -> Starlette:
    """The studio's ASGI application over ``studio``'s state."""
    s = studio
    routes: list[BaseRoute] = [
        Route("/", s.index),
        Route("/api/info", s.info),
        Route("/api/files", s.files),
        Route("/api/scenario", s.scenario),
        Route("/api/scenario/parse", s.parse, methods=["POST"]),
        Route("/api/scenario/check", s.check, methods=["POST"]),
        Route("/api/scenario/save", s.save, methods=["POST"]),
        Route("/api/scenario/yaml", s.yaml, methods=["POST"]),
        Route("/api/import/movingai", s.movingai, methods=["POST"]),
        Route("/api/mission/check", s.mission, methods=["POST"]),
        Route("/api/plan", s.plan, methods=["POST"]),
        Route("/api/fly", s.fly, methods=["POST"]),
        Route("/api/jobs/{job}", s.job),
        Route("/api/jobs/{job}/cancel", s.cancel, methods=["POST"]),
        Route("/api/jobs/{job}/{file}", s.download),
    ]
    if STATIC.is_dir():
        routes.append(Mount("/static", app=StaticFiles(directory=STATIC), name="static"))

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        yield
        s.jobs.close()

    app = Starlette(routes=routes, exception_handlers=_handlers(), lifespan=lifespan)
    app.add_middleware(_LoopbackOnly)
    return app
