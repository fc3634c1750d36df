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
from spinlab.services.orientation import decay_law as orientation
from spinlab.services.orientation import reports as orientation_reports
from spinlab.services.orientation import required_moments
from spinlab.settings import Settings
from spinlab.tasks.answers import json_bytes


def precession(request: PrecessionRequest) -> bytes:
    return json_bytes(orientation.precession(request))


def resonances(request: ResonancesRequest) -> bytes:
    return json_bytes(orientation.find_resonances(request))


def applicability(request: ApplicabilityRequest, figures: bool) -> bytes:
    return json_bytes(orientation.applicability(request, figures=figures))


def decay_law(request: DecayLawRequest, settings: Settings, figures: bool) -> bytes:
    return json_bytes(orientation.decay_law_result(request, settings, figures=figures))


def simulate(request: SimulationRequest, settings: Settings, figures: bool) -> bytes:
    return json_bytes(orientation.simulation_result(request, settings, figures=figures))


def simulation_report(request: SimulationRequest, settings: Settings) -> bytes:
    return render(orientation_reports.simulation_report(request, settings)).encode()


def decay_law_report(request: DecayLawRequest, settings: Settings) -> bytes:
    return render(orientation_reports.decay_law_report(request, settings)).encode()


def required_moments_answer(request: RequiredMomentsRequest, figures: bool) -> bytes:
    return json_bytes(required_moments.required_moments(request, figures=figures))


def required_moments_report(request: RequiredMomentsRequest) -> bytes:
    return render(orientation_reports.required_moments_report(request)).encode()
