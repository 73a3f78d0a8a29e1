"""The explorer's web app (Starlette): the page, its assets and the JSON hooks.

Hooks (POST, a JSON body; docs/explorer.md has the details):

* ``/api/curve``    ``{"points", "degree", "parametrization", "knots", "weights"}`` →
  exactly what ``symnurbs interpolate --format json`` prints for that input;
* ``/api/explain``  the same fields and ``"id"`` → ``symnurbs explain ID --format json``;
* ``/api/compare``  ``{"points", "degree", "weights"}`` → ``symnurbs compare --format json``;
* ``/api/preview`` (the curve's certified decimals only, for drawing), ``/api/evaluate`` (``"u"``), ``/api/panel`` (``"span"``, ``"digits"``, ``"symbolic"``),
  ``/api/download`` (``"format"``), ``/api/parse`` (``{"text", "name"}``): the page's own.

Every answer carries the header ``X-Symnurbs-Request`` with the request's own value
of it (the page numbers its requests and drops stale answers).  Bad input is an HTTP
400 whose body is ``{"error": <the library's error class>, "message": …, "field": …}``;
a body over :data:`~symnurbs.web.requests.MAX_BODY_BYTES` is a 413; a computation
over the time budget a 503; a request replaced by a newer one from the same tab
(``X-Symnurbs-Tab``) a 409.  No traceback ever reaches a response.
"""

from __future__ import annotations

import asyncio
import json
from contextlib import asynccontextmanager
from pathlib import Path

from starlette.applications import Starlette
from starlette.middleware import Middleware
from starlette.middleware.trustedhost import TrustedHostMiddleware
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from ..errors import InputError, SymnurbsError
from ..io.export.formats import FORMATS
from . import requests as checks
from .sources import Source, data_sets
from .workers import JobError, Overtime, Superseded, WorkerPool

__all__ = ["create_app", "STATIC"]

STATIC = Path(__file__).parent / "static"
_HEADER = "x-symnurbs-request"
_SECURITY = {
    # Everything the page loads comes from this server: no CDN, no other origin.
    "Content-Security-Policy": "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; "
                               "font-src 'self'; connect-src 'self'; object-src 'none'; base-uri 'none'; "
                               "frame-ancestors 'none'",
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
}


class _TooLarge(Exception):
    pass


def _error(status: int, kind: str, message: str, field: str | None = None, request_id: str = "") -> JSONResponse:
    body = {"error": kind, "message": message}
    if field is not None:
        body["field"] = field
    return JSONResponse(body, status_code=status, headers={"X-Symnurbs-Request": request_id, **_SECURITY})


async def _body(request: Request) -> bytes:
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > checks.MAX_BODY_BYTES:
        raise _TooLarge()
    chunks, size = [], 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > checks.MAX_BODY_BYTES:
            raise _TooLarge()
        chunks.append(chunk)
    return b"".join(chunks)


def _request_id(request: Request) -> str:
    value = request.headers.get(_HEADER, "")
    return value if len(value) <= 100 and value.isprintable() else ""


def _panel_input(body: dict) -> dict:
    args = checks.curve_input(body, ("span", "digits", "symbolic"))
    span, digits, symbolic = body.get("span", 0), body.get("digits"), body.get("symbolic", False)
    args["span"] = _small_int(span, "span", 0, 10 ** 5)
    args["digits"] = None if digits is None else _small_int(digits, "digits", 0, 30)
    if not isinstance(symbolic, bool):
        raise InputError(f"symbolic must be true or false, got {symbolic!r}")
    args["symbolic"] = symbolic
    return args


def _small_int(value, what: str, lo: int, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, str) or not value.isdigit() or len(value) > 6:
        raise InputError(f"{what} must be an integer from {lo} to {hi}, got {value!r}")
    if not lo <= int(value) <= hi:
        raise InputError(f"{what} must be an integer from {lo} to {hi}, got {value}")
    return int(value)


def _evaluate_input(body: dict) -> dict:
    args = checks.curve_input(body, ("u",))
    args["u"] = checks.number_text(body.get("u"), "u")
    return args


def _download_input(body: dict) -> dict:
    args = checks.curve_input(body, ("format",))
    what = body.get("format")
    formats = ("json", "latex", *FORMATS)
    if what not in formats:
        raise InputError(f"format must be one of {', '.join(formats)}, got {what!r}")
    args["format"] = what
    return args


def _parse_input(body: dict) -> dict:
    text, name = body.get("text"), body.get("name", "the uploaded file")
    if not isinstance(text, str) or not isinstance(name, str):
        raise InputError("an upload is {\"text\": <the file's text>, \"name\": <its name>}")
    if len(text.encode("utf-8")) > checks.MAX_CSV_BYTES:
        raise InputError(f"the file {name!r} is larger than the limit of {checks.MAX_CSV_BYTES} bytes")
    return {"text": text, "name": name[:100]}


_ENDPOINTS = {
    "curve": checks.curve_input,
    "preview": checks.curve_input,
    "explain": checks.explain_input,
    "compare": checks.compare_input,
    "evaluate": _evaluate_input,
    "panel": _panel_input,
    "download": _download_input,
    "parse": _parse_input,
}


