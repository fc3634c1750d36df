"""The refit of a watched dataset's current interval and the forecast of its next spin-up.

Runs in a worker. The current (last) free-motion interval is fitted with (4.2) as
``POST /datasets/{id}/fits`` fits it; the forecast then follows the re-spin planner's model
(:mod:`spinlab.fitting.respin_plan`): samples of (Ω₀, τ) from the fit's covariance
(:func:`~spinlab.fitting.decay_forecast.decay_parameter_samples`), the rate at the last
measurement of each sample, Ω_j = Ω₀ⱼ·exp(−t_last/τⱼ), and the time after it at which |Ω|
reaches the threshold, T_j = τⱼ·ln(|Ω_j|/Ω_thr). The re-spin is due at the (1 − confidence)
quantile of T (:func:`~spinlab.fitting.respin_plan.plan_respins`' first spin-up: |Ω| is still
above the threshold then with the stated confidence), and the prediction interval of the
crossing is the central ``confidence`` interval of T.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from spinlab import units
from spinlab.errors import InputError
from spinlab.fitting.decay_forecast import decay_parameter_samples
from spinlab.fitting.respin_plan import TAU_COMMON, plan_respins
from spinlab.fitting.spin_decay import fit_interval
from spinlab.json_numbers import finite_or_none
from spinlab.physics.applicability import ApplicabilityDomain, applicability_domain
from spinlab.schemas.fits import FitOptions
from spinlab.services.spin_decay.fit_series import SeriesInput

#: Monte Carlo samples of (Ω₀, τ): the 2.5 % quantile then rests on 500 of them.
N_SAMPLES = 20_000
#: Fixed, so that a refit of the same points gives the same forecast.
SEED = 15


def respin_threshold(options: FitOptions) -> tuple[ApplicabilityDomain, float]:
    """The applicability domain (4.1) of the options and the re-spin threshold, rad/s: the
    options' own, or the domain's lower bound; :class:`InputError` if neither exists."""
    omega0 = units.deg_s_to_rad_s(options.omega0_deg_s)
    domain = applicability_domain(options.lam, omega0)
    if domain.is_empty and options.threshold_deg_s is None:
        raise InputError(
            "The applicability domain of the exponential law is empty for these λ and ω₀: "
            "give the re-spin threshold (deg/s).",
            field="lambda",
        )
    threshold = (
        units.deg_s_to_rad_s(options.threshold_deg_s)
        if options.threshold_deg_s is not None
        else domain.omega_min_rad_s
    )
    return domain, threshold


def refit_current_interval(
    series: SeriesInput, options: FitOptions, confidence: float, horizon_days: float
) -> dict[str, Any]:
    """Fit the interval and forecast when |Ω| reaches the threshold; times in s after the
    interval's first sample unless a field says otherwise, rates in deg/s, τ in days."""
    domain, threshold = respin_threshold(options)
    sigma = units.deg_s_to_rad_s(options.sigma_deg_s) if options.sigma_deg_s else None
    t_last = float(series.t_s[-1])
    out: dict[str, Any] = {
        "threshold_deg_s": threshold / units.DEG,
        "confidence": confidence,
        "horizon_days": horizon_days,
        "n_points": int(series.t_s.size),
        "t_last_days": t_last / units.DAY,
        "omega1_measured_deg_s": float(series.omega_rad_s[-1]) / units.DEG,
        "tau_days": None,
        "tau_ci95_days": [None, None],
        "omega0_deg_s": None,
        "omega1_deg_s": None,
        "sigma_deg_s": None,
        "respin_due_after_last_days": None,
        "respin_interval_after_last_days": [None, None],
        "respin_median_after_last_days": None,
        "n_spinups_in_horizon": None,
        "warnings": [],
    }
    warnings: list[str] = out["warnings"]
    try:
        fit = fit_interval(
            series.t_s,
            series.omega_rad_s,
            sigma_rad_s=sigma,
            domain_rad_s=(domain.omega_min_rad_s, domain.omega_max_rad_s),
            threshold_rad_s=threshold,
        )
    except (ValueError, RuntimeError) as exc:
        warnings.append(f"the current interval cannot be fitted: {exc}")
        return out
    warnings.extend(fit.warnings)
    lo, hi = fit.tau_ci95_s
    out.update(
        tau_days=finite_or_none(fit.tau_s, units.DAY),
        tau_ci95_days=[finite_or_none(lo, units.DAY), finite_or_none(hi, units.DAY)],
        omega0_deg_s=finite_or_none(fit.omega0_rad_s, units.DEG),
        sigma_deg_s=finite_or_none(fit.sigma_rad_s, units.DEG),
    )
    if math.isfinite(fit.tau_s) and fit.tau_s > 0.0:
        out["omega1_deg_s"] = fit.omega0_rad_s * math.exp(-t_last / fit.tau_s) / units.DEG
    if fit.covariance is None or not (math.isfinite(fit.tau_s) and fit.tau_s > 0.0):
        warnings.append("no forecast: the fit gives τ without an uncertainty to sample")
        return out
    try:
        omega0_j, tau_j = decay_parameter_samples(
            fit.omega0_rad_s, fit.tau_s, fit.covariance, N_SAMPLES, seed=SEED
        )
    except ValueError as exc:
        warnings.append(f"no forecast: {exc}")
        return out
    rate_now = np.abs(omega0_j * np.exp(-t_last / tau_j))
    margin = np.log(np.maximum(rate_now, threshold) / threshold)
    crossing = tau_j * margin
    level = 1.0 - confidence
    restored = domain.omega_max_rad_s
    if threshold < restored:
        plan = plan_respins(
            tau_j,
            rate_now,
            (threshold, restored),
            restored,
            units.days_to_s(horizon_days),
            confidence=confidence,
            tau_model=TAU_COMMON,
            seed=SEED,
            n_forecast=2,
        )
        due = plan.first_spinup_s
        out["n_spinups_in_horizon"] = plan.n_spinups
    else:
        # a threshold at or above the domain's top leaves no rate to re-spin to: the due time
        # is the same quantile without the plan of later spin-ups
        due = max(0.0, float(np.quantile(crossing, level, method="lower")))
        warnings.append("the threshold is not below the domain's upper bound: no re-spin plan")
    band = np.quantile(crossing, [0.5 * level, 0.5, 1.0 - 0.5 * level])
    out.update(
        respin_due_after_last_days=due / units.DAY,
        respin_interval_after_last_days=[float(band[0]) / units.DAY, float(band[2]) / units.DAY],
        respin_median_after_last_days=float(band[1]) / units.DAY,
    )
    return out
