"""The re-spin planner as a use case: τ from a stored fit or given, the domain, the plan.

Runs in a worker (:mod:`spinlab.tasks.planning`); the route reads the stored fit beforehand
and passes its result. The plan itself is :func:`spinlab.fitting.respin_plan.plan_respins`;
this module resolves its inputs in API units (deg/s, days, dates), bounds its cost before it
starts, and converts the answer.
"""

from __future__ import annotations

import math
from datetime import UTC, datetime, timedelta
from typing import Any

import numpy as np

from spinlab import units
from spinlab.errors import InputError
from spinlab.figures.respin import forecast_figure
from spinlab.fitting.decay_forecast import tau_samples
from spinlab.fitting.respin_plan import plan_respins
from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.applicability import applicability_domain
from spinlab.schemas.planning import (
    RespinEventOut,
    RespinForecastOut,
    RespinPlanOut,
    RespinPlanRequest,
)
from spinlab.services.spin_decay.respin_limits import MAX_SYNC_SAMPLE_STEPS, over_limit, pre_check

#: λ and ω₀ of the paper, when neither a fit nor the request gives them (FitOptions' defaults).
DEFAULT_LAMBDA = 0.056
DEFAULT_OMEGA0_DEG_S = 0.067

_FIELDS = {
    "tau_mean_s": "tau_mean_days",
    "tau_std_s": "tau_std_days",
    "omega_now_rad_s": "omega_now_deg_s",
    "domain_rad_s": "domain_deg_s",
    "omega_restored_rad_s": "omega_restored_deg_s",
    "horizon_s": "horizon_days",
    "n_samples": "n_samples",
    "confidence": "confidence",
    "n_forecast": "n_forecast",
}


def _utc(value: datetime) -> datetime:
    return value if value.tzinfo is not None else value.replace(tzinfo=UTC)


def _parse_date(value: Any) -> datetime | None:
    if value is None:
        return None
    if isinstance(value, datetime):
        return _utc(value)
    return _utc(datetime.fromisoformat(str(value)))


class _Inputs:
    """The plan's inputs resolved from the request and the stored fit, in API units."""

    def __init__(self, request: RespinPlanRequest, fit: dict[str, Any] | None) -> None:
        explicit = request.tau_mean_days is not None or request.tau_std_days is not None
        if fit is not None and explicit:
            raise InputError(
                "tau_mean_days: give a stored fit or τ's mean and spread (days), not both.",
                field="tau_mean_days",
            )
        self.interval: dict[str, Any] | None = None
        if fit is None:
            if request.tau_mean_days is None or request.tau_std_days is None:
                raise InputError(
                    "tau_mean_days: without a stored fit, give τ's mean and its standard "
                    "deviation (days).",
                    field="tau_mean_days" if request.tau_mean_days is None else "tau_std_days",
                )
            self.tau_mean, self.tau_std = request.tau_mean_days, request.tau_std_days
            self.source = "explicit"
        else:
            self._from_fit(request, fit)
        self._rate_and_date(request, fit)
        self._domain(request, fit)

    def _from_fit(self, request: RespinPlanRequest, fit: dict[str, Any]) -> None:
        intervals = fit["intervals"]
        if request.tau_from == "intervals":
            summary = fit["summary"]
            mean, std = summary.get("tau_mean_days"), summary.get("tau_std_days")
            if mean is None or std is None:
                raise InputError(
                    "tau_from: the fit has fewer than two intervals with a finite τ, so τ has "
                    'no spread across intervals; use "interval".',
                    field="tau_from",
                )
            self.tau_mean, self.tau_std = float(mean), float(std)
            self.source = f"fit {request.fit_id}: mean and deviation of τ over its intervals"
            self.interval = intervals[-1]
            return
        label = request.interval
        chosen = intervals[-1] if label is None else None
        for iv in intervals:
            if iv["label"] == label:
                chosen = iv
        if chosen is None:
            raise InputError(f"interval: the fit has no interval {label!r}.", field="interval")
        tau, stderr = chosen.get("tau_days"), chosen.get("tau_stderr_days")
        if tau is None or stderr is None:
            raise InputError(
                f"interval: the fit of interval {chosen['label']!r} has no τ with a standard "
                "error (see its warnings).",
                field="interval",
            )
        self.tau_mean, self.tau_std = float(tau), float(stderr)
        self.source = f"fit {request.fit_id}: τ of interval {chosen['label']} and its error"
        self.interval = chosen

    def _rate_and_date(self, request: RespinPlanRequest, fit: dict[str, Any] | None) -> None:
        iv = self.interval
        t0 = None if iv is None else _parse_date(iv.get("t0"))
        if request.now is not None:
            self.now = _utc(request.now)
        elif iv is not None and t0 is not None:
            self.now = t0 + timedelta(days=float(iv["t_days"][-1]))
        else:
            raise InputError(
                "now: give the date of the current rate"
                + (" (the fit's intervals have no dates)." if fit is not None else "."),
                field="now",
            )
        if request.omega_now_deg_s is not None:
            self.omega_now = request.omega_now_deg_s
        elif iv is not None and iv.get("omega0_deg_s") is not None and t0 is not None:
            # The fitted curve (4.2) at the date: its last point, or extrapolated to `now`.
            days = (self.now - t0).total_seconds() / units.DAY
            tau = iv.get("tau_days") or math.inf
            self.omega_now = abs(float(iv["omega0_deg_s"])) * math.exp(-days / tau)
        else:
            raise InputError("omega_now_deg_s: give the current rate.", field="omega_now_deg_s")

    def _domain(self, request: RespinPlanRequest, fit: dict[str, Any] | None) -> None:
        if request.domain_deg_s is not None:
            lo, hi = request.domain_deg_s
            if not 0.0 < lo < hi:
                raise InputError(
                    f"domain_deg_s: needs 0 < Ω_min < Ω_max, got [{lo:g}, {hi:g}].",
                    field="domain_deg_s",
                )
            self.domain = (lo, hi)
            return
        options = {} if fit is None else fit.get("options", {})
        lam = request.lam if request.lam is not None else options.get("lambda", DEFAULT_LAMBDA)
        omega0 = (
            request.omega0_deg_s
            if request.omega0_deg_s is not None
            else options.get("omega0_deg_s", DEFAULT_OMEGA0_DEG_S)
        )
        domain = applicability_domain(float(lam), units.deg_s_to_rad_s(float(omega0)))
        if domain.is_empty:
            raise InputError(
                "lambda: the applicability domain of the exponential law is empty for these λ "
                "and ω₀; give domain_deg_s.",
                field="lambda",
            )
        self.domain = (domain.omega_min_rad_s / units.DEG, domain.omega_max_rad_s / units.DEG)