async def _compare(pool: WorkerPool, args: dict):
    """The nine methods measured in parts, one per worker at once, then joined: the
    bytes of the ``compare`` job (``tests/test_web_api.py`` holds them equal)."""
    numbers = list(range(1, 10))
    groups = [numbers[k::pool.size] for k in range(min(pool.size, len(numbers)))]
    if len(groups) < 2:
        return await pool.run("compare", args)
    answers = await asyncio.gather(*[pool.run("compare_part", {**args, "methods": g}) for g in groups],
                                   return_exceptions=True)
    for answer in answers:  # a bad degree fails every part alike: the first one's error is the answer
        if isinstance(answer, BaseException):
            raise answer
    parts = [part for _, data in answers for part in json.loads(data)]
    return await pool.run("compare_join", {**args, "parts": parts})


def _extension(args: dict) -> str:
    what = args["format"]
    return {"json": ".json", "latex": ".tex"}.get(what) or FORMATS[what].extension


def create_app(source: Source | None = None, *, workers: int = 2, budget: float = 30.0,
               allowed_hosts=("127.0.0.1", "localhost", "[::1]"), on_ready=None) -> Starlette:
    """The app; ``source`` is the starting data (default the thesis's), ``budget``
    the time budget of one computation in seconds.  ``allowed_hosts`` (None: any)
    are the Host headers it answers, so that another web site cannot reach it
    through DNS rebinding.  ``on_ready()`` is called once the workers are up."""
    pool = WorkerPool(workers, budget)
    start = source or Source.thesis()

    @asynccontextmanager
    async def lifespan(app):
        await pool.start()
        if on_ready is not None:
            on_ready()
        try:
            yield
        finally:
            await pool.stop()

    def api(name: str):
        async def endpoint(request: Request) -> Response:
            rid = _request_id(request)
            try:
                args = _ENDPOINTS[name](checks.read_body(await _body(request)))
            except _TooLarge:
                return _error(413, "RequestTooLarge", f"the request body is larger than the limit of "
                              f"{checks.MAX_BODY_BYTES} bytes", request_id=rid)
            except SymnurbsError as error:
                return _error(400, type(error).__name__, str(error), checks.field_of(type(error).__name__), rid)
            tab = request.headers.get("x-symnurbs-tab", "")
            # one tab's newer curve (its decimals or its exact forms) ends the older one's computation
            kind = "curve" if name == "preview" else name
            key = (tab[:100], kind) if tab and kind in ("curve", "panel", "evaluate") else None
            if key is not None and kind == "curve":
                # a new curve of this tab: its panel and the value under the cursor are
                # of the old one; their computations would only slow the new curve down
                pool.cancel((key[0], "panel"))
                pool.cancel((key[0], "evaluate"))
            try:
                if name == "compare":
                    content_type, data = await _compare(pool, args)
                else:
                    content_type, data = await pool.run(name, args, key=key)
            except JobError as error:
                return _error(400, error.kind, str(error), checks.field_of(error.kind), rid)
            except Overtime:
                return _error(503, "Overtime", f"the computation took longer than its budget of {pool.budget:g} s "
                              "and was stopped; try fewer points or rational methods", request_id=rid)
            except Superseded:
                return _error(409, "Superseded", "a newer request from the same tab replaced this one", request_id=rid)
            except RuntimeError as error:
                return _error(500, "InternalError", f"symnurbs failed on this input ({error}); please report it",
                              request_id=rid)
            headers = {"X-Symnurbs-Request": rid, **_SECURITY}
            if name == "download":
                headers["Content-Disposition"] = f'attachment; filename="curve{_extension(args)}"'
            return Response(data, media_type=content_type, headers=headers)
        return endpoint

    async def page(request: Request) -> Response:
        return FileResponse(STATIC / "index.html", headers=_SECURITY)

    async def start_data(request: Request) -> Response:
        return JSONResponse({"name": start.name, "points": start.points, "limits": _limits()}, headers=_SECURITY)

    async def sources(request: Request) -> Response:
        return JSONResponse({"sources": [{"name": s.name, "title": s.title, "points": s.points}
                                         for s in [Source.thesis(), *data_sets()]]}, headers=_SECURITY)

    async def not_found(request: Request, exc) -> Response:
        status = getattr(exc, "status_code", 404)
        return _error(status, "NotFound" if status == 404 else "HTTPError", f"no such page: {request.url.path}"
                      if status == 404 else str(getattr(exc, "detail", "")), request_id=_request_id(request))

    async def server_error(request: Request, exc) -> Response:
        return _error(500, "InternalError", "symnurbs failed on this request; please report it",
                      request_id=_request_id(request))

    routes = [
        Route("/", page),
        Route("/api/start", start_data),
        Route("/api/sources", sources),
        *[Route(f"/api/{name}", api(name), methods=["POST"]) for name in _ENDPOINTS],
        Mount("/static", StaticFiles(directory=STATIC), name="static"),
    ]
    middleware = [] if allowed_hosts is None else [Middleware(TrustedHostMiddleware, allowed_hosts=list(allowed_hosts))]
    return Starlette(routes=routes, middleware=middleware, lifespan=lifespan,
                     exception_handlers={404: not_found, 405: not_found, 500: server_error, Exception: server_error})


def _limits() -> dict:
    return {"points": checks.MAX_POINTS, "degree": checks.MAX_DEGREE, "number_chars": checks.MAX_NUMBER_CHARS,
            "exponent": checks.MAX_EXPONENT, "body_bytes": checks.MAX_BODY_BYTES, "csv_bytes": checks.MAX_CSV_BYTES}
