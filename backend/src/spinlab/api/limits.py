"""Bounds of a single request, enforced before work starts.

- **Request body**: ``max_request_bytes`` for any body (default 21 MiB, room for an upload of
  ``max_upload_bytes`` = 20 MiB plus its multipart framing) and ``max_json_bytes`` for JSON
  bodies (default 8 MiB, about 400,000 points). A declared ``Content-Length`` above the bound
  is refused with 413 before a byte of the body is read; a chunked body is counted as it
  arrives and refused when it passes the bound.
- **Points per dataset**, intervals per dataset and upload size: ``max_points_per_dataset``,
  ``max_intervals_per_dataset``, ``max_upload_bytes`` (checked by the ingest path).
- **Synchronous computations**: output samples, simulated duration and the smallest
  tolerance of one request (``max_sync_*``, ``min_sync_rtol`` in
  :class:`spinlab.settings.Settings`; the services add bounds of their own, e.g. map cells):
  :func:`require_at_most` and :func:`require_at_least` refuse a request past them with 422
  naming the limit and the job kind that takes the work instead. Every ``/api/v1`` request
  also carries a wall-clock budget (``sync_time_budget_s``, default 30 s): long loops call
  :func:`check_time_budget` between steps, and :func:`time_budget_remaining` tells a solver
  how long it may run.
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

import math
import re
import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

import anyio
from starlette.datastructures import Headers
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from spinlab.api.problems import problem
from spinlab.errors import LimitExceeded

JOBS_ROUTE = "/api/v1/jobs"

_deadline: ContextVar[float | None] = ContextVar("spinlab_sync_deadline", default=None)
_budget: ContextVar[float | None] = ContextVar("spinlab_sync_budget", default=None)


def _job_hint(job_kind: str | None) -> str:
    if job_kind is None:
        return f"Split the work, or run it as a job (POST {JOBS_ROUTE})."
    return f'Run it as a job instead: POST {JOBS_ROUTE} with {{"kind": "{job_kind}", ...}}.'


def amount_text(value: float) -> str:
    """A count or amount as an analyst reads it: 10,000,000 rather than 1e+07."""
    if math.isfinite(value) and value == int(value) and abs(value) < 1e15:
        return f"{int(value):,}"
    return f"{value:.4g}"


def _bound_text(value: float, bound: float, unit: str | None, per_unit: float) -> tuple[str, str]:
    suffix = f" {unit}" if unit else ""
    return (
        f"{amount_text(value / per_unit)}{suffix}",
        f"{amount_text(bound / per_unit)}{suffix}",
    )


def require_at_most(
    limit: str,
    value: float,
    maximum: float,
    *,
    what: str,
    job_kind: str | None = None,
    field: str | None = None,
    unit: str | None = None,
    per_unit: float = 1.0,
) -> None:
    """Refuse (422) a request whose ``value`` of ``what`` exceeds the setting ``limit``.

    Call it before allocating or computing anything; the answer names the limit, its value
    and how to submit the work as a job. ``what`` is said in the analyst's words, and the
    value is shown in ``unit``, of which one is ``per_unit`` of ``value`` (days for a duration
    held in seconds); ``maximum`` and ``value`` of the problem keep the setting's own unit.
    """
    if not value <= maximum:  # also refuses NaN
        shown, bound = _bound_text(value, maximum, unit, per_unit)
        raise LimitExceeded(
            f"{what} is {shown}, above the limit of {bound} for a synchronous request "
            f"({limit}). {_job_hint(job_kind)}",
            limit=limit,
            maximum=maximum,
            value=value if math.isfinite(value) else None,
            field=field,
            job_kind=job_kind,
        )


def require_at_least(
    limit: str,
    value: float,
    minimum: float,
    *,
    what: str,
    job_kind: str | None = None,
    field: str | None = None,
) -> None:
    """Refuse (422) a request whose ``value`` is below the setting ``limit`` (tolerances)."""
    if not value >= minimum:
        raise LimitExceeded(
            f"{what} is {value:g}, below the limit of {minimum:g} for a synchronous request "
            f"({limit}). {_job_hint(job_kind)}",
            limit=limit,
            minimum=minimum,
            value=value if math.isfinite(value) else None,
            field=field,
            job_kind=job_kind,
        )


@contextmanager
def time_budget(seconds: float) -> Iterator[None]:
    """Give the code inside (and the threads it starts from this context) ``seconds``."""
    deadline_token = _deadline.set(time.monotonic() + seconds)
    budget_token = _budget.set(seconds)
    try:
        yield
    finally:
        _deadline.reset(deadline_token)
        _budget.reset(budget_token)


def time_budget_remaining() -> float:
    """Seconds left of the current request's budget (``inf`` outside a request)."""
    deadline = _deadline.get()
    return math.inf if deadline is None else deadline - time.monotonic()


def check_time_budget(stage: str, *, job_kind: str | None = None) -> None:
    """Stop a synchronous computation that has used up its budget (422 naming the limit)."""
    if time_budget_remaining() <= 0:
        budget = _budget.get()
        raise LimitExceeded(
            f"The computation ran past the time budget of {budget:g} s of a synchronous "
            f"request ({stage}). {_job_hint(job_kind)}",
            limit="sync_time_budget_s",
            maximum=budget,
            job_kind=job_kind,
        )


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
