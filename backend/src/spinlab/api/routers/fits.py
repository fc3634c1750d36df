"""Spin-decay fits: stored per dataset, and stateless for other tools."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Query, status

from spinlab.api.dependencies import SessionDep
from spinlab.api.schemas.fits import (
    FigureSet,
    FitList,
    FitOptions,
    FitOut,
    FitResultOut,
    StatelessFitRequest,
)
from spinlab.auth.guard import PrincipalDep
from spinlab.services import fits as service

router = APIRouter(tags=["fits"])


@router.post(
    "/datasets/{dataset_id}/fits",
    status_code=status.HTTP_201_CREATED,
    response_model=FitOut,
)
def create_fit(
    session: SessionDep,
    principal: PrincipalDep,
    dataset_id: str,
    options: Annotated[FitOptions | None, Body()] = None,
    figures: Annotated[bool, Query(description="Include plotly figure JSON")] = False,
) -> FitOut:
    """Fit Ω(t)=Ω₀·exp(−(t−t₀)/τ) (4.2) to every interval of a dataset and store the fit."""
    return service.create_fit(
        session, dataset_id, options or FitOptions(), figures=figures, created_by=principal.name
    )


@router.get("/datasets/{dataset_id}/fits", response_model=FitList)
def list_fits(session: SessionDep, dataset_id: str) -> FitList:
    """The fits of a dataset, oldest first."""
    return service.list_fits(session, dataset_id)


@router.get("/datasets/{dataset_id}/fits/{fit_id}", response_model=FitOut)
def get_fit(
    session: SessionDep,
    dataset_id: str,
    fit_id: str,
    figures: Annotated[bool, Query(description="Include plotly figure JSON")] = False,
) -> FitOut:
    """One stored fit."""
    return service.get_fit(session, dataset_id, fit_id, figures=figures)


@router.get("/datasets/{dataset_id}/fits/{fit_id}/figures", response_model=FigureSet)
def get_fit_figures(session: SessionDep, dataset_id: str, fit_id: str) -> FigureSet:
    """Plotly figures of a stored fit: decay curves with the domain band, and residuals."""
    return service.fit_figures(session, dataset_id, fit_id)


@router.post("/fits/spin-decay", response_model=FitResultOut)
def fit_spin_decay(
    request: StatelessFitRequest,
    figures: Annotated[bool, Query(description="Include plotly figure JSON")] = False,
) -> FitResultOut:
    """Stateless spin-decay fit of intervals given in the JSON upload shape; nothing is stored."""
    return service.fit_stateless(request, figures=figures)
