"""Job use cases: submit (validated before anything is queued), read, list, cancel, resubmit.

The work itself is done by :mod:`spinlab.jobs.runner`; this module only reads and writes the
``jobs`` table, so every request is short whatever the size of the job.
"""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Any, cast

from pydantic import BaseModel
from sqlalchemy.orm import Session

from spinlab.auth.tokens import Principal
from spinlab.errors import Conflict, LimitExceeded, NotFound
from spinlab.jobs.validation import parse_params
from spinlab.schemas.jobs import (
    JobAccepted,
    JobCreate,
    JobKindList,
    JobKindName,
    JobKindOut,
    JobList,
    JobOut,
    JobProgress,
    JobStatus,
    SubmittedKindName,
)
from spinlab.services.coaxial.design_map_job import DesignMapParams
from spinlab.services.jobs.kinds import job_kinds
from spinlab.settings import Settings
from spinlab.storage import jobs_repository as repo
from spinlab.storage.models import Job, utcnow

#: Seconds a client refused by a job cap is asked to wait: jobs take seconds to minutes.
JOB_RETRY_AFTER_S = 10


def _aware(dt: datetime | None) -> datetime | None:
    """SQLite returns naive datetimes; everything stored is UTC."""
    if dt is None:
        return None
    return dt if dt.tzinfo is not None else dt.replace(tzinfo=UTC)


def eta_seconds(job: Job, now: datetime) -> float | None:
    """Seconds left at the rate of the current attempt (None until a chunk of it is done)."""
    started = _aware(job.run_started_at)
    if job.status != repo.RUNNING or started is None:
        return None
    done_now = job.progress_done - job.run_done_start
    elapsed = (now - started).total_seconds()
    if done_now <= 0 or elapsed <= 0:
        return None
    remaining = max(0, job.progress_total - job.progress_done)
    return remaining * elapsed / done_now


def _tagged(job: Job) -> dict[str, Any] | None:
    """The stored result with its kind as the discriminator of ``JobOut.result`` (a result
    is stored without it; see :mod:`spinlab.schemas.job_results`)."""
    if not isinstance(job.result, dict):
        return None
    return {"kind": job.kind, **job.result}


def job_out(job: Job, *, with_result: bool = True, now: datetime | None = None) -> JobOut:
    return JobOut(
        id=job.id,
        kind=cast(JobKindName, job.kind),
        name=job.name,
        status=cast(JobStatus, job.status),
        progress=JobProgress(done=job.progress_done, total=job.progress_total),
        eta_s=eta_seconds(job, now or utcnow()),
        error=job.error,
        result=_tagged(job) if with_result else None,
        params=job.params,
        cancel_requested=job.cancel_requested,
        attempts=job.attempts,
        created_by=job.created_by,
        created_at=_aware(job.created_at) or job.created_at,
        started_at=_aware(job.started_at),
        finished_at=_aware(job.finished_at),
    )


def _check_capacity(session: Session, settings: Settings, submitter: Principal | None) -> None:
    """Refuse a job beyond the caps on queued + running jobs: overall (503) and per token (429).

    A token's jobs are counted by the token's id (names need not be unique), see
    :func:`spinlab.storage.jobs_repository.count_active`.
    """
    active = repo.count_active(session)
    if active >= settings.max_active_jobs:
        raise LimitExceeded(
            f"{active} jobs are queued or running, the most the service takes at once "
            f"(max_active_jobs = {settings.max_active_jobs}); retry when some have finished.",
            status=503,
            limit="max_active_jobs",
            maximum=settings.max_active_jobs,
            retry_after_s=JOB_RETRY_AFTER_S,
        )
    if submitter is None:
        return
    mine = repo.count_active(session, token=(submitter.token_id, submitter.name))
    if mine >= settings.max_active_jobs_per_token:
        raise LimitExceeded(
            f"This token has {mine} jobs queued or running, the most one token may have "
            f"(max_active_jobs_per_token = {settings.max_active_jobs_per_token}); wait for "
            "one to finish or cancel one (DELETE /api/v1/jobs/{id}).",
            status=429,
            limit="max_active_jobs_per_token",
            maximum=settings.max_active_jobs_per_token,
            retry_after_s=JOB_RETRY_AFTER_S,
        )


