"""Bounds of a synchronous computation, enforced before work starts and while it runs.

Output samples, simulated duration and the smallest tolerance of one request (``max_sync_*``,
``min_sync_rtol`` in :class:`spinlab.settings.Settings`; the use cases add bounds of their own,
e.g. map cells): :func:`require_at_most` and :func:`require_at_least` refuse a request past them
with 422 naming the limit and the job kind that takes the work instead. Every ``/api/v1``
request also carries a wall-clock budget (``sync_time_budget_s``, default 30 s, set by
:class:`spinlab.api.request_limits.RequestLimitsMiddleware` and carried into the worker that
computes it): long loops call :func:`check_time_budget` between steps, and
:func:`time_budget_remaining` tells a solver how long it may run.

The refusals are :class:`spinlab.errors.LimitExceeded`, answered as problem+json with ``limit``
naming the setting and the bound's value.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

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
