"""The conical precession (2.3) and its resonances (2.6)/(2.7), as requests in deg/s."""

from __future__ import annotations

import math

from spinlab import units
from spinlab.limits import require_at_most, time_budget_remaining
from spinlab.physics.conical_precession import (
    beta0_rad,
    existence_limit_rad_s,
    p0_rad_s,
    precession_exists,
)
from spinlab.physics.resonances import MAX_HARMONIC, resonances
from spinlab.schemas.orientation import (
    PrecessionOut,
    PrecessionRequest,
    ResonancesOut,
    ResonancesRequest,
)
from spinlab.services.orientation.applicability import domain_of, resonance_json
from spinlab.services.orientation.field_errors import api_fields, guarded
from spinlab.services.orientation.inputs import check_satellite, deg

#: Seconds per harmonic pair (l, m) of the conditions (2.6), priced against the time budget:
#: three times the 0.34 ms one quartic with its root polishing takes on a 2-core machine.
SECONDS_PER_HARMONIC_PAIR = 1e-3


@guarded
def precession(request: PrecessionRequest) -> PrecessionOut:
    """The conical precession (2.3) at the requested Ω, or ``exists: false`` beyond it."""
    check_satellite(request)
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    omega = units.deg_s_to_rad_s(request.omega_deg_s)
    with api_fields():
        exists = precession_exists(request.lam, omega0, omega)
        limit = existence_limit_rad_s(request.lam, omega0)
        p0 = p0_rad_s(request.lam, omega)
        beta0 = beta0_rad(request.lam, omega0, omega) if exists else None
    domain = domain_of(request.lam, omega0)
    return PrecessionOut(
        exists=exists,
        omega_deg_s=request.omega_deg_s,
        omega_over_omega0=omega / omega0,
        beta0_deg=None if beta0 is None else deg(beta0),
        cos2_beta0=None if beta0 is None else math.cos(beta0) ** 2,
        p0_deg_s=deg(p0),
        transverse_rate_deg_s=None if beta0 is None else deg(omega0 * math.cos(beta0)),
        existence_limit_deg_s=deg(limit),
        in_applicability_domain=exists and domain.contains(omega),
    )


@guarded
def find_resonances(request: ResonancesRequest) -> ResonancesOut:
    """Resonant Ω of (2.7), or of (2.6) when ``m_max`` is given, with β₀(Ω) kept exactly."""
    check_satellite(request)
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    orders = (request.l_max, request.m_max if request.m_max is not None else -1)
    if all(0 <= order <= MAX_HARMONIC for order in orders):
        # (2.6) solves one quartic per pair (l, m): price the table against the time budget.
        pairs = (2 * orders[0] + 1) * (orders[1] + 1)
        require_at_most(
            "sync_time_budget_s",
            pairs * SECONDS_PER_HARMONIC_PAIR,
            max(time_budget_remaining(), 0.0),
            what="The estimated time for the (l, m) harmonics",
            field="m_max",
            unit="s",
        )
    with api_fields():
        found = resonances(request.lam, omega0, l_max=request.l_max, m_max=request.m_max)
    return ResonancesOut.model_validate(
        {
            "condition": "(2.7)" if request.m_max is None else "(2.6)",
            "resonances": [resonance_json(r) for r in found],
        }
    )