def _check_cells(params: BaseModel, settings: Settings) -> None:
    if not isinstance(params, DesignMapParams):
        return
    cells = params.n_a * params.n_c
    if cells > settings.max_job_cells:
        raise LimitExceeded(
            f"The map has {params.n_a} × {params.n_c} = {cells:,} cells, above the "
            f"{settings.max_job_cells:,} one design-map job may compute (max_job_cells); split "
            "the ranges of Δ_A and Δ_C into several jobs.",
            limit="max_job_cells",
            maximum=settings.max_job_cells,
            value=cells,
            field="params.n_a" if params.n_a >= params.n_c else "params.n_c",
        )


def submit_job(
    session: Session,
    body: JobCreate,
    *,
    submitter: Principal | None = None,
    settings: Settings | None = None,
) -> JobAccepted:
    """Validate the parameters with the kind's model and numerics, then queue the job.

    The job records the ``submitter``'s name and token id. With ``settings`` (the API's), the
    caps on queued and running jobs and on the cells of one map apply.
    """
    kind = job_kinds()[body.kind]
    params = kind.normalise(parse_params(kind.params_model, body.params))
    if settings is not None:
        _check_cells(params, settings)
        _check_capacity(session, settings, submitter)
    plan = kind.plan(params, session)
    job = repo.add_job(
        session,
        kind=kind.name,
        params=params.model_dump(mode="json", by_alias=True),
        progress_total=plan.total,
        created_by=submitter.name if submitter is not None else None,
        created_by_token_id=submitter.token_id if submitter is not None else None,
        name=body.name,
    )
    return JobAccepted(id=job.id, kind=body.kind, name=job.name, status="queued")


def require_job(session: Session, job_id: str, *, with_result: bool = False) -> Job:
    job = repo.get_job(session, job_id, with_result=with_result)
    if job is None:
        raise NotFound(f"No job with id {job_id!r}.", field="job_id")
    return job


def get_job(session: Session, job_id: str, *, with_result: bool = True) -> JobOut:
    return job_out(require_job(session, job_id, with_result=with_result), with_result=with_result)


def list_jobs(
    session: Session,
    *,
    status: JobStatus | None = None,
    kind: JobKindName | None = None,
    limit: int = 100,
    offset: int = 0,
) -> JobList:
    now = utcnow()
    jobs = repo.list_jobs(session, status=status, kind=kind, limit=limit, offset=offset)
    return JobList(
        items=[job_out(j, with_result=False, now=now) for j in jobs],
        total=repo.count_jobs(session, status=status, kind=kind),
    )


def get_job_read(session: Session, job_id: str, with_result: bool) -> JobOut:
    """:func:`get_job` with positional arguments, as :func:`spinlab.api.reads.read_json` calls."""
    return get_job(session, job_id, with_result=with_result)


def list_jobs_page(
    session: Session, status: JobStatus | None, kind: JobKindName | None, limit: int, offset: int
) -> JobList:
    return list_jobs(session, status=status, kind=kind, limit=limit, offset=offset)


def cancel_job(session: Session, job_id: str) -> JobOut:
    """Cancel a queued job now, or ask the runner to stop a running one."""
    job = require_job(session, job_id)
    if job.status in (repo.SUCCEEDED, repo.FAILED):
        raise Conflict(
            f"Job {job_id!r} has already {job.status}; there is nothing to cancel.",
            field="job_id",
        )
    repo.cancel_job(session, job_id)
    return job_out(require_job(session, job_id), with_result=False)


def resubmit_job(
    session: Session,
    job_id: str,
    *,
    submitter: Principal | None = None,
    settings: Settings | None = None,
) -> JobAccepted:
    """Queue a new job with the kind and parameters of a finished one."""
    job = require_job(session, job_id)
    if job.status in (repo.QUEUED, repo.RUNNING):
        raise Conflict(f"Job {job_id!r} is still {job.status}.", field="job_id")
    known = job_kinds().get(job.kind)
    if known is not None and known.internal:
        raise Conflict(
            f"Job {job_id!r} is a {job.kind} job, queued by an append to a watched dataset: "
            "the next append refits again (PUT …/watch refits now).",
            field="job_id",
        )
    body = JobCreate(kind=cast(SubmittedKindName, job.kind), name=job.name, params=dict(job.params))
    return submit_job(session, body, submitter=submitter, settings=settings)


def list_kinds() -> JobKindList:
    items: list[JobKindOut] = []
    for kind in job_kinds().submitted_by_clients():
        schema: dict[str, Any] = kind.params_model.model_json_schema()
        items.append(
            JobKindOut(
                kind=cast(SubmittedKindName, kind.name), summary=kind.summary, params_schema=schema
            )
        )
    return JobKindList(items=items)
