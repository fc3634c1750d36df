"""Orientation regime: conical precession, resonances, applicability domain, averaged decay
laws and the full equations of motion (§1–3 of the damping paper). Stateless: nothing is
stored."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query, Request, Response

from spinlab.api.computations import compute, worker_settings
from spinlab.api.dependencies import SettingsDep
from spinlab.schemas.orientation import (
    ApplicabilityOut,
    ApplicabilityRequest,
    DecayLawOut,
    DecayLawRequest,
    OrientationPresetOut,
    OrientationSimulationOut,
    PrecessionOut,
    PrecessionRequest,
    RequiredMomentsOut,
    RequiredMomentsRequest,
    ResonancesOut,
    ResonancesRequest,
    SimulationRequest,
)
from spinlab.services.orientation import preset as orientation_preset

router = APIRouter(prefix="/orientation", tags=["orientation"])

FiguresQuery = Annotated[bool, Query(description="Include plotly figure JSON")]


@router.get("/preset", response_model=OrientationPresetOut)
def get_preset() -> OrientationPresetOut:
    """The paper's λ and ω₀ with a flywheel damper that gives the measured τ ≈ 8.5 days."""
    return orientation_preset.preset()


@router.post("/precession", response_model=PrecessionOut)
async def precession(http: Request, settings: SettingsDep, request: PrecessionRequest) -> Response:
    """The conical precession (2.3) at a spin rate Ω: β₀, P₀ and whether it exists."""
    return await compute(http, settings, "spinlab.tasks.orientation:precession", request)


@router.post("/resonances", response_model=ResonancesOut)
async def resonances(http: Request, settings: SettingsDep, request: ResonancesRequest) -> Response:
    """Resonant spin rates Ω, conditions (2.7), or (2.6) with orbital harmonics (m_max)."""
    return await compute(http, settings, "spinlab.tasks.orientation:resonances", request)


@router.post("/applicability", response_model=ApplicabilityOut)
async def applicability(
    http: Request,
    settings: SettingsDep,
    request: ApplicabilityRequest,
    figures: FiguresQuery = False,
) -> Response:
    """Domain of the exponential decay law (4.1): above the largest resonance, cos²β₀ ≥ cos2_min."""
    task = "spinlab.tasks.orientation:applicability"
    return await compute(http, settings, task, request, figures)


@router.post("/decay-law", response_model=DecayLawOut)
async def decay_law(
    http: Request, request: DecayLawRequest, settings: SettingsDep, figures: FiguresQuery = False
) -> Response:
    """Ω(t) under the averaged evolution (2.8)/(2.9) of a fluid or flywheel damper."""
    task = "spinlab.tasks.orientation:decay_law"
    return await compute(http, settings, task, request, worker_settings(settings), figures)


@router.post("/required-moments", response_model=RequiredMomentsOut)
async def required_moments(
    http: Request,
    settings: SettingsDep,
    request: RequiredMomentsRequest,
    figures: FiguresQuery = False,
) -> Response:
    """How large an external moment would have to be, alone, to give an observed τ (§4).

    The linear moment −kω₁ (the form of the eddy-current moment) gives (4.1) with k/A = 1/τ;
    a constant moment brakes linearly, and the one that removes the same spin over the
    interval is M_c/A = −Ω₀(1 − e^(−T/τ))/T. With A given, both are also in N·m·s and N·m,
    to set beside the moments §4 estimates.
    """
    task = "spinlab.tasks.orientation:required_moments_answer"
    return await compute(http, settings, task, request, figures)


@router.post("/simulate", response_model=OrientationSimulationOut)
async def simulate(
    http: Request, request: SimulationRequest, settings: SettingsDep, figures: FiguresQuery = False
) -> Response:
    """Full equations (1.1)–(1.2) with the flywheel damper against the averaged law."""
    task = "spinlab.tasks.orientation:simulate"
    args = (request, worker_settings(settings), figures)
    return await compute(http, settings, task, *args, job_kind="satellite-simulation")
