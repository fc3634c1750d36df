"""Spin-decay fit use cases: fit every interval of a dataset, store, read, and stateless fits.

Units are converted here, at the boundary: requests and stored results speak deg/s and days,
``spinlab.fitting`` works in rad/s and seconds. These run in worker processes; what the API
process does around a stored fit is in :mod:`spinlab.services.spin_decay.stored_fits`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from datetime import timedelta
from typing import Any

import numpy as np
import pydantic_core

from spinlab import units
from spinlab.errors import ComputationFailed, InputError
from spinlab.examples import salyut7
from spinlab.figures import spin_decay as spin_decay_figures
from spinlab.fitting.fit_statistics import covariance_deg_s_days
from spinlab.fitting.spin_decay import IntervalFit, fit_interval
from spinlab.fitting.tau_summary import summarize_taus
from spinlab.ingest import parse_log
from spinlab.json_numbers import finite_or_none
from spinlab.physics import interruption
from spinlab.physics.applicability import applicability_domain
from spinlab.schemas.fits import FitOptions, FitResultOut, StatelessFitRequest
from spinlab.services.spin_decay.datasets import SALYUT7_EXAMPLE
from spinlab.services.spin_decay.fit_series import SeriesInput

#: Intervals one figure of a fit draws (two traces each): a fit of 10,000 intervals made
#: figures of 50–60 s and half a gigabyte. The rest is in the fit's JSON and its CSV export.
MAX_FIGURE_INTERVALS = 50


def bounded_fit_figures(result: dict[str, Any]) -> dict[str, Any]:
    """The figures of a fit, drawing at most :data:`MAX_FIGURE_INTERVALS` intervals.

    A fit with more is drawn for its first intervals, and each figure says so in its title
    and in a note naming the limit and where the whole data is.
    """
    intervals = result["intervals"]
    if len(intervals) <= MAX_FIGURE_INTERVALS:
        return spin_decay_figures.fit_figures(result)
    shown = {**result, "intervals": intervals[:MAX_FIGURE_INTERVALS]}
    figures = spin_decay_figures.fit_figures(shown)
    note = (
        f"The first {MAX_FIGURE_INTERVALS} of {len(intervals)} intervals are drawn "
        f"(max_figure_intervals = {MAX_FIGURE_INTERVALS}); every interval is in the fit's JSON "
        "(GET /api/v1/datasets/{id}/fits/{fit_id}) and its CSV export."
    )
    for figure in figures.values():
        layout = figure.setdefault("layout", {})
        annotations = list(layout.get("annotations", []))
        annotations.append({"text": note, "xref": "paper", "yref": "paper", "x": 0, "y": 1.12,
                            "showarrow": False, "xanchor": "left", "font": {"size": 11},
                            "name": "max_figure_intervals"})  # fmt: skip
        layout["annotations"] = annotations
        layout.setdefault("meta", {})
        if isinstance(layout["meta"], dict):
            layout["meta"]["intervals_drawn"] = MAX_FIGURE_INTERVALS
            layout["meta"]["intervals_total"] = len(intervals)
    return figures


def _finite_list(values: Any) -> list[float] | None:
    """``values`` as a list of floats, or ``None`` if one of them is not finite."""
    if values is None:
        return None
    array = np.ravel(np.asarray(values, dtype=np.float64))
    if not np.isfinite(array).all():
        return None
    out: list[float] = array.tolist()
    return out


def _flags(values: Any) -> list[bool]:
    out: list[bool] = np.ravel(np.asarray(values, dtype=bool)).tolist()
    return out


def _statistics_result(fit: IntervalFit) -> dict[str, Any]:
    """The full statistics of a fit in API units (deg/s, days), as lmfit would report them
    on the answer's own numbers."""
    stats = fit.statistics
    excluded = _flags(fit.excluded)
    if stats is None:
        return {"n_fitted": fit.n_fitted, "excluded": excluded}
    aic, bic = stats.aic, stats.bic
    if not fit.weighted:
        # The unweighted χ² is L in (rad/s)²; the answer's rates are deg/s, and N ln(χ²/N)
        # moves by −N ln(DEG²) with the unit (a weighted χ² has none).
        shift = 2.0 * stats.n_fitted * math.log(units.DEG)
        aic, bic = aic - shift, bic - shift
    cov = None if fit.covariance is None else covariance_deg_s_days(fit.covariance)
    omega_wald = stats.omega0_wald_ci95_rad_s
    tau_wald = stats.tau_wald_ci95_s
    return {
        "n_fitted": fit.n_fitted,
        "excluded": excluded,
        "omega0_tau_correlation": finite_or_none(stats.correlation),
        "covariance_deg_s_days": None if cov is None else [_finite_list(row) for row in cov],
        "aic": finite_or_none(aic),
        "bic": finite_or_none(bic),
        "wald_method": stats.wald_method,
        "tau_wald_ci95_days": None
        if tau_wald is None
        else _finite_list(np.asarray(tau_wald) / units.DAY),
        "omega0_wald_ci95_deg_s": None
        if omega_wald is None
        else _finite_list(np.asarray(omega_wald) / units.DEG),
        "runs_test_p_value": None if stats.runs is None else float(stats.runs.p_value),
        "runs_test_n_runs": None if stats.runs is None else int(stats.runs.n_runs),
        "durbin_watson": finite_or_none(stats.durbin_watson),
        "leverage": _finite_list(stats.leverage),
        "standardized_residuals": _finite_list(stats.standardized_residuals),
    }


