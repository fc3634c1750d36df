"""The request middleware: request id, access log line and latency metric of every request,
and a ``Server-Timing`` header with the server's time to the answer's first byte.

A plain ASGI middleware (not ``BaseHTTPMiddleware``), so streamed responses pass through
untouched. The route label is the template of the matched route, read from the scope after
routing; requests that match no route are labelled ``unmatched``. A database error that
escapes any layer below (a route, a dependency, the token gate) becomes a 503 problem.
"""

from __future__ import annotations

import logging
import re
import time
import uuid
from typing import Any

from fastapi import FastAPI
from fastapi.responses import JSONResponse, Response
from sqlalchemy.exc import InterfaceError, OperationalError
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from spinlab.api.problems import problem
from spinlab.observability.json_logs import request_id_var
from spinlab.observability.metrics import Metrics

_access = logging.getLogger("spinlab.access")
_log = logging.getLogger("spinlab.api")
_REQUEST_ID = re.compile(r"^[A-Za-z0-9._-]{1,128}$")


class RequestMiddleware:
    def __init__(self, app: ASGIApp, metrics: Metrics) -> None:
        self.app = app
        self.metrics = metrics

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = dict(scope.get("headers") or [])
        given = headers.get(b"x-request-id", b"").decode("latin-1")
        request_id = given if _REQUEST_ID.match(given) else uuid.uuid4().hex
        token = request_id_var.set(request_id)
        start = time.perf_counter()
        status_code = 500
        started = False

        async def send_with_id(message: Message) -> None:
            nonlocal status_code, started
            if message["type"] == "http.response.start":
                started = True
                status_code = int(message["status"])
                message.setdefault("headers", [])
                spent_ms = (time.perf_counter() - start) * 1000.0
                message["headers"] = [
                    *message["headers"],
                    (b"x-request-id", request_id.encode("latin-1")),
                    # The server's own time to the first byte (the bench reads it).
                    (b"server-timing", f"app;dur={spent_ms:.3f}".encode("latin-1")),
                ]
            await send(message)

        try:
            await self.app(scope, receive, send_with_id)
        except (OperationalError, InterfaceError) as exc:
            # Wherever the database failed (a route, a dependency, the token gate), an
            # outage is a temporary condition, not a server bug: 503 and a retry hint.
            if started:
                raise
            _log.warning("database unavailable: %s", type(exc).__name__)
            await database_unavailable()(scope, receive, send_with_id)
        finally:
            elapsed = time.perf_counter() - start
            route = _route_template(scope)
            method = scope.get("method", "")
            self.metrics.request_duration.labels(
                method=method, route=route, status=str(status_code)
            ).observe(elapsed)
            _access.info(
                "%s %s %d",
                method,
                scope.get("path", ""),
                status_code,
                extra={"method": method, "path": scope.get("path", ""), "route": route,
                       "status": status_code, "duration_ms": round(elapsed * 1000.0, 3)},
            )  # fmt: skip
            request_id_var.reset(token)


def _route_template(scope: Scope) -> str:
    """The matched route's template with the prefix of the router that included it."""
    route: Any = scope.get("route")
    template = getattr(route, "path", None)
    regex = getattr(route, "path_regex", None)
    if not isinstance(template, str) or regex is None:
        return "unmatched"
    path: str = scope.get("path", "")
    # Routes of an included router match the path below the router's (literal) prefix.
    for i, char in enumerate(path):
        if char == "/" and regex.match(path[i:]):
            return path[:i] + template
    return template or "/"


def database_unavailable() -> JSONResponse:
    response = problem(
        503,
        "Service unavailable",
        "The database is unavailable; retry in a few seconds.",
        "database-unavailable",
    )
    response.headers["Retry-After"] = "5"
    return response


def install_observability(app: FastAPI, metrics: Metrics) -> None:
    """Add the request middleware (with the database-outage answer) and ``/metrics``."""
    app.add_middleware(RequestMiddleware, metrics=metrics)

    @app.get("/metrics", include_in_schema=False)
    def prometheus_metrics() -> Response:
        body, content_type = metrics.exposition()
        return Response(body, media_type=content_type)
