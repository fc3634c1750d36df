"""Stored spin-decay fits side by side: τ with its interval per interval label, and the
difference of every fit from the reference with the uncertainty of that difference.

Intervals are matched by label (a log split by Spinlab labels its intervals in time order, so
two logs of one campaign match interval by interval). Differences take the two fits' standard
errors as independent: right for fits of different logs; for two fits of one log (other
options, an excluded point) the errors are positively correlated and the stated uncertainty of
the difference is larger than the true one (the test is conservative), which the answer says.

Computed in a worker (:func:`spinlab.tasks.fits.compare_fits`); the fits are read by
:mod:`spinlab.services.spin_decay.compared_fits` in the API process.
"""

from __future__ import annotations

import math
from typing import Any

from scipy.stats import norm

from spinlab.figures.fit_comparison import comparison_figures
from spinlab.schemas.fit_comparison import (
    ComparedFitOut,
    FitComparisonOut,
    IntervalComparisonOut,
    IntervalTauOut,
    SummaryDifferenceOut,
    TauDifferenceOut,
)
from spinlab.services.spin_decay.compared_fits import ComparedFit

#: Two-sided 95 % quantile of the normal distribution.
Z95 = float(norm.ppf(0.975))


def _finite(value: Any) -> float | None:
    return float(value) if isinstance(value, int | float) and math.isfinite(value) else None


def options_text(options: dict[str, Any]) -> str:
    """A fit's options in one line, to tell two fits of one log apart."""
    sigma = options.get("sigma_deg_s")
    parts = [f"weighted, σ = {sigma:g} deg/s" if sigma else "unweighted"]
    parts.append(f"λ = {options.get('lambda', 0.056):g}")
    parts.append(f"ω₀ = {options.get('omega0_deg_s', 0.067):g} deg/s")
    if options.get("threshold_deg_s"):
        parts.append(f"threshold {options['threshold_deg_s']:g} deg/s")
    excluded = options.get("excluded_points") or []
    parts.append("no point excluded" if not excluded else f"{len(excluded)} point(s) excluded")
    return ", ".join(parts)


def _difference(
    fit_id: str,
    value: float | None,
    stderr: float | None,
    ref: float | None,
    ref_stderr: float | None,
) -> TauDifferenceOut:
    if value is None or ref is None:
        return TauDifferenceOut(fit_id=fit_id, delta_tau_days=None, delta_tau_stderr_days=None,
                                delta_tau_ci95_days=None, z=None, p_value=None)  # fmt: skip
    delta = value - ref
    if stderr is None or ref_stderr is None:
        return TauDifferenceOut(fit_id=fit_id, delta_tau_days=delta, delta_tau_stderr_days=None,
                                delta_tau_ci95_days=None, z=None, p_value=None)  # fmt: skip
    se = math.hypot(stderr, ref_stderr)
    z = delta / se if se > 0 else None
    return TauDifferenceOut(
        fit_id=fit_id,
        delta_tau_days=delta,
        delta_tau_stderr_days=se,
        delta_tau_ci95_days=[delta - Z95 * se, delta + Z95 * se],
        z=z,
        p_value=None if z is None else float(2.0 * norm.sf(abs(z))),
    )


def _interval_tau(fit_id: str, iv: dict[str, Any] | None) -> IntervalTauOut:
    if iv is None:
        return IntervalTauOut(fit_id=fit_id, present=False)
    return IntervalTauOut(
        fit_id=fit_id,
        present=True,
        tau_days=_finite(iv.get("tau_days")),
        tau_stderr_days=_finite(iv.get("tau_stderr_days")),
        tau_ci95_days=[_finite(v) for v in iv.get("tau_ci95_days") or [None, None]],
        n_fitted=iv.get("n_fitted", iv.get("n_points")),
    )