def _excluded_indices(
    intervals: Sequence[SeriesInput], options: FitOptions
) -> dict[str, list[int]]:
    """``excluded_points`` by interval label, checked against the intervals (422 naming the
    entry that names no interval or no point)."""
    sizes = {series.label: int(series.t_s.size) for series in intervals}
    out: dict[str, list[int]] = {}
    for k, point in enumerate(options.excluded_points):
        size = sizes.get(point.interval)
        if size is None:
            raise InputError(
                f"excluded_points[{k}]: there is no interval {point.interval!r}; the intervals "
                f"are {', '.join(repr(label) for label in sizes)}.",
                field=f"excluded_points[{k}].interval",
            )
        if point.index >= size:
            raise InputError(
                f"excluded_points[{k}]: interval {point.interval!r} has {size} points "
                f"(indices 0…{size - 1}), not an index {point.index}.",
                field=f"excluded_points[{k}].index",
            )
        out.setdefault(point.interval, []).append(point.index)
    for label, indices in out.items():
        if sizes[label] - len(set(indices)) < 2:
            raise InputError(
                f"excluded_points: interval {label!r} would keep fewer than two of its "
                f"{sizes[label]} points.",
                field="excluded_points",
            )
    return out


def _interval_result(
    series: SeriesInput, fit: IntervalFit, paper: salyut7.PaperInterval | None
) -> dict[str, Any]:
    lo, hi = fit.tau_ci95_s
    scaled_ci = (
        None
        if fit.tau_ci95_scaled_s is None
        else [finite_or_none(end, units.DAY) for end in fit.tau_ci95_scaled_s]
    )
    respin_days = finite_or_none(fit.respin_after_s, units.DAY)
    warnings = list(fit.warnings)
    respin_date = None
    if series.t0 is not None and respin_days is not None:
        try:
            respin_date = series.t0 + timedelta(days=respin_days)
        except OverflowError:
            # A calendar date has four digits of year: the crossing is reported in days only.
            warnings.append(
                f"The re-spin time, {respin_days:.6g} days after t0, falls past the year 9999: "
                "no calendar date is given for it."
            )
    return {
        "label": series.label,
        "t0": series.t0,
        "n_points": int(series.t_s.size),
        "t_days": (series.t_s / units.DAY).tolist(),
        "omega1_deg_s": (series.omega_rad_s / units.DEG).tolist(),
        "omega0_deg_s": finite_or_none(fit.omega0_rad_s, units.DEG),
        "omega0_stderr_deg_s": finite_or_none(fit.omega0_stderr_rad_s, units.DEG),
        "tau_days": finite_or_none(fit.tau_s, units.DAY),
        "tau_stderr_days": finite_or_none(fit.tau_stderr_s, units.DAY),
        "tau_ci95_days": [finite_or_none(lo, units.DAY), finite_or_none(hi, units.DAY)],
        "ci_method": fit.ci_method,
        "sigma_deg_s": finite_or_none(fit.sigma_rad_s, units.DEG),
        "chi2_reduced": finite_or_none(fit.chi2_reduced),
        "chi2_p_value": fit.chi2_p_value,
        "omega0_stderr_scaled_deg_s": finite_or_none(fit.omega0_stderr_scaled_rad_s, units.DEG),
        "tau_stderr_scaled_days": finite_or_none(fit.tau_stderr_scaled_s, units.DAY),
        "tau_ci95_scaled_days": scaled_ci,
        "fitted_deg_s": (np.asarray(fit.fitted_rad_s) / units.DEG).tolist(),
        "residuals_deg_s": (np.asarray(fit.residuals_rad_s) / units.DEG).tolist(),
        "outside_domain": _flags(fit.outside_domain),
        "respin_after_days": respin_days,
        "respin_date": respin_date,
        "warnings": warnings,
        "success": bool(fit.success),
        "message": fit.message,
        "paper_tau_days": paper.tau_days if paper else None,
        "paper_sigma_deg_s": paper.sigma_deg_s if paper else None,
        **_statistics_result(fit),
    }


