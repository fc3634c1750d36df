"""Orientation regime: conical precession, resonances, applicability domain, averaged decay
laws and the full equations of motion (§1–3 of the damping paper). Stateless: nothing is
stored."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from spinlab.api.dependencies import SettingsDep
from spinlab.api.schemas.orientation import (
    ApplicabilityOut,
    ApplicabilityRequest,
    DecayLawOut,
    DecayLawRequest,
    OrientationPresetOut,
    OrientationSimulationOut,
    PrecessionOut,
    PrecessionRequest,
    ResonancesOut,
    ResonancesRequest,
    SimulationRequest,
)
from spinlab.services import orientation as service

router = APIRouter(prefix="/orientation", tags=["orientation"])

FiguresQuery = Annotated[bool, Query(description="Include plotly figure JSON")]


@router.get("/preset", response_model=OrientationPresetOut)
def get_preset() -> OrientationPresetOut:
    """The paper's λ and ω₀ with a flywheel damper that gives the measured τ ≈ 8.5 days."""
    return service.preset()


@router.post("/precession", response_model=PrecessionOut)
def precession(request: PrecessionRequest) -> PrecessionOut:
    """The conical precession (2.3) at a spin rate Ω: β₀, P₀ and whether it exists."""
    return service.precession(request)


@router.post("/resonances", response_model=ResonancesOut)
def resonances(request: ResonancesRequest) -> ResonancesOut:
    """Resonant spin rates Ω, conditions (2.7), or (2.6) with orbital harmonics (m_max)."""
    return service.find_resonances(request)


@router.post("/applicability", response_model=ApplicabilityOut)
def applicability(request: ApplicabilityRequest, figures: FiguresQuery = False) -> ApplicabilityOut:
    """Domain of the exponential decay law (4.1): above the largest resonance, cos²β₀ ≥ cos2_min."""
    return service.applicability(request, figures=figures)


@router.post("/decay-law", response_model=DecayLawOut)
def decay_law(
    request: DecayLawRequest, settings: SettingsDep, figures: FiguresQuery = False
) -> DecayLawOut:
    """Ω(t) under the averaged evolution (2.8)/(2.9) of a fluid or flywheel damper."""
    return service.decay_law_result(request, settings, figures=figures)


@router.post("/simulate", response_model=OrientationSimulationOut)
def simulate(
    request: SimulationRequest, settings: SettingsDep, figures: FiguresQuery = False
) -> OrientationSimulationOut:
    """Full equations (1.1)–(1.2) with the flywheel damper against the averaged law."""
    return service.simulation_result(request, settings, figures=figures)
