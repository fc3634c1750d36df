"""Self-contained HTML reports of stored results, and replay of their embedded inputs."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query
from fastapi.responses import HTMLResponse

from spinlab.api.dependencies import SessionDep, SettingsDep
from spinlab.api.problems import PROBLEM_RESPONSES
from spinlab.api.routers.jobs import NOT_SUCCEEDED_RESPONSES
from spinlab.api.schemas.coaxial import DesignMapRequest, SimulateRequest
from spinlab.api.schemas.orientation import DecayLawRequest, SimulationRequest
from spinlab.api.schemas.reports import ReplayRequest, ReplayResult
from spinlab.reports.html_report import content_security_policy, render
from spinlab.services import (
    coaxial_reports,
    fit_reports,
    job_reports,
    orientation_reports,
    replay,
)

router = APIRouter(tags=["reports"])


def report_response(html: str, filename: str, download: bool) -> HTMLResponse:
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
def fit_report(
    session: SessionDep,
    dataset_id: str,
    fit_id: str,
    download: Annotated[bool, Query(description="Send as an attachment")] = False,
) -> HTMLResponse:
    """A self-contained HTML report of a stored fit (opens with no network access)."""
    report = fit_reports.build_report(session, dataset_id, fit_id)
    return report_response(render(report), f"spinlab-fit-{fit_id}.html", download)


DownloadQuery = Annotated[bool, Query(description="Send as an attachment")]


@router.post(
    "/coaxial/simulate/report.html", response_class=HTMLResponse, responses=PROBLEM_RESPONSES
)
def coaxial_simulation_report(
    settings: SettingsDep, request: SimulateRequest, download: DownloadQuery = False
) -> HTMLResponse:
    """A self-contained HTML report of a coaxial simulation (the body of /coaxial/simulate)."""
    report = coaxial_reports.simulation_report(request, settings)
    return report_response(render(report), "spinlab-coaxial-simulation.html", download)


@router.post(
    "/coaxial/design-map/report.html", response_class=HTMLResponse, responses=PROBLEM_RESPONSES
)
def coaxial_design_map_report(
    settings: SettingsDep, request: DesignMapRequest, download: DownloadQuery = False
) -> HTMLResponse:
    """A self-contained HTML report of a design map (the body of /coaxial/design-map)."""
    report = coaxial_reports.design_map_report(request, settings)
    return report_response(render(report), "spinlab-coaxial-design-map.html", download)


@router.post(
    "/orientation/simulate/report.html", response_class=HTMLResponse, responses=PROBLEM_RESPONSES
)
def orientation_simulation_report(
    settings: SettingsDep, request: SimulationRequest, download: DownloadQuery = False
) -> HTMLResponse:
    """A self-contained HTML report of a full orientation simulation (the body of /simulate)."""
    report = orientation_reports.simulation_report(request, settings)
    return report_response(render(report), "spinlab-orientation-simulation.html", download)


@router.post(
    "/orientation/decay-law/report.html", response_class=HTMLResponse, responses=PROBLEM_RESPONSES
)
def orientation_decay_law_report(
    settings: SettingsDep, request: DecayLawRequest, download: DownloadQuery = False
) -> HTMLResponse:
    """A self-contained HTML report of an averaged decay law (the body of /decay-law)."""
    report = orientation_reports.decay_law_report(request, settings)
    return report_response(render(report), "spinlab-orientation-decay-law.html", download)


@router.get(
    "/jobs/{job_id}/report.html", response_class=HTMLResponse, responses=NOT_SUCCEEDED_RESPONSES
)
def job_report(
    session: SessionDep, settings: SettingsDep, job_id: str, download: DownloadQuery = False
) -> HTMLResponse:
    """A self-contained HTML report of a succeeded job (409 until it has succeeded)."""
    report = job_reports.build_report(session, job_id, settings)
    return report_response(render(report), f"spinlab-job-{job_id}.html", download)


@router.post("/replay", response_model=ReplayResult)
def replay_result(request: ReplayRequest) -> ReplayResult:
    """Recompute a result from the replay JSON embedded in its report."""
    payload = request.model_dump()
    return ReplayResult(kind=request.kind, result=replay.replay(payload))
