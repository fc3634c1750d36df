"""Self-contained HTML reports of stored results, and replay of their embedded inputs."""

from __future__ import annotations

from dataclasses import replace
from typing import Annotated

from fastapi import APIRouter, Query, Request, Response
from fastapi.responses import HTMLResponse
from starlette.concurrency import run_in_threadpool

from spinlab.api.computations import compute, run_task, worker_settings
from spinlab.api.dependencies import SessionDep, SettingsDep
from spinlab.api.problems import NOT_SUCCEEDED_RESPONSES, PROBLEM_RESPONSES
from spinlab.reports.html_report import content_security_policy
from spinlab.schemas.coaxial import DesignMapRequest, SimulateRequest
from spinlab.schemas.coaxial_errors import ApproximationErrorsRequest
from spinlab.schemas.orientation import (
    DecayLawRequest,
    RequiredMomentsRequest,
    SimulationRequest,
)
from spinlab.schemas.planning import RespinPlanRequest
from spinlab.schemas.reports import ReplayRequest, ReplayResult
from spinlab.services.jobs import report_sources as job_sources
from spinlab.services.spin_decay import report_sources as fit_sources

router = APIRouter(tags=["reports"])


def report_response(html: bytes, filename: str, download: bool) -> HTMLResponse:
    disposition = "attachment" if download else "inline"
    return HTMLResponse(
        html,
        headers={
            "Content-Security-Policy": content_security_policy(),
            "Content-Disposition": f'{disposition}; filename="{filename}"',
        },
    )


@router.get(
    "/datasets/{dataset_id}/fits/{fit_id}/report.html",
    response_class=HTMLResponse,
)
async def fit_report(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    dataset_id: str,
    fit_id: str,
    download: Annotated[bool, Query(description="Send as an attachment")] = False,
    respin: Annotated[
        bool, Query(description="Include a re-spin plan from this fit (POST /planning/respin)")
    ] = False,
    horizon_days: Annotated[float, Query(gt=0, le=3650, description="Plan's horizon")] = 90.0,
    confidence: Annotated[float, Query(gt=0, lt=1, description="Plan's confidence")] = 0.95,
    omega_restored_deg_s: Annotated[
        float | None,
        Query(gt=0, le=1e6, description="|Ω| a spin-up restores, deg/s; omitted: Ω_max"),
    ] = None,
) -> HTMLResponse:
    """A self-contained HTML report of a stored fit (opens with no network access); with
    ``respin=true`` it includes the re-spin schedule and the forecast of |Ω| from the fit."""
    source = await run_in_threadpool(fit_sources.fit_source, session, dataset_id, fit_id)
    if respin:
        plan = RespinPlanRequest(
            dataset_id=dataset_id,
            fit_id=fit_id,
            horizon_days=horizon_days,
            confidence=confidence,
            omega_restored_deg_s=omega_restored_deg_s,
        )
        source = replace(source, respin=plan)
    html = await run_task(http, settings, "spinlab.tasks.reports:fit_report", source)
    return report_response(html, f"spinlab-fit-{fit_id}.html", download)


DownloadQuery = Annotated[bool, Query(description="Send as an attachment")]


@router.post(
    "/coaxial/simulate/report.html", response_class=HTMLResponse, responses=PROBLEM_RESPONSES
)
async def coaxial_simulation_report(
    http: Request, settings: SettingsDep, request: SimulateRequest, download: DownloadQuery = False
) -> HTMLResponse:
    """A self-contained HTML report of a coaxial simulation (the body of /coaxial/simulate)."""
    task = "spinlab.tasks.coaxial:simulation_report"
    html = await run_task(http, settings, task, request, worker_settings(settings))
    return report_response(html, "spinlab-coaxial-simulation.html", download)


@router.post(
    "/coaxial/approximation-errors/report.html",
    response_class=HTMLResponse,
    responses=PROBLEM_RESPONSES,
)
async def coaxial_approximation_errors_report(
    http: Request,
    settings: SettingsDep,
    request: ApproximationErrorsRequest,
    download: DownloadQuery = False,
) -> HTMLResponse:
    """A self-contained HTML report of an approximation-error scan (its route's body)."""
    task = "spinlab.tasks.coaxial:approximation_errors_report"
    html = await run_task(http, settings, task, request, worker_settings(settings))
    return report_response(html, "spinlab-coaxial-approximation-errors.html", download)


@router.post(
    "/coaxial/design-map/report.html", response_class=HTMLResponse, responses=PROBLEM_RESPONSES
)
async def coaxial_design_map_report(
    http: Request, settings: SettingsDep, request: DesignMapRequest, download: DownloadQuery = False
) -> HTMLResponse:
    """A self-contained HTML report of a design map (the body of /coaxial/design-map)."""
    task = "spinlab.tasks.coaxial:design_map_report"
    html = await run_task(
        http, settings, task, request, worker_settings(settings), job_kind="design-map"
    )
    return report_response(html, "spinlab-coaxial-design-map.html", download)


@router.post(
    "/orientation/simulate/report.html", response_class=HTMLResponse, responses=PROBLEM_RESPONSES
)
async def orientation_simulation_report(
    http: Request,
    settings: SettingsDep,
    request: SimulationRequest,
    download: DownloadQuery = False,
) -> HTMLResponse:
    """A self-contained HTML report of a full orientation simulation (the body of /simulate)."""
    task = "spinlab.tasks.orientation:simulation_report"
    html = await run_task(
        http, settings, task, request, worker_settings(settings), job_kind="satellite-simulation"
    )
    return report_response(html, "spinlab-orientation-simulation.html", download)


@router.post(
    "/orientation/decay-law/report.html", response_class=HTMLResponse, responses=PROBLEM_RESPONSES
)
async def orientation_decay_law_report(
    http: Request, settings: SettingsDep, request: DecayLawRequest, download: DownloadQuery = False
) -> HTMLResponse:
    """A self-contained HTML report of an averaged decay law (the body of /decay-law)."""
    task = "spinlab.tasks.orientation:decay_law_report"
    html = await run_task(http, settings, task, request, worker_settings(settings))
    return report_response(html, "spinlab-orientation-decay-law.html", download)


@router.post(
    "/orientation/required-moments/report.html",
    response_class=HTMLResponse,
    responses=PROBLEM_RESPONSES,
)
async def orientation_required_moments_report(
    http: Request,
    settings: SettingsDep,
    request: RequiredMomentsRequest,
    download: DownloadQuery = False,
) -> HTMLResponse:
    """A self-contained HTML report of the required external moments (§4's check)."""
    task = "spinlab.tasks.orientation:required_moments_report"
    html = await run_task(http, settings, task, request)
    return report_response(html, "spinlab-required-moments.html", download)


@router.get(
    "/jobs/{job_id}/report.html", response_class=HTMLResponse, responses=NOT_SUCCEEDED_RESPONSES
)
async def job_report(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    job_id: str,
    download: DownloadQuery = False,
) -> HTMLResponse:
    """A self-contained HTML report of a succeeded job (409 until it has succeeded)."""
    source = await run_in_threadpool(job_sources.job_source, session, job_id)
    task = "spinlab.tasks.reports:job_report"
    html = await run_task(http, settings, task, source, worker_settings(settings))
    return report_response(html, f"spinlab-job-{job_id}.html", download)


@router.post("/replay", response_model=ReplayResult)
async def replay_result(http: Request, settings: SettingsDep, request: ReplayRequest) -> Response:
    """Recompute a result from the replay JSON embedded in its report."""
    task = "spinlab.tasks.reports:replay_result"
    return await compute(http, settings, task, request.kind, request.model_dump())
