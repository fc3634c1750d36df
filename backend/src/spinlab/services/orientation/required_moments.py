"""§4's order-of-magnitude check: how large an external moment would have to be, alone, to
give the observed decay time τ — the linear dissipative one (−kω₁, the form of the
eddy-current moment) and the constant one — and how far the constant one's straight line
strays from the exponential it would replace over the interval."""

from __future__ import annotations

import math

import numpy as np

from spinlab import units
from spinlab.errors import ParameterError
from spinlab.figures.orientation import required_moments_figure
from spinlab.physics.external_moments import (
    constant_moment_largest_gap,
    required_external_moments,
)
from spinlab.schemas.orientation import RequiredMomentsOut, RequiredMomentsRequest
from spinlab.services.orientation.field_errors import api_fields

# Ω(t) of the figure: enough points that the exponential's curvature reads smooth.
FIGURE_SAMPLES = 201


def required_moments(
    request: RequiredMomentsRequest, *, figures: bool = False
) -> RequiredMomentsOut:
    """The linear and the constant moment that would each, alone, give τ over the interval."""
    if request.omega_initial_deg_s == 0.0:
        raise ParameterError(
            "omega_initial_deg_s: Ω₀ = 0 has nothing to brake", field="omega_initial_deg_s"
        )
    tau_s = units.days_to_s(request.tau_days)
    omega_initial = request.omega_initial_deg_s * units.DEG
    interval_s = units.days_to_s(request.interval_days)
    with api_fields():
        req = required_external_moments(tau_s, omega_initial, interval_s, request.a_kg_m2)
        gap_rad_s, gap_at_s = constant_moment_largest_gap(tau_s, omega_initial, interval_s)
    out = RequiredMomentsOut(
        tau_days=request.tau_days,
        omega_initial_deg_s=request.omega_initial_deg_s,
        interval_days=request.interval_days,
        linear_per_day=req.linear_over_a_per_s * units.DAY,
        constant_deg_s_per_day=req.constant_over_a_rad_s2 / units.DEG * units.DAY,
        linear_n_m_s=req.linear_n_m_s,
        constant_n_m=req.constant_n_m,
        constant_largest_gap_deg_s=gap_rad_s / units.DEG,
        constant_largest_gap_at_days=units.s_to_days(gap_at_s),
    )
    if figures:
        out.figures = {"omega": omega_figure(out)}
    return out


def omega_figure(out: RequiredMomentsOut) -> dict[str, object]:
    """Ω(t) over the interval: the observed exponential (4.2), which the linear moment alone
    reproduces exactly, and the constant moment's line with the same end points."""
    t = np.linspace(0.0, out.interval_days, FIGURE_SAMPLES)
    exponential = out.omega_initial_deg_s * np.exp(-t / out.tau_days)
    line = out.omega_initial_deg_s + out.constant_deg_s_per_day * t
    at = out.constant_largest_gap_at_days
    return required_moments_figure(
        t.tolist(),
        exponential.tolist(),
        line.tolist(),
        gap_at_days=at,
        gap_between_deg_s=(
            out.omega_initial_deg_s * math.exp(-at / out.tau_days),
            out.omega_initial_deg_s + out.constant_deg_s_per_day * at,
        ),
        tau_days=out.tau_days,
    )
