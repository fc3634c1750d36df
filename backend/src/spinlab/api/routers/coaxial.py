"""Coaxial bodies of variable mass: one simulation, the Fig. 3 design map, Fig. 4 curves."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Query

from spinlab.api.dependencies import SettingsDep
from spinlab.api.problems import PROBLEM_RESPONSES
from spinlab.api.schemas.coaxial import (
    CurvesOut,
    CurvesRequest,
    DesignMapOut,
    DesignMapRequest,
    PresetOut,
    SimulateRequest,
    SimulationOut,
)
from spinlab.services import coaxial as service

router = APIRouter(prefix="/coaxial", tags=["coaxial"])

FiguresQuery = Annotated[bool, Query(description="Include plotly figure JSON")]


@router.post("/simulate", response_model=SimulationOut, responses=PROBLEM_RESPONSES)
def simulate(
    settings: SettingsDep,
    request: Annotated[SimulateRequest, Body()],
    figures: FiguresQuery = False,
) -> SimulationOut:
    """Full equations (2.14)–(2.15) of one design point beside the approximations (3.10), (4.4)."""
    return service.simulate(request, settings, figures=figures)


@router.post("/design-map", response_model=DesignMapOut, responses=PROBLEM_RESPONSES)
def design_map(
    settings: SettingsDep,
    request: Annotated[DesignMapRequest, Body()],
    figures: FiguresQuery = False,
) -> DesignMapOut:
    """The Fig. 3 map over {Δ_A, Δ_C} (at most 64 × 64 cells), line (4.10), ranked candidates."""
    return service.design_map(request, settings, figures=figures)


@router.post("/curves", response_model=CurvesOut, responses=PROBLEM_RESPONSES)
def curves(
    settings: SettingsDep,
    request: Annotated[CurvesRequest, Body()],
    figures: FiguresQuery = False,
) -> CurvesOut:
    """θ(t) of chosen design points (Fig. 4): full equations with the approximations."""
    return service.curves(request, settings, figures=figures)


@router.get("/preset", response_model=PresetOut)
def preset() -> PresetOut:
    """The §4 example of the coaxial paper and seven illustrative candidate points."""
    return service.preset()
