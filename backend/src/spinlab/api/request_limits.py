"""Bounds of a single request that the HTTP layer enforces, before and while it is served.

- **Request body**: ``max_request_bytes`` for any body (default 21 MiB, room for an upload of
  ``max_upload_bytes`` = 20 MiB plus its multipart framing) and ``max_json_bytes`` for JSON
  bodies (default 8 MiB, about 400,000 points). A declared ``Content-Length`` above the bound
  is refused with 413 before a byte of the body is read; a chunked body is counted as it
  arrives and refused when it passes the bound.
- **Points per dataset**, intervals per dataset and upload size: ``max_points_per_dataset``,
  ``max_intervals_per_dataset``, ``max_upload_bytes`` (checked by the ingest path).
- **Synchronous computations**: every ``/api/v1`` request carries the wall-clock budget
  ``sync_time_budget_s`` (:func:`spinlab.limits.time_budget`); the bounds of the computations
  themselves are in :mod:`spinlab.limits`.
- **Concurrent changes**: at most ``max_concurrent_writes`` API requests other than reads
  (deletions, token changes, job submissions) run at once; more wait up to
  ``write_queue_timeout_s`` for a slot and are then refused with the documented, retryable
  503 and ``Retry-After``. Reads are not limited. This keeps the server's threads from all
  waiting on the database's write lock at once: on SQLite the request holding that lock needs
  a free thread to finish and commit. Computations (simulations, fits, uploads, reports,
  replays) are admitted instead by the compute scheduler (:mod:`spinlab.execution.scheduler`):
  a bounded queue for the workers, with a per-token share of them.

All refusals are problem+json with ``limit`` naming the setting and the bound's value.
"""

from __future__ import annotations

import re

import anyio
from starlette.datastructures import Headers
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from spinlab.api.problems import problem
from spinlab.limits import time_budget


class _BodyTooLargeError(Exception):
    pass


class RequestLimitsMiddleware:
    """Body-size bounds for every request and the time budget of ``/api/v1`` requests."""

    def __init__(
        self,
        app: ASGIApp,
        *,
        max_request_bytes: int,
        max_json_bytes: int,
        sync_time_budget_s: float,
        api_prefix: str = "/api/v1",
    ) -> None:
        self.app = app
        self.max_request_bytes = max_request_bytes
        self.max_json_bytes = max_json_bytes
        self.sync_time_budget_s = sync_time_budget_s
        self.api_prefix = api_prefix

    def _bound(self, headers: Headers) -> tuple[int, str]:
        content_type = headers.get("content-type", "").split(";")[0].strip().lower()
        if content_type == "application/json" or content_type.endswith("+json"):
            bound = min(self.max_json_bytes, self.max_request_bytes)
            return bound, "max_json_bytes" if bound == self.max_json_bytes else "max_request_bytes"
        return self.max_request_bytes, "max_request_bytes"

    async def _refuse(
        self, scope: Scope, receive: Receive, send: Send, bound: int, name: str
    ) -> None:
        response = problem(
            413,
            "Limit exceeded",
            f"The request body is larger than the limit of {bound} bytes ({name}).",
            "limit-exceeded",
            limit=name,
            max_bytes=bound,
        )
        response.headers["Connection"] = "close"
        await response(scope, receive, send)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = Headers(scope=scope)
        bound, name = self._bound(headers)
        declared = headers.get("content-length")
        if declared is not None:
            try:
                too_large = int(declared) > bound
            except ValueError:
                too_large = False  # the server rejects a malformed length itself
            if too_large:
                await self._refuse(scope, receive, send, bound, name)
                return

        received = 0
        exceeded = False
        response_started = False

        async def limited_receive() -> Message:
            nonlocal received, exceeded
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > bound:
                    exceeded = True
                    raise _BodyTooLargeError
            return message

        async def guarded_send(message: Message) -> None:
            nonlocal response_started
            if exceeded and not response_started:
                # Whatever the application made of the aborted body, the answer is 413.
                response_started = True
                await self._refuse(scope, receive, send, bound, name)
                return
            if exceeded:
                return
            if message["type"] == "http.response.start":
                response_started = True
            await send(message)

        try:
            if scope["path"].startswith(self.api_prefix):
                with time_budget(self.sync_time_budget_s):
                    await self.app(scope, limited_receive, guarded_send)
            else:
                await self.app(scope, limited_receive, guarded_send)
        except _BodyTooLargeError:
            if not response_started:
                await self._refuse(scope, receive, send, bound, name)


READ_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})
#: Routes whose requests are computations, admitted by the compute scheduler instead.
COMPUTATION_PATHS = re.compile(
    r"^/api/v1/(?:coaxial/|orientation/|planning/|fits/|analyses$|replay$|datasets$|datasets/[^/]+/fits$)"
)


class WriteAdmissionMiddleware:
    """Bound the API requests other than reads that run at once (see the module docstring)."""

    def __init__(
        self,
        app: ASGIApp,
        *,
        max_concurrent: int,
        queue_timeout_s: float,
        api_prefix: str = "/api/v1",
        computations: re.Pattern[str] | None = None,
    ) -> None:
        self.app = app
        self.max_concurrent = max_concurrent
        self.queue_timeout_s = queue_timeout_s
        self.api_prefix = api_prefix
        self.computations = computations
        self._slots: anyio.Semaphore | None = None

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if (
            scope["type"] != "http"
            or scope["method"] in READ_METHODS
            or not scope["path"].startswith(self.api_prefix)
            or (self.computations is not None and self.computations.match(scope["path"]))
        ):
            await self.app(scope, receive, send)
            return
        if self._slots is None:  # created in the event loop that serves the requests
            self._slots = anyio.Semaphore(self.max_concurrent)
        admitted = False
        with anyio.move_on_after(self.queue_timeout_s):
            await self._slots.acquire()
            admitted = True
        if admitted:
            try:
                await self.app(scope, receive, send)
            finally:
                self._slots.release()
            return
        response = problem(
            503,
            "Service busy",
            f"{self.max_concurrent} changes or computations are running and this one waited "
            f"{self.queue_timeout_s:g} s for a slot; retry shortly.",
            "service-busy",
            limit="max_concurrent_writes",
            maximum=self.max_concurrent,
        )
        response.headers["Retry-After"] = "2"
        await response(scope, receive, send)
