"""Report and replay of spin-decay fits."""

from __future__ import annotations

import math
from typing import Any

from spinlab.figures.plotly_json import interval_name
from spinlab.reports.html_report import Report, Table
from spinlab.reports.number_text import significant
from spinlab.schemas.fits import FitOptions, StatelessFitRequest
from spinlab.schemas.planning import RespinPlanOut
from spinlab.services.spin_decay import fits, respin_planning
from spinlab.services.spin_decay.report_sources import MAX_REPLAY_POINTS, FitSource

KIND = "spin-decay-fit"
#: Rows of the per-interval table and interval warnings a report lists; beyond, the report
#: says how many it left out and where they are (its size stays a few megabytes).
MAX_REPORT_INTERVALS = 100
#: Rows of the per-point table (leverages, standardized residuals) a report holds at most; a
#: larger fit lists its excluded points and the points of highest leverage only.
MAX_POINT_ROWS = 2000


def replay_inputs(source: FitSource) -> dict[str, Any]:
    """The stateless request that recomputes a stored fit."""
    intervals = [
        {
            "label": iv["label"],
            "t0": iv["t0"],
            "t_days": iv["t_days"],
            "omega1_deg_s": iv["omega1_deg_s"],
        }
        for iv in source.result["intervals"]
    ]
    inputs: dict[str, Any] = {"name": source.dataset_name, "intervals": intervals}
    inputs.update(source.result["options"])
    return {"kind": KIND, "inputs": inputs, "example": source.example}


def replay(payload: dict[str, Any]) -> dict[str, Any]:
    request = StatelessFitRequest.model_validate(payload["inputs"])
    options = FitOptions.model_validate(request.model_dump(exclude={"name", "intervals"}))
    series = fits.series_from_request(request)
    return fits.compute_fit_json(series, options, example=payload.get("example"))


def _bounded_replay(source: FitSource, warnings: list[str]) -> dict[str, Any]:
    """The replay JSON, with its series only up to MAX_REPLAY_POINTS points (the report of a
    large fit would otherwise carry every point twice); beyond, it says where they are."""
    points = sum(int(iv["n_points"]) for iv in source.result["intervals"])
    replay = replay_inputs(source)
    if points <= MAX_REPLAY_POINTS:
        return replay
    where = "POST /api/v1/datasets/{id}/fits recomputes it from the stored dataset"
    warnings.append(
        f"The fit has {points} points, above the {MAX_REPLAY_POINTS} a report embeds for its "
        f"replay (max_replay_points): the replay JSON names the inputs only; {where}."
    )
    inputs = {k: v for k, v in replay["inputs"].items() if k != "intervals"}
    return {**replay, "inputs": {**inputs, "intervals": []}, "n_points": points, "note": where}


def _interval_text(values: list[float | None] | None, digits: int = 4) -> str:
    if values is None:
        return "—"
    return f"[{significant(values[0], digits)}, {significant(values[1], digits)}]"