def plan(
    request: RespinPlanRequest, fit: dict[str, Any] | None, *, figures: bool = False
) -> RespinPlanOut:
    """The spin-up schedule that keeps |Ω| in the domain with the request's confidence."""
    pre_check(request)
    inputs = _Inputs(request, fit)
    lo, hi = inputs.domain
    restored = request.omega_restored_deg_s or hi
    if not lo < restored <= hi:
        raise InputError(
            f"omega_restored_deg_s: must lie in the domain (Ω_min, Ω_max] = ({lo:.6g}, "
            f"{hi:.6g}] deg/s, got {restored:g}.",
            field="omega_restored_deg_s",
        )
    try:
        tau = tau_samples(
            inputs.tau_mean * units.DAY,
            inputs.tau_std * units.DAY,
            request.n_samples,
            seed=request.seed,
            distribution=request.tau_distribution,
        )
        # The spin-ups are known once τ's quantile is: bound the work before the plan runs.
        cadence = float(np.quantile(tau, 1.0 - request.confidence)) * math.log(restored / lo)
        spinups = request.horizon_days * units.DAY / max(cadence, 1e-300) + 1.0
        steps = request.n_samples * (2.0 * spinups + 2.0 + request.n_forecast)
        if steps > MAX_SYNC_SAMPLE_STEPS:
            raise over_limit(steps)
        result = plan_respins(
            tau,
            inputs.omega_now * units.DEG,
            (lo * units.DEG, hi * units.DEG),
            restored * units.DEG,
            request.horizon_days * units.DAY,
            confidence=request.confidence,
            tau_model=request.tau_model,
            seed=request.seed,
            n_forecast=request.n_forecast,
        )
    except ParameterValueError as exc:
        field = _FIELDS.get(exc.field, exc.field)
        raise InputError(f"{field}: {exc.reason}", field=field) from exc

    def deg(value: float) -> float:
        return value / units.DEG

    schedule = [
        RespinEventOut(
            date=inputs.now + timedelta(seconds=e.time_s),
            after_days=e.time_s / units.DAY,
            rate_before_deg_s=deg(e.omega_before_median_rad_s),
            rate_before_low_deg_s=deg(e.omega_before_low_rad_s),
            rate_after_deg_s=deg(e.omega_after_rad_s),
            delta_omega_mean_deg_s=deg(e.delta_omega_mean_rad_s),
            p_exit_before=e.p_exit_before,
        )
        for e in result.spinups
    ]
    out = RespinPlanOut(
        tau_source=inputs.source,
        tau_mean_days=inputs.tau_mean,
        tau_std_days=inputs.tau_std,
        tau_distribution=request.tau_distribution,
        now=inputs.now,
        omega_now_deg_s=inputs.omega_now,
        omega_min_deg_s=lo,
        omega_max_deg_s=hi,
        omega_restored_deg_s=restored,
        horizon_days=request.horizon_days,
        confidence=request.confidence,
        tau_model=request.tau_model,
        n_samples=request.n_samples,
        seed=request.seed,
        schedule=schedule,
        n_spinups=result.n_spinups,
        first_spinup_days=result.first_spinup_s / units.DAY,
        cadence_days=result.cadence_s / units.DAY,
        total_delta_omega_deg_s=deg(result.total_delta_omega_mean_rad_s),
        total_delta_omega_quantile_deg_s=deg(result.total_delta_omega_quantile_rad_s),
        p_exit_between_spinups=[float(p) for p in result.p_exit_per_interval],
        p_exit_max=result.p_exit_max,
        p_exit_horizon=result.p_exit_horizon,
        forecast=RespinForecastOut(
            t_days=(result.forecast.t_s / units.DAY).tolist(),
            median_deg_s=(result.forecast.median_rad_s / units.DEG).tolist(),
            lower_deg_s=(result.forecast.lower_rad_s / units.DEG).tolist(),
            upper_deg_s=(result.forecast.upper_rad_s / units.DEG).tolist(),
            confidence=result.forecast.confidence,
        ),
        sample_steps=result.sample_steps,
        warnings=list(result.warnings),
        message=result.message,
    )
    if figures:
        out.figures = {"forecast": forecast_figure(out.model_dump(mode="json"))}
    return out
