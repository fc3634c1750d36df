"""Long computations as jobs: submit, follow the progress, read the result, cancel."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query, Request, Response, status
from starlette.concurrency import run_in_threadpool

from spinlab.api.auth_guard import PrincipalDep
from spinlab.api.computations import compute
from spinlab.api.dependencies import SessionDep, SettingsDep
from spinlab.api.problems import NOT_SUCCEEDED_RESPONSES, PROBLEM_RESPONSES
from spinlab.api.reads import read_json
from spinlab.schemas.common import Offset
from spinlab.schemas.fits import FigureSet
from spinlab.schemas.jobs import (
    JobAccepted,
    JobCreate,
    JobKindList,
    JobKindName,
    JobList,
    JobOut,
    JobStatus,
)
from spinlab.services.jobs import report_sources
from spinlab.services.jobs import submissions as service

router = APIRouter(tags=["jobs"])

_JOB_PATH = "/api/v1/jobs/{id}"


@router.post(
    "/jobs",
    status_code=status.HTTP_202_ACCEPTED,
    response_model=JobAccepted,
    responses=PROBLEM_RESPONSES,
)
def submit_job(
    session: SessionDep,
    settings: SettingsDep,
    principal: PrincipalDep,
    body: JobCreate,
    response: Response,
) -> JobAccepted:
    """Queue a job (design map, satellite simulation, Monte Carlo study or refit).

    At most ``max_active_jobs_per_token`` jobs of one token and ``max_active_jobs`` in all are
    queued or running at once: beyond, 429 (the token's) or 503 (the service's), with
    ``Retry-After``. One design map has at most ``max_job_cells`` cells (422).
    """
    accepted = service.submit_job(session, body, submitter=principal, settings=settings)
    response.headers["Location"] = _JOB_PATH.format(id=accepted.id)
    return accepted


@router.get("/jobs", response_model=JobList)
async def list_jobs(
    request: Request,
    status_: Annotated[JobStatus | None, Query(alias="status")] = None,
    kind: JobKindName | None = None,
    limit: Annotated[int, Query(ge=1, le=500, description="Items per page (1 to 500)")] = 100,
    offset: Offset = 0,
) -> Response:
    """Jobs, newest first, without their results."""
    return await read_json(request, service.list_jobs_page, status_, kind, limit, offset)


@router.get("/jobs/kinds", response_model=JobKindList)
def list_job_kinds() -> JobKindList:
    """The job kinds and the JSON Schema of their parameters."""
    return service.list_kinds()


@router.get("/jobs/{job_id}", response_model=JobOut)
async def get_job(
    request: Request,
    job_id: str,
    result: Annotated[bool, Query(description="Include the result (false while polling)")] = True,
) -> Response:
    """A job's status, progress, time-left estimate and, once it succeeded, its result."""
    return await read_json(request, service.get_job_read, job_id, result)


@router.get("/jobs/{job_id}/figures", response_model=FigureSet, responses=NOT_SUCCEEDED_RESPONSES)
async def get_job_figures(
    http: Request, session: SessionDep, settings: SettingsDep, job_id: str
) -> Response:
    """Plotly figures of a succeeded job (409 until it has succeeded)."""
    source = await run_in_threadpool(report_sources.job_source, session, job_id)
    return await compute(http, settings, "spinlab.tasks.reports:job_figures", source)


@router.delete("/jobs/{job_id}", status_code=status.HTTP_202_ACCEPTED, response_model=JobOut)
def cancel_job(session: SessionDep, job_id: str) -> JobOut:
    """Cancel a job: at once when queued, within about a second when running."""
    return service.cancel_job(session, job_id)


@router.post(
    "/jobs/{job_id}/resubmit",
    status_code=status.HTTP_202_ACCEPTED,
    response_model=JobAccepted,
    responses=PROBLEM_RESPONSES,
)
def resubmit_job(
    session: SessionDep,
    settings: SettingsDep,
    principal: PrincipalDep,
    job_id: str,
    response: Response,
) -> JobAccepted:
    """Queue a new job with the kind and parameters of a finished (or failed) one."""
    accepted = service.resubmit_job(session, job_id, submitter=principal, settings=settings)
    response.headers["Location"] = _JOB_PATH.format(id=accepted.id)
    return accepted