def _summary_difference(ref: dict[str, Any], other: dict[str, Any], fit_id: str,
                        n_ref: int, n_other: int) -> SummaryDifferenceOut:  # fmt: skip
    w_ref, w = _finite(ref.get("tau_weighted_days")), _finite(other.get("tau_weighted_days"))
    sw_ref = _finite(ref.get("tau_weighted_stderr_days"))
    sw = _finite(other.get("tau_weighted_stderr_days"))
    m_ref, m = _finite(ref.get("tau_mean_days")), _finite(other.get("tau_mean_days"))
    sd_ref, sd = _finite(ref.get("tau_std_days")), _finite(other.get("tau_std_days"))
    mean_se = (
        math.sqrt(sd**2 / n_other + sd_ref**2 / n_ref)
        if sd is not None and sd_ref is not None and n_ref > 0 and n_other > 0
        else None
    )
    return SummaryDifferenceOut(
        fit_id=fit_id,
        delta_tau_weighted_days=None if w is None or w_ref is None else w - w_ref,
        delta_tau_weighted_stderr_days=None
        if sw is None or sw_ref is None
        else math.hypot(sw, sw_ref),
        delta_tau_mean_days=None if m is None or m_ref is None else m - m_ref,
        delta_tau_mean_stderr_days=mean_se,
    )


def compare(fits: list[ComparedFit], *, figures: bool = False) -> FitComparisonOut:
    """The comparison of ``fits`` (the first is the reference)."""
    by_label: list[dict[str, dict[str, Any]]] = [
        {str(iv["label"]): iv for iv in f.result["intervals"]} for f in fits
    ]
    labels: list[str] = []
    for f in fits:
        for iv in f.result["intervals"]:
            if str(iv["label"]) not in labels:
                labels.append(str(iv["label"]))
    reference = fits[0]
    intervals = []
    for label in labels:
        taus = [_interval_tau(f.fit_id, by_label[k].get(label)) for k, f in enumerate(fits)]
        ref = taus[0]
        differences = [
            _difference(t.fit_id, t.tau_days, t.tau_stderr_days, ref.tau_days, ref.tau_stderr_days)
            for t in taus[1:]
        ]
        intervals.append(IntervalComparisonOut(label=label, fits=taus, differences=differences))
    warnings: list[str] = []
    shared = {f.dataset_id for f in fits[1:]} & {reference.dataset_id}
    if shared or len({f.dataset_id for f in fits}) < len(fits):
        warnings.append(
            "Some compared fits are of the same dataset: their errors are positively "
            "correlated, so the standard error of a difference, taken as for independent "
            "fits, is larger than the true one (the differences' p-values are conservative)."
        )
    unmatched = [lab for lab, iv in zip(labels, intervals, strict=True)
                 if not all(t.present for t in iv.fits)]  # fmt: skip
    if unmatched:
        warnings.append(
            f"{len(unmatched)} interval label(s) are not in every fit (intervals are matched "
            f"by label): {', '.join(unmatched[:10])}{'…' if len(unmatched) > 10 else ''}."
        )
    summaries = [
        _summary_difference(
            reference.result["summary"], f.result["summary"], f.fit_id,
            len(reference.result["intervals"]), len(f.result["intervals"]),
        )
        for f in fits[1:]
    ]  # fmt: skip
    out = FitComparisonOut(
        reference_fit_id=reference.fit_id,
        fits=[
            ComparedFitOut(
                fit_id=f.fit_id,
                dataset_id=f.dataset_id,
                dataset_name=f.dataset_name,
                created_at=f.created_at,
                options_text=options_text(f.result["options"]),
                n_intervals=len(f.result["intervals"]),
                tau_mean_days=_finite(f.result["summary"].get("tau_mean_days")),
                tau_std_days=_finite(f.result["summary"].get("tau_std_days")),
                tau_weighted_days=_finite(f.result["summary"].get("tau_weighted_days")),
                tau_weighted_stderr_days=_finite(
                    f.result["summary"].get("tau_weighted_stderr_days")
                ),
            )
            for f in fits
        ],
        intervals=intervals,
        summary_differences=summaries,
        warnings=warnings,
    )
    if figures:
        out.figures = comparison_figures(out.model_dump(mode="json"))
    return out