def _statistics_tables(result: dict[str, Any]) -> list[Table]:
    """The fit statistics per interval and the leverage of each point (fits stored before the
    statistics have none, and get no table)."""
    # As many intervals as the per-interval table lists (the report's size stays bounded).
    listed = result["intervals"][:MAX_REPORT_INTERVALS]
    intervals = [iv for iv in listed if iv.get("n_fitted") is not None]
    if not intervals:
        return []
    rows = []
    for iv in intervals:
        cov = iv.get("covariance_deg_s_days")
        rows.append(
            [
                iv["label"],
                f"{iv['n_fitted']} of {iv['n_points']}",
                significant(iv.get("omega0_tau_correlation"), 3),
                "—"
                if cov is None
                else f"{significant(cov[0][0], 3)}, {significant(cov[0][1], 3)}, "
                f"{significant(cov[1][1], 3)}",
                significant(iv.get("aic"), 5),
                significant(iv.get("bic"), 5),
                _interval_text(iv["tau_ci95_days"]),
                _interval_text(iv.get("tau_wald_ci95_days")),
                _interval_text(iv.get("omega0_wald_ci95_deg_s")),
                significant(iv.get("runs_test_p_value"), 3),
                significant(iv.get("durbin_watson"), 3),
            ]
        )
    stats = Table(
        "Fit statistics per interval",
        [
            "interval",
            "N fitted",
            "corr(Ω₀, τ)",
            "cov: Ω₀ Ω₀ ((deg/s)²), Ω₀ τ (deg/s·d), τ τ (d²)",
            "AIC",
            "BIC",
            "95% CI τ, profile (days)",
            "95% CI τ, Wald (days)",
            "95% CI Ω₀, Wald (deg/s)",
            "runs test p",
            "Durbin–Watson",
        ],
        rows,
    )
    points: list[tuple[float, list[str]]] = []
    for iv in intervals:
        leverage = iv.get("leverage")
        standardized = iv.get("standardized_residuals")
        marks = iv.get("excluded") or [False] * iv["n_points"]
        for i in range(iv["n_points"]):
            h = None if leverage is None else leverage[i]
            row = [
                iv["label"],
                str(i),
                significant(iv["t_days"][i], 6),
                significant(iv["omega1_deg_s"][i], 4),
                significant(iv["residuals_deg_s"][i], 3),
                significant(h, 3),
                significant(None if standardized is None else standardized[i], 3),
                "excluded" if marks[i] else "",
            ]
            # Excluded points first, then by leverage: what a truncated table keeps.
            points.append((math.inf if marks[i] else (h or 0.0), row))
    caption = "Leverage of each point"
    if len(points) > MAX_POINT_ROWS:
        order = sorted(range(len(points)), key=lambda k: -points[k][0])[:MAX_POINT_ROWS]
        points = [points[k] for k in sorted(order)]
        caption += f" (the excluded points and the {MAX_POINT_ROWS} of highest leverage)"
    per_point = Table(
        caption,
        [
            "interval",
            "index",
            "t (days)",
            "ω₁ (deg/s)",
            "residual (deg/s)",
            "leverage hᵢ",
            "standardized residual",
            "",
        ],
        [row for _, row in points],
    )
    return [stats, per_point]


def _respin_table(plan: RespinPlanOut) -> Table:
    rows = [
        [
            e.date.date().isoformat(),
            significant(e.after_days, 4),
            significant(e.rate_before_deg_s, 4),
            significant(e.rate_after_deg_s, 4),
            significant(e.delta_omega_mean_deg_s, 3),
            significant(e.p_exit_before, 3),
        ]
        for e in plan.schedule
    ]
    caption = (
        f"Re-spin plan: {plan.n_spinups} spin-up(s) in {significant(plan.horizon_days, 4)} days "
        f"from "
        f"{plan.now.date().isoformat()}, every {significant(plan.cadence_days, 3)} days after the "
        f"first (τ {significant(plan.tau_mean_days, 4)} ± {significant(plan.tau_std_days, 3)} "
        f"days, "
        f"{plan.tau_distribution}; confidence {plan.confidence:g} per free interval); total "
        f"Δω {significant(plan.total_delta_omega_deg_s, 3)} deg/s; probability of leaving the "
        f"domain "
        f"over the horizon {significant(plan.p_exit_horizon, 3)}"
    )
    return Table(
        caption,
        ["date", "days from now", "rate before (deg/s)", "rate after (deg/s)", "Δω (deg/s)",
         "P(exit before)"],
        rows,
    )  # fmt: skip


