"""Orientation regime: precession, resonances, applicability, decay laws, full equations."""

from __future__ import annotations

from spinlab.reports.html_report import render
from spinlab.schemas.orientation import (
    ApplicabilityRequest,
    DecayLawRequest,
    PrecessionRequest,
    RequiredMomentsRequest,
    ResonancesRequest,
    SimulationRequest,
)
from spinlab.services.orientation import applicability as applicability_domain
from spinlab.services.orientation import decay_law as decay_laws
from spinlab.services.orientation import precession as conical_precession
from spinlab.services.orientation import reports as orientation_reports
from spinlab.services.orientation import required_moments
from spinlab.services.orientation import simulation as full_equations
from spinlab.settings import Settings
from spinlab.tasks.answers import json_bytes


def precession(request: PrecessionRequest) -> bytes:
    return json_bytes(conical_precession.precession(request))


def resonances(request: ResonancesRequest) -> bytes:
    return json_bytes(conical_precession.find_resonances(request))


def applicability(request: ApplicabilityRequest, figures: bool) -> bytes:
    return json_bytes(applicability_domain.applicability(request, figures=figures))


def decay_law(request: DecayLawRequest, settings: Settings, figures: bool) -> bytes:
    return json_bytes(decay_laws.decay_law_result(request, settings, figures=figures))


def simulate(request: SimulationRequest, settings: Settings, figures: bool) -> bytes:
    return json_bytes(full_equations.simulation_result(request, settings, figures=figures))


def simulation_report(request: SimulationRequest, settings: Settings) -> bytes:
    return render(orientation_reports.simulation_report(request, settings)).encode()


def decay_law_report(request: DecayLawRequest, settings: Settings) -> bytes:
    return render(orientation_reports.decay_law_report(request, settings)).encode()


def required_moments_answer(request: RequiredMomentsRequest, figures: bool) -> bytes:
    return json_bytes(required_moments.required_moments(request, figures=figures))


def required_moments_report(request: RequiredMomentsRequest) -> bytes:
    return render(orientation_reports.required_moments_report(request)).encode()
