"""Coaxial bodies of variable mass: one simulation, the Fig. 3 design map, Fig. 4 curves."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Query, Request, Response

from spinlab.api.computations import compute, worker_settings
from spinlab.api.dependencies import SettingsDep
from spinlab.api.problems import PROBLEM_RESPONSES
from spinlab.schemas.coaxial import (
    CurvesOut,
    CurvesRequest,
    DesignMapOut,
    DesignMapRequest,
    PresetOut,
    SimulateRequest,
    SimulationOut,
)
from spinlab.schemas.coaxial_errors import ApproximationErrorScanOut, ApproximationErrorsRequest
from spinlab.services.coaxial import preset as coaxial_preset

router = APIRouter(prefix="/coaxial", tags=["coaxial"])

FiguresQuery = Annotated[bool, Query(description="Include plotly figure JSON")]


@router.post("/simulate", response_model=SimulationOut, responses=PROBLEM_RESPONSES)
async def simulate(
    http: Request,
    settings: SettingsDep,
    request: Annotated[SimulateRequest, Body()],
    figures: FiguresQuery = False,
) -> Response:
    """Full equations (2.14)–(2.15) of one design point beside the approximations (3.10), (4.4)."""
    task = "spinlab.tasks.coaxial:simulate"
    return await compute(http, settings, task, request, worker_settings(settings), figures)


@router.post("/design-map", response_model=DesignMapOut, responses=PROBLEM_RESPONSES)
async def design_map(
    http: Request,
    settings: SettingsDep,
    request: Annotated[DesignMapRequest, Body()],
    figures: FiguresQuery = False,
) -> Response:
    """The Fig. 3 map over {Δ_A, Δ_C} (at most 64 × 64 cells), line (4.10), ranked candidates."""
    task = "spinlab.tasks.coaxial:design_map"
    args = (request, worker_settings(settings), figures)
    return await compute(http, settings, task, *args, job_kind="design-map")


@router.post("/curves", response_model=CurvesOut, responses=PROBLEM_RESPONSES)
async def curves(
    http: Request,
    settings: SettingsDep,
    request: Annotated[CurvesRequest, Body()],
    figures: FiguresQuery = False,
) -> Response:
    """θ(t) of chosen design points (Fig. 4): full equations with the approximations."""
    task = "spinlab.tasks.coaxial:curves"
    return await compute(http, settings, task, request, worker_settings(settings), figures)


@router.post(
    "/approximation-errors", response_model=ApproximationErrorScanOut, responses=PROBLEM_RESPONSES
)
async def approximation_errors(
    http: Request,
    settings: SettingsDep,
    request: Annotated[ApproximationErrorsRequest, Body()],
    figures: FiguresQuery = False,
) -> Response:
    """Where the closed forms hold: their errors against the full equations along |G| or μ.

    One full integration of (2.14)–(2.15) per value of the family's parameter; each closed
    form's relative error, the law error ≈ floor + C·x^p fitted to it, and the exponent the
    theory predicts. At most 64 values, and a bound on their summed nutation periods.
    """
    task = "spinlab.tasks.coaxial:approximation_errors"
    return await compute(http, settings, task, request, worker_settings(settings), figures)


@router.get("/preset", response_model=PresetOut)
def preset() -> PresetOut:
    """The §4 example of the coaxial paper and seven illustrative candidate points."""
    return coaxial_preset.preset()
