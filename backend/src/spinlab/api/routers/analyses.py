"""Stored analyses: a simulation, a decay law or a design map computed once, kept with its
inputs, and addressable by its id."""

from __future__ import annotations

from typing import Annotated

import pydantic_core
from fastapi import APIRouter, Query, Request, Response, status
from fastapi.responses import HTMLResponse
from starlette.concurrency import run_in_threadpool

from spinlab.api.auth_guard import PrincipalDep
from spinlab.api.computations import run_task, worker_settings
from spinlab.api.dependencies import SessionDep, SettingsDep
from spinlab.api.reads import read_json
from spinlab.api.routers.reports import report_response
from spinlab.schemas.analyses import (
    AnalysisCreate,
    AnalysisKind,
    AnalysisList,
    AnalysisOut,
    JobEntryKind,
)
from spinlab.schemas.common import Offset
from spinlab.services import analyses as service

router = APIRouter(prefix="/analyses", tags=["analyses"])


@router.post("", status_code=status.HTTP_201_CREATED, response_model=AnalysisOut)
async def create_analysis(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    principal: PrincipalDep,
    body: AnalysisCreate,
    figures: Annotated[
        bool, Query(description="Answer with the plotly figures too (they are not stored)")
    ] = False,
) -> AnalysisOut:
    """Compute ``inputs`` as the kind's synchronous route does (same bounds, same deadline,
    the same 422 naming the job kind past them) and store inputs and result."""
    prepared = service.prepare(body)
    kind = service.KINDS[body.kind]
    answer = await run_task(
        http, settings, kind.task, prepared.request, worker_settings(settings), figures,
        job_kind=kind.job_kind,
    )  # fmt: skip

    def store() -> AnalysisOut:
        out = service.store(session, prepared, answer, created_by=principal.name)
        session.commit()
        return out

    stored = await run_in_threadpool(store)
    if not figures:
        return stored
    # The dashboard shows what it stored at once, without computing the figures again.
    built = pydantic_core.from_json(answer).get("figures") or {}
    return stored.model_copy(update={"figures": built})


@router.get("", response_model=AnalysisList)
async def list_analyses(
    request: Request,
    kind: AnalysisKind | JobEntryKind | None = None,
    limit: Annotated[int, Query(ge=1, le=500)] = 100,
    offset: Offset = 0,
    jobs: Annotated[
        bool, Query(description="List the succeeded jobs too (kind `job:<job kind>`)")
    ] = True,
) -> Response:
    """Stored analyses and succeeded jobs, newest first, without their results, each with
    the links to read it, its report and its view in the dashboard."""
    return await read_json(request, service.list_analyses, kind, limit, offset, jobs)


@router.get("/{analysis_id}", response_model=AnalysisOut)
async def get_analysis(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    analysis_id: str,
    figures: Annotated[bool, Query(description="Include plotly figure JSON")] = False,
) -> Response | AnalysisOut:
    """One stored analysis; with ``figures=true`` its figures, built from its inputs."""
    if not figures:
        return await read_json(http, service.get_analysis, analysis_id)
    row = await run_in_threadpool(service.require_analysis, session, analysis_id)
    kind = service.KINDS[row.kind]
    request = service.request_of(row.kind, row.inputs)
    answer = await run_task(
        http, settings, kind.task, request, worker_settings(settings), True,
        job_kind=kind.job_kind,
    )  # fmt: skip
    built = pydantic_core.from_json(answer).get("figures") or {}
    return service.analysis_out(row, figures=built)


@router.get("/{analysis_id}/report.html", response_class=HTMLResponse)
async def get_analysis_report(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    analysis_id: str,
    download: Annotated[bool, Query(description="Send as an attachment")] = False,
) -> HTMLResponse:
    """The self-contained HTML report of a stored analysis, from its inputs."""
    row = await run_in_threadpool(service.require_analysis, session, analysis_id)
    kind = service.KINDS[row.kind]
    request = service.request_of(row.kind, row.inputs)
    html = await run_task(http, settings, kind.report_task, request, worker_settings(settings),
                          job_kind=kind.job_kind)  # fmt: skip
    return report_response(html, f"spinlab-{row.kind}-{analysis_id}.html", download)


@router.delete("/{analysis_id}", status_code=status.HTTP_204_NO_CONTENT)
def delete_analysis(session: SessionDep, analysis_id: str) -> Response:
    """Delete a stored analysis."""
    service.delete_analysis(session, analysis_id)
    return Response(status_code=status.HTTP_204_NO_CONTENT)