def build_report(source: FitSource) -> Report:
    result = source.result
    options = result["options"]
    domain = result["domain"]
    sigma = options.get("sigma_deg_s")
    inputs = [
        ("dataset", source.dataset_name),
        ("file", source.filename or "—"),
        ("fit method", f"weighted, σ = {sigma} deg/s" if sigma else "unweighted (as the paper)"),
        ("λ = A/C", f"{options['lambda']}"),
        ("ω₀ (deg/s)", f"{options['omega0_deg_s']}"),
        (
            "re-spin threshold (deg/s)",
            significant(options.get("threshold_deg_s"), 4)
            if options.get("threshold_deg_s")
            else f"domain lower bound, {domain['omega_min_deg_s']:.4f}",
        ),
        (
            "applicability domain (deg/s)",
            f"{domain['omega_min_deg_s']:.4f} … {domain['omega_max_deg_s']:.4f}",
        ),
    ]
    excluded = options.get("excluded_points") or []
    inputs.append(
        (
            "excluded points",
            ", ".join(f"{p['interval']} #{p['index']}" for p in excluded) if excluded else "none",
        )
    )
    rows = []
    warnings: list[str] = []
    has_paper = any(iv.get("paper_tau_days") is not None for iv in result["intervals"])
    # Weighted fits: the χ² test and the interval with the sigma scaled by √χ²ᵣ, beside the one
    # that takes it as exact (stored fits from before these fields have neither).
    has_scaled = any(iv.get("tau_ci95_scaled_days") is not None for iv in result["intervals"])
    listed = result["intervals"][:MAX_REPORT_INTERVALS]
    left_out = len(result["intervals"]) - len(listed)
    if left_out:
        warnings.append(
            f"The tables list the first {len(listed)} of {len(result['intervals'])} intervals "
            f"(max_report_intervals = {MAX_REPORT_INTERVALS}); every interval is in the fit's "
            "JSON (GET /api/v1/datasets/{id}/fits/{fit_id}) and its CSV export."
        )
    for iv in listed:
        lo, hi = iv["tau_ci95_days"]
        row = [
            iv["label"],
            (iv["t0"] or "—")[:10],
            str(iv["n_points"]),
            significant(iv["tau_days"], 4),
            significant(iv["tau_stderr_days"], 2),
            f"[{significant(lo, 4)}, {significant(hi, 4)}]",
            significant(iv["omega0_deg_s"], 4),
            significant(iv["sigma_deg_s"], 3),
            (iv["respin_date"] or "—")[:10]
            if iv["respin_date"]
            else significant(iv["respin_after_days"], 4),
        ]
        if has_scaled:
            scaled = iv.get("tau_ci95_scaled_days")
            row.append(
                "—"
                if scaled is None
                else f"[{significant(scaled[0], 4)}, {significant(scaled[1], 4)}]"
            )
            row.append(
                f"{significant(iv['chi2_reduced'], 3)}, p = "
                f"{significant(iv.get('chi2_p_value'), 2)}"
                if iv.get("chi2_reduced") is not None
                else "—"
            )
        if has_paper:
            row.append(significant(iv.get("paper_tau_days"), 4))
        rows.append(row)
        warnings.extend(f"{interval_name(iv['label'])}: {w}" for w in iv["warnings"])
    columns = [
        "interval",
        "t₀",
        "N",
        "τ (days)",
        "± (days)",
        "95% CI τ (days)",
        "Ω₀ (deg/s)",
        "σ = √(L/N) (deg/s)",
        "re-spin",
    ]
    if has_scaled:
        columns += ["95% CI τ, σ scaled by √χ²ᵣ (days)", "χ²ᵣ, p of the χ² test"]
    if has_paper:
        columns.append("paper τ (days)")
    s = result["summary"]
    summary = Table(
        "Across intervals",
        ["statistic", "value"],
        [
            ["mean τ (days)", significant(s["tau_mean_days"], 4)],
            ["sample std of τ, n − 1 (days)", significant(s["tau_std_days"], 4)],
            [
                "weighted mean τ (days)",
                f"{significant(s['tau_weighted_days'], 4)} ± "
                f"{significant(s['tau_weighted_stderr_days'], 2)}",
            ],
            [
                "χ² of one common τ",
                f"{significant(s['chi2'], 4)} on {s['dof']} dof, "
                f"p = {significant(s['p_value'], 3)}",
            ],
        ],
    )
    warnings.extend(s["warnings"])
    tables = [Table("Per interval", columns, rows), *_statistics_tables(result), summary]
    figures = fits.bounded_fit_figures(result)
    if source.respin is not None:
        plan = respin_planning.plan(source.respin, result, figures=True)
        tables.append(_respin_table(plan))
        figures.update(plan.figures or {})
        warnings.extend(f"re-spin plan: {w}" for w in plan.warnings)
    return Report(
        title=f"Spin-decay fit — {source.dataset_name}",
        subtitle="Ω(t) = Ω₀·exp(−(t − t₀)/τ) (4.2) fitted by least squares to each free-motion "
        "interval of ω₁",
        inputs=inputs,
        tables=tables,
        figures=figures,
        replay=_bounded_replay(source, warnings),
        warnings=warnings,
        sha256=source.sha256,
    )
