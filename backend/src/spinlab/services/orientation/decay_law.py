"""The averaged decay laws as a request: Ω(t) under the exact average (2.8) or the closed forms
(3.1)/(3.4), with an external moment (2.9), the flywheel's or the fluid's coefficients, the
synchronous limit and the applicability domain, in API units.

Below the largest resonance of (2.7) the exact average is integrated between and through the
resonances (:mod:`spinlab.services.orientation.evolution`).
"""

from __future__ import annotations

from typing import Any, cast

import numpy as np

from spinlab import units
from spinlab.errors import ComputationFailed, ParameterError
from spinlab.figures import orientation as orientation_figures
from spinlab.json_numbers import series_json
from spinlab.limits import require_at_most
from spinlab.physics.averaged_decay import decay_law, fluid_alpha_per_s, flywheel_coefficients
from spinlab.physics.dampers import FluidDamper, FlywheelDamper
from spinlab.physics.external_moments import fluid_with_moment_closed_form
from spinlab.schemas.orientation import DecayLawOut, DecayLawRequest
from spinlab.services.orientation.applicability import (
    applicability_json,
    domain_of,
    domain_warnings,
)
from spinlab.services.orientation.dampers import damper_from
from spinlab.services.orientation.evolution import (
    evolution_series,
    evolution_warnings,
    moment_from,
    needs_evolution,
    tau_local,
)
from spinlab.services.orientation.field_errors import api_fields, guarded
from spinlab.services.orientation.inputs import (
    checked_inputs,
    days,
    finite_series_json,
    synchronous_limit_days,
)
from spinlab.settings import Settings


@guarded
def compute_decay_law(request: DecayLawRequest, settings: Settings) -> dict[str, Any]:
    """Ω(t) under the requested averaged law; the result as JSON types in API units."""
    require_at_most(
        "max_sync_samples",
        request.n_points,
        settings.max_sync_samples,
        what="The number of output points",
        field="n_points",
    )
    damper = damper_from(request.damper)
    # The exact average (2.8) is integrated between and through the resonances; the closed
    # forms (3.1)/(3.4) know nothing of them and keep the synchronous limit.
    through = request.law == "exact-average"
    moment = moment_from(request.external_moment)
    if not moment.is_zero and not through and isinstance(damper, FlywheelDamper):
        raise ParameterError(
            "external_moment: the flywheel's closed form (3.4) has no term for an external "
            'moment; use law "exact-average", which integrates (2.9) with it',
            field="external_moment",
        )
    lam, omega0, omega_initial, duration = checked_inputs(
        request, damper, through_resonances=through or not moment.is_zero
    )
    t = np.linspace(0.0, duration, request.n_points)
    domain = domain_of(lam, omega0)
    applicability = applicability_json(domain, omega0)
    evolution: dict[str, Any] | None = None
    moment_notes: list[str] = []
    if not moment.is_zero and not through:
        # The fluid damper's closed form (3.1) with the moment: Ω_∞ + (Ω₀ − Ω_∞)e^(−(εα+K)t).
        fluid_damper = cast(FluidDamper, damper)
        with api_fields():
            omega_rad_s = fluid_with_moment_closed_form(
                lam, omega0, fluid_damper, moment, omega_initial, t
            )
        series: dict[str, Any] = {
            "t_days": finite_series_json(t, units.DAY),
            "omega_deg_s": finite_series_json(omega_rad_s, units.DEG),
            "tau_days_local": tau_local(lam, omega0, damper, omega_rad_s, moment, False),
        }
        message = "closed form (3.1) with the external moment"
        omega_series = omega_rad_s
        largest = max((r.omega_rad_s for r in domain.resonances), default=0.0)
        if np.any(np.abs(omega_rad_s) <= largest):
            moment_notes.append(
                "|Ω| falls below the largest resonance of (2.7), which the closed form does not "
                'know: the exact average (law "exact-average") integrates across them.'
            )
    elif through and (
        not moment.is_zero or needs_evolution(lam, omega0, damper, omega_initial, duration)
    ):
        evo, series = evolution_series(lam, omega0, damper, omega_initial, t, moment)
        if not evo.success:
            raise ComputationFailed(
                f"The integration of the averaged law did not succeed: {evo.message}",
                field="law",
            )
        evolution = series.pop("evolution")
        message = evo.message
        omega_series = np.asarray(series["omega_deg_s"]) * units.DEG
    else:
        with api_fields():
            law = decay_law(lam, omega0, damper, omega_initial, t, law=request.law)
        if not law.success:
            raise ComputationFailed(
                f"The integration of the averaged law did not succeed: {law.message}",
                field="law",
            )
        series = {
            "t_days": finite_series_json(t, units.DAY),
            "omega_deg_s": finite_series_json(law.omega_rad_s, units.DEG),
            "tau_days_local": series_json(law.tau_local_s, units.DAY),
        }
        message = law.message
        omega_series = law.omega_rad_s
    flywheel: dict[str, Any] | None = None
    fluid: dict[str, Any] | None = None
    if isinstance(damper, FlywheelDamper):
        coef = flywheel_coefficients(lam, omega0, damper)
        exponential = (
            coef.b**2 / (coef.eps * coef.a)
            if damper.kappa2_per_s2 == 0.0 and coef.eps * coef.a > 0.0
            else None
        )
        flywheel = {
            "a_per_s3": coef.a,
            "b_per_s": coef.b,
            "c_per_s": coef.c,
            "j_over_a": coef.eps,
            "tau_exponential_days": days(exponential),
        }
    else:
        eps_alpha = fluid_alpha_per_s(lam, omega0, damper)
        fluid = {
            "eps_alpha_per_s": eps_alpha,
            "tau_days": days(1.0 / eps_alpha) if eps_alpha > 0.0 else None,
        }
    return {
        "law": request.law,
        "damper_type": request.damper.type,
        **series,
        "synchronous_limit_days": synchronous_limit_days(lam, omega0, damper, omega_initial),
        "flywheel": flywheel,
        "fluid": fluid,
        "applicability": applicability,
        "success": True,
        "message": message,
        "evolution": evolution,
        "warnings": domain_warnings(domain, omega_series)
        + ([] if evolution is None else evolution_warnings(evolution))
        + moment_notes,
    }


def decay_law_figures(request: DecayLawRequest, result: dict[str, Any]) -> dict[str, Any]:
    return {
        "decay": orientation_figures.decay_law_figure(result),
        "beta0": orientation_figures.beta0_figure(
            request.lam,
            request.omega0_deg_s,
            result["applicability"],
            omega_mark_deg_s=request.omega_initial_deg_s,
        ),
    }


def decay_law_result(
    request: DecayLawRequest, settings: Settings, *, figures: bool = False
) -> DecayLawOut:
    result = compute_decay_law(request, settings)
    if figures:
        result["figures"] = decay_law_figures(request, result)
    return DecayLawOut.model_validate(result)