def compute_fit(
    intervals: Sequence[SeriesInput], options: FitOptions, *, example: str | None = None
) -> dict[str, Any]:
    """Fit every interval and summarise τ across them; the result in API units."""
    omega0 = units.deg_s_to_rad_s(options.omega0_deg_s)
    domain = applicability_domain(options.lam, omega0)
    if domain.is_empty:
        raise InputError(
            "The applicability domain of the exponential law is empty for these λ and ω₀.",
            field="lambda",
        )
    threshold = (
        units.deg_s_to_rad_s(options.threshold_deg_s)
        if options.threshold_deg_s is not None
        else domain.omega_min_rad_s
    )
    sigma = units.deg_s_to_rad_s(options.sigma_deg_s) if options.sigma_deg_s else None
    papers = salyut7.PAPER_INTERVALS if example == SALYUT7_EXAMPLE else {}
    excluded = _excluded_indices(intervals, options)

    results = []
    fits: list[IntervalFit] = []
    for index, series in enumerate(intervals):
        interruption.check("the fits")
        try:
            fit = fit_interval(
                series.t_s,
                series.omega_rad_s,
                sigma_rad_s=sigma,
                domain_rad_s=(domain.omega_min_rad_s, domain.omega_max_rad_s),
                threshold_rad_s=threshold,
                excluded=excluded.get(series.label),
                statistics=True,
            )
        except ValueError as exc:
            raise InputError(
                f"Interval {series.label!r}: {exc}", field=f"intervals[{index}]"
            ) from exc
        except RuntimeError as exc:
            raise ComputationFailed(
                f"The fit of interval {series.label!r} did not converge: {exc}",
                field=f"intervals[{index}]",
            ) from exc
        fits.append(fit)
        results.append(_interval_result(series, fit, papers.get(series.label)))

    summary = summarize_taus([f.tau_s for f in fits], [f.tau_stderr_s for f in fits])
    summary_out: dict[str, Any] = {
        "n_intervals": len(fits),
        "tau_mean_days": finite_or_none(summary.tau_mean_s, units.DAY),
        "tau_std_days": finite_or_none(summary.tau_std_s, units.DAY),
        "tau_weighted_days": finite_or_none(summary.tau_weighted_s, units.DAY),
        "tau_weighted_stderr_days": finite_or_none(summary.tau_weighted_stderr_s, units.DAY),
        "chi2": finite_or_none(summary.chi2),
        "dof": summary.dof,
        "p_value": finite_or_none(summary.p_value),
        "warnings": list(summary.warnings),
    }
    if example == SALYUT7_EXAMPLE:
        summary_out["paper_tau_mean_days"] = salyut7.PAPER_TAU_MEAN_DAYS
        summary_out["paper_tau_std_days"] = salyut7.PAPER_TAU_STD_DAYS
    return {
        "options": options.model_dump(by_alias=True),
        "domain": {
            "omega_min_deg_s": domain.omega_min_rad_s / units.DEG,
            "omega_max_deg_s": domain.omega_max_rad_s / units.DEG,
            "limited_by_min": domain.limited_by_min,
            "limited_by_max": domain.limited_by_max,
        },
        "intervals": results,
        "summary": summary_out,
    }


def jsonable(result: dict[str, Any]) -> dict[str, Any]:
    """The result as plain JSON types (datetimes as ISO strings) for storage.

    pydantic-core's converter, because a 100,000-point fit carries four series of that
    length, and a ``json`` dumps/loads round trip of them took half a second.
    """
    loaded: dict[str, Any] = pydantic_core.to_jsonable_python(result)
    return loaded


def series_from_request(request: StatelessFitRequest) -> list[SeriesInput]:
    """Validate intervals in the JSON upload shape exactly as an uploaded log would be."""
    body = request.model_dump(include={"name", "intervals"})
    parsed = parse_log(json.dumps(body).encode(), filename="request.json")
    return [
        SeriesInput(label=iv.label, t0=iv.t0, t_s=iv.t_s, omega_rad_s=iv.omega_rad_s)
        for iv in parsed.intervals
    ]


def compute_fit_json(
    intervals: Sequence[SeriesInput], options: FitOptions, *, example: str | None = None
) -> dict[str, Any]:
    """:func:`compute_fit` with plain JSON types, as stored and as replayed."""
    return jsonable(compute_fit(intervals, options, example=example))


def fit_stateless(request: StatelessFitRequest, *, figures: bool = False) -> FitResultOut:
    """Validate the intervals exactly as an uploaded JSON log would be, then fit."""
    options = FitOptions.model_validate(request.model_dump(exclude={"name", "intervals"}))
    result = compute_fit_json(series_from_request(request), options)
    if figures:
        result["figures"] = bounded_fit_figures(result)
    return FitResultOut(**result)
