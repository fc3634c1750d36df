"""The applicability domain of the exponential law (4.1): the route, and the domain with its
resonances as JSON and the warnings of an answer that depends on it."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from spinlab import units
from spinlab.figures import orientation as orientation_figures
from spinlab.physics.applicability import ApplicabilityDomain, applicability_domain
from spinlab.physics.resonances import Resonance
from spinlab.schemas.orientation import ApplicabilityOut, ApplicabilityRequest
from spinlab.services.orientation.field_errors import api_fields, guarded
from spinlab.services.orientation.inputs import check_satellite, deg


def domain_of(
    lam: float, omega0: float, cos2_min: float = 0.99, l_max: int = 8
) -> ApplicabilityDomain:
    with api_fields():
        return applicability_domain(lam, omega0, cos2_min=cos2_min, l_max=l_max)


def resonance_json(r: Resonance) -> dict[str, Any]:
    return {
        "l": r.l,
        "m": r.m,
        "omega_deg_s": deg(r.omega_rad_s),
        "omega_over_omega0": r.omega_over_omega0,
        "p0_deg_s": deg(r.p0_rad_s),
        "beta0_deg": deg(r.beta0_rad),
        "condition": r.condition,
        "kind": r.kind,
    }


def domain_warnings(
    domain: ApplicabilityDomain, omega_rad_s: NDArray[np.float64] | None = None
) -> list[str]:
    """What an answer that depends on the applicability domain must say about it: that it is
    empty, when no spin rate satisfies both of its conditions, or else that the run
    ``omega_rad_s`` (if given) starts or ends outside it."""
    if not domain.is_empty:
        if omega_rad_s is None or omega_rad_s.size == 0:
            return []
        start, end = abs(float(omega_rad_s[0])), abs(float(omega_rad_s[-1]))
        if domain.contains(start) and domain.contains(end):
            return []
        return [
            f"Ω leaves the applicability domain {deg(domain.omega_min_rad_s):.3f} ≤ |Ω| ≤ "
            f"{deg(domain.omega_max_rad_s):.3f} deg/s of the exponential law (4.1) during the "
            "run."
        ]
    return [
        "The applicability domain of the exponential decay law (4.1) is empty for these λ and "
        f"ω₀: its lower bound {deg(domain.omega_min_rad_s):.4g} deg/s "
        f"({domain.limited_by_min}) lies above its upper bound "
        f"{deg(domain.omega_max_rad_s):.4g} deg/s ({domain.limited_by_max}), so at no spin rate "
        "does Ω decay exponentially, and a τ of (4.2) describes nothing here."
    ]


def applicability_json(domain: ApplicabilityDomain, omega0: float) -> dict[str, Any]:
    return {
        "omega_min_deg_s": deg(domain.omega_min_rad_s),
        "omega_max_deg_s": deg(domain.omega_max_rad_s),
        "omega_min_over_omega0": domain.omega_min_rad_s / omega0,
        "omega_max_over_omega0": domain.omega_max_rad_s / omega0,
        "limited_by": {"min": domain.limited_by_min, "max": domain.limited_by_max},
        "is_empty": domain.is_empty,
        "cos2_min": domain.cos2_min,
        "existence_limit_deg_s": deg(domain.omega_existence_rad_s),
        "p0_at_min_deg_s": deg(domain.p0_at_min_rad_s),
        "resonances": [resonance_json(r) for r in domain.resonances],
        "warnings": domain_warnings(domain),
        "figures": None,
    }


@guarded
def applicability(request: ApplicabilityRequest, *, figures: bool = False) -> ApplicabilityOut:
    """The domain of the exponential law (4.1), with β₀(Ω) and the resonances on request."""
    check_satellite(request)
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    domain = domain_of(request.lam, omega0, cos2_min=request.cos2_min, l_max=request.l_max)
    result = applicability_json(domain, omega0)
    if figures:
        result["figures"] = {
            "beta0": orientation_figures.beta0_figure(
                request.lam, request.omega0_deg_s, result, omega_mark_deg_s=None
            )
        }
    return ApplicabilityOut.model_validate(result)
