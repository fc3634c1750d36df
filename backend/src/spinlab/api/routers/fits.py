"""Spin-decay fits: stored per dataset, and stateless for other tools."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Body, Query, Request, Response, status
from starlette.concurrency import run_in_threadpool

from spinlab.api.auth_guard import PrincipalDep
from spinlab.api.computations import compute, run_task
from spinlab.api.dependencies import SessionDep, SettingsDep
from spinlab.api.problems import PROBLEM_JSON
from spinlab.api.reads import read_json
from spinlab.schemas.common import MAX_PAGE, Limit, Offset
from spinlab.schemas.fit_comparison import FitComparisonOut, FitComparisonRequest
from spinlab.schemas.fits import (
    FigureSet,
    FitList,
    FitOptions,
    FitOut,
    FitResultOut,
    StatelessFitRequest,
)
from spinlab.services.spin_decay import compared_fits
from spinlab.services.spin_decay import stored_fits as service

router = APIRouter(tags=["fits"])


@router.post(
    "/datasets/{dataset_id}/fits",
    status_code=status.HTTP_201_CREATED,
    response_model=FitOut,
)
async def create_fit(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    principal: PrincipalDep,
    dataset_id: str,
    options: Annotated[FitOptions | None, Body()] = None,
    figures: Annotated[bool, Query(description="Include plotly figure JSON")] = False,
) -> Response:
    """Fit Ω(t)=Ω₀·exp(−(t−t₀)/τ) (4.2) to every interval of a dataset and store the fit."""
    prepared = await run_in_threadpool(service.prepare_fit, session, dataset_id)
    chosen = options or FitOptions()
    result, answer = await run_task(
        http, settings, "spinlab.tasks.fits:fit_dataset",
        prepared.series, chosen, prepared.example, prepared.identity(), figures,
        job_kind="refit",
    )  # fmt: skip

    def store() -> None:
        service.store_fit(session, prepared, chosen, result, created_by=principal.name)
        # Committed in this thread: the write lock is never held across a trip to the pool.
        session.commit()

    await run_in_threadpool(store)
    return Response(answer, status_code=status.HTTP_201_CREATED, media_type="application/json")


@router.get("/datasets/{dataset_id}/fits", response_model=FitList)
async def list_fits(
    request: Request, dataset_id: str, limit: Limit = MAX_PAGE, offset: Offset = 0
) -> Response:
    """The fits of a dataset, oldest first."""
    return await read_json(request, service.list_fits, dataset_id, limit, offset)


@router.get("/datasets/{dataset_id}/fits/{fit_id}", response_model=FitOut)
async def get_fit(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    dataset_id: str,
    fit_id: str,
    figures: Annotated[bool, Query(description="Include plotly figure JSON")] = False,
) -> Response | FitOut:
    """One stored fit."""
    if not figures:
        return await read_json(http, service.get_fit, dataset_id, fit_id)
    fit = await run_in_threadpool(service.require_fit, session, dataset_id, fit_id)
    identity = {k: v for k, v in service.fit_out(fit).model_dump().items() if k in _IDENTITY}
    return await compute(http, settings, "spinlab.tasks.fits:stored_fit", identity, fit.result)


_IDENTITY = ("id", "dataset_id", "created_at", "spinlab_version", "revision")


@router.get("/datasets/{dataset_id}/fits/{fit_id}/figures", response_model=FigureSet)
async def get_fit_figures(
    http: Request, session: SessionDep, settings: SettingsDep, dataset_id: str, fit_id: str
) -> Response:
    """Plotly figures of a stored fit: decay curves with the domain band, and residuals."""
    fit = await run_in_threadpool(service.require_fit, session, dataset_id, fit_id)
    return await compute(http, settings, "spinlab.tasks.fits:figures_of", fit.result)


@router.post("/fits/spin-decay", response_model=FitResultOut)
async def fit_spin_decay(
    http: Request,
    settings: SettingsDep,
    request: StatelessFitRequest,
    figures: Annotated[bool, Query(description="Include plotly figure JSON")] = False,
) -> Response:
    """Stateless spin-decay fit of intervals given in the JSON upload shape; nothing is stored."""
    return await compute(http, settings, "spinlab.tasks.fits:fit_stateless", request, figures)


#: A fit named in the body of a comparison that is not stored.
FITS_NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {
        "description": "No stored fit of one of the fit_ids (the problem names fit_ids[k])",
        "content": {PROBLEM_JSON: {"schema": {"$ref": "#/components/schemas/Problem"}}},
    }
}


@router.post("/fits/compare", response_model=FitComparisonOut, responses=FITS_NOT_FOUND)
async def compare_fits(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    request: FitComparisonRequest,
    figures: Annotated[bool, Query(description="Include plotly figure JSON")] = False,
) -> Response:
    """Two or more stored fits side by side: τ with its 95 % interval per interval (matched by
    label), and every fit's difference from the first with the uncertainty of the difference."""
    stored = await run_in_threadpool(compared_fits.load_fits, session, request.fit_ids)
    return await compute(http, settings, "spinlab.tasks.fits:compare_fits", stored, figures)
