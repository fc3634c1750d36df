"""Coaxial bodies of variable mass: simulation, design map, curves and their reports."""

from __future__ import annotations

from spinlab.reports.html_report import render
from spinlab.schemas.coaxial import CurvesRequest, DesignMapRequest, SimulateRequest
from spinlab.schemas.coaxial_errors import ApproximationErrorsRequest
from spinlab.services.coaxial import approximation_errors as coaxial_errors
from spinlab.services.coaxial import reports as coaxial_reports
from spinlab.services.coaxial import simulation as coaxial
from spinlab.settings import Settings
from spinlab.tasks.answers import json_bytes


def simulate(request: SimulateRequest, settings: Settings, figures: bool) -> bytes:
    return json_bytes(coaxial.simulate(request, settings, figures=figures))


def design_map(request: DesignMapRequest, settings: Settings, figures: bool) -> bytes:
    return json_bytes(coaxial.design_map(request, settings, figures=figures))


def curves(request: CurvesRequest, settings: Settings, figures: bool) -> bytes:
    return json_bytes(coaxial.curves(request, settings, figures=figures))


def simulation_report(request: SimulateRequest, settings: Settings) -> bytes:
    return render(coaxial_reports.simulation_report(request, settings)).encode()


def design_map_report(request: DesignMapRequest, settings: Settings) -> bytes:
    return render(coaxial_reports.design_map_report(request, settings)).encode()


def approximation_errors(
    request: ApproximationErrorsRequest, settings: Settings, figures: bool
) -> bytes:
    return json_bytes(
        coaxial_errors.approximation_errors(request, settings, figures_wanted=figures)
    )


def approximation_errors_report(request: ApproximationErrorsRequest, settings: Settings) -> bytes:
    return render(coaxial_errors.report(request, settings)).encode()
