"""Figures and self-contained reports of finished jobs.

A job's figures come from the builders of the matching synchronous result — a design-map job
answers in the shape of ``POST /coaxial/design-map``, a satellite simulation in that of
``POST /orientation/simulate`` — and from :mod:`spinlab.figures.monte_carlo` and
:mod:`spinlab.figures.refit` for the two kinds without a synchronous twin. A report holds the
job's inputs with their units, its result tables, those figures, its warnings and the replay
JSON of :mod:`spinlab.services.jobs.replay`.
"""

from __future__ import annotations

import dataclasses
from datetime import UTC, datetime
from typing import Any

from spinlab.errors import Conflict, LimitExceeded
from spinlab.figures import coaxial as coaxial_figures
from spinlab.figures import monte_carlo as monte_carlo_figures
from spinlab.figures import refit as refit_figures
from spinlab.figures.orientation import closed_form_name
from spinlab.physics.coaxial_analytic import REGIONS_EXPLAINED
from spinlab.reports.html_report import Report, Table
from spinlab.reports.number_text import significant
from spinlab.schemas.coaxial import METRIC_UNITS, CoaxialInputs, CurvePointIn, CurvesRequest
from spinlab.schemas.orientation import SimulationRequest
from spinlab.services.coaxial import simulation as coaxial
from spinlab.services.coaxial.reports import input_rows as coaxial_input_rows
from spinlab.services.jobs.report_sources import JobSource
from spinlab.services.orientation.evolution import moment_from
from spinlab.services.orientation.reports import common_inputs as orientation_inputs
from spinlab.services.orientation.reports import (
    crossing_table,
    damper_name,
    domain_table,
    first_last,
)
from spinlab.services.orientation.satellite_simulation_job import SatelliteSimulationParams
from spinlab.services.orientation.simulation import simulation_figures
from spinlab.settings import Settings
from spinlab.storage.models import Job

#: Samples of each θ(t) curve a design-map report draws (the synchronous report's default).
CURVE_SAMPLES = 501


def _count(value: int | None) -> str:
    return "—" if value is None else str(value)


def _satellite_request(job: Job) -> SatelliteSimulationParams:
    return SatelliteSimulationParams.model_validate(job.params)


def figures_of(source: JobSource) -> dict[str, dict[str, Any]]:
    """Every figure of a succeeded job, by name, from its stored result."""
    job = source.job
    result: dict[str, Any] = job.result or {}
    if job.kind == "design-map":
        return coaxial_figures.design_map_figures(result)
    if job.kind == "satellite-simulation":
        figures: dict[str, dict[str, Any]] = simulation_figures(_satellite_request(job), result)
        return figures
    if job.kind == "monte-carlo":
        return monte_carlo_figures.monte_carlo_figures(result, job.params)
    if job.kind == "refit":
        return refit_figures.refit_figures(source.refit_entries or [])
    raise Conflict(f"Jobs of kind {job.kind!r} have no figures.", field="job_id")


# -- report parts shared by every kind -------------------------------------------------------
def _utc(value: datetime | None) -> str:
    if value is None:
        return "—"
    aware = value if value.tzinfo is not None else value.replace(tzinfo=UTC)
    return aware.isoformat(timespec="seconds")


def _job_table(job: Job) -> Table:
    run = (
        f"{(job.finished_at - job.started_at).total_seconds():.3g}"
        if job.finished_at is not None and job.started_at is not None
        else "—"
    )
    return Table(
        "Job",
        ["property", "value"],
        [
            ["id", job.id],
            ["name", job.name or "—"],
            ["kind", job.kind],
            ["submitted by", job.created_by or "—"],
            ["submitted (UTC)", _utc(job.created_at)],
            ["started (UTC)", _utc(job.started_at)],
            ["finished (UTC)", _utc(job.finished_at)],
            ["run time, first start to finish (s)", run],
            ["chunks", f"{job.progress_done} of {job.progress_total}"],
            ["attempts (> 1: resumed after a runner was lost)", str(job.attempts)],
        ],
    )


# -- design map ------------------------------------------------------------------------------
def _extreme_curves(
    result: dict[str, Any], settings: Settings, warnings: list[str]
) -> list[dict[str, Any]]:
    """θ(t) of the first and last candidates of the ranking, as the synchronous report draws."""
    ranked = result["candidates"]
    chosen = ranked[:1] + ranked[1:][-1:]
    if not chosen:
        return []
    request = CurvesRequest(
        base=CoaxialInputs.model_validate(result["inputs"]["base"]),
        candidates=[
            CurvePointIn(
                label=c["label"], delta_a=c["delta_a"], delta_c=c["delta_c"], rank=c["rank"]
            )
            for c in chosen
        ],
        n_samples=CURVE_SAMPLES,
    )
    try:
        curves: list[dict[str, Any]] = coaxial.compute_curves_json(request, settings)["curves"]
    except LimitExceeded as exc:
        warnings.append(f"θ(t) of the extreme candidates is not drawn: {exc.detail}")
        return []
    return curves


def _design_map_report(job: Job, settings: Settings) -> Report:
    result: dict[str, Any] = job.result or {}
    inputs = result["inputs"]
    metric = result["metric"]
    unit = METRIC_UNITS[metric]
    ref = result["constant_inertia"]["metric_full"]
    rows = [
        [
            str(c["rank"]), c["label"], significant(c["delta_a"], 5), significant(c["delta_c"], 5),
            significant(c["criterion"], 4), c["region"], significant(c["metric_full"], 5),
            significant(c["metric_averaged"], 5),
            significant(c["metric_full"] / ref, 4)
            if c["metric_full"] is not None and ref not in (None, 0.0) else "—",
        ]
        for c in result["candidates"]
    ]  # fmt: skip
    candidates = Table(
        f"Candidates ranked by the criterion (4.9), metric {metric} ({unit})",
        ["rank", "label", "Δ_A (kg·m²)", "Δ_C (kg·m²)", "Δ_A/A − Δ_C/C₁", "region",
         f"full equations ({unit})", f"averaged ({unit})", "full / constant inertia"],
        rows,
    )  # fmt: skip
    summary = Table(
        "Line, reference and grid",
        ["quantity", "value"],
        [
            ["k = A/C₁ of the line Δ_A = k·Δ_C (4.10)", significant(result["k"], 5)],
            ["regions", REGIONS_EXPLAINED],
            [f"constant inertia (Δ_A = Δ_C = 0), full equations ({unit})", significant(ref, 5)],
            [
                f"constant inertia, averaged ({unit})",
                significant(result["constant_inertia"]["metric_averaged"], 5),
            ],
            ["cells", f"{inputs['n_a']} × {inputs['n_c']}"],
            ["cells whose integration failed", str(result["n_failed_cells"])],
        ],
    )
    warnings: list[str] = []
    if result["n_failed_cells"]:
        warnings.append(
            f"{result['n_failed_cells']} cells did not reach the end of the burn: "
            f"{result['message']}"
        )
    if inputs["base"]["r0_rad_s"] != 0.0:
        warnings.append("r₀ ≠ 0: the averaged estimate (4.5) assumes r₀ = 0.")
    figures = coaxial_figures.design_map_figures(result)
    curves = _extreme_curves(result, settings, warnings)
    if curves:
        figures.update(coaxial_figures.curves_figures({"curves": curves}))
    lo_a, hi_a = inputs["delta_a_range"]
    lo_c, hi_c = inputs["delta_c_range"]
    return Report(
        title="Coaxial bodies of variable mass: design map of the nutation (Fig. 3), job",
        subtitle="Every cell a full simulation of (2.14)–(2.15), computed as a design-map job; "
        "region D, where (4.8) holds, lies above the line Δ_A = k·Δ_C (4.10), N below it, L on it",
        inputs=[
            *coaxial_input_rows(inputs["base"], design_point=False),
            ("Δ_A range (kg·m²)", f"{lo_a:g} … {hi_a:g}"),
            ("Δ_C range (kg·m²)", f"{lo_c:g} … {hi_c:g}"),
            ("grid n_a × n_c", f"{inputs['n_a']} × {inputs['n_c']}"),
            ("metric", f"{metric} ({unit})"),
            ("cells per chunk", str(inputs["cells_per_chunk"])),
        ],
        tables=[_job_table(job), summary, candidates],
        figures=figures,
        replay={},
        warnings=warnings,
    )


# -- satellite simulation --------------------------------------------------------------------
def _satellite_report(job: Job) -> Report:
    result: dict[str, Any] = job.result or {}
    request = _satellite_request(job)
    omega = result["omega1_deg_s"]
    error = result["orientation_error_deg"]
    closed = closed_form_name(result, not moment_from(request.external_moment).is_zero)
    decay = Table(
        "Decay time τ",
        ["quantity", "value (days)"],
        [
            ["τ of the fit (4.2) to the simulated ω₁", significant(result["fitted_tau_days"], 4)],
            ["τ of the same fit to the averaged law (2.8)",
             significant(result["fitted_tau_averaged_days"], 4)],
            ["local τ = −Ω/Ω̇ of (3.3), start → end", first_last(result["tau_local_days"])],
            ["τ = b²/(εa), κ₂ = 0 exponential limit",
             significant(result["tau_exponential_days"], 4)],
            ["synchronous limit (Ω reaches the largest resonance)",
             significant(result["synchronous_limit_days"], 4)],
        ],
    )  # fmt: skip
    agreement = Table(
        "Full equations (1.1)–(1.2) against the averaged theory",
        ["quantity", "value"],
        [
            ["ω₁ at start → end (deg/s)",
             f"{significant(omega[0], 5)} → {significant(omega[-1], 5)}"],
            ["averaged law at the end (deg/s)", significant(result["averaged_deg_s"][-1], 5)],
            [f"closed form {closed} at the end (deg/s)",
             significant(result["closed_form_deg_s"][-1], 5)],
            ["max |trend − averaged| / |averaged|",
             significant(result["max_relative_deviation"], 3)],
            ["drift of h + E_d − W over the whole run (relative)",
             significant(result["invariant_drift"], 3)],
            ["β₀ at Ω(0) (deg)", significant(result["beta0_initial_deg"], 4)],
            ["P₀ at Ω(0) (deg/s)", significant(result["p0_initial_deg_s"], 4)],
            ["orientation error, start → end (deg)",
             f"{significant(error[0], 4)} → {significant(error[-1], 4)}"],
            ["DOP853 steps / evaluations", f"{result['nsteps']} / {result['nfev']}"],
            ["segments (chained chunks of whole revolutions)", str(result["segments"])],
        ],
    )  # fmt: skip
    return Report(
        title="Orientation regime: full equations against the averaged decay law, long run",
        subtitle=f"Satellite in gravity-gradient orientation with {damper_name(request)}: "
        "equations (1.1)–(1.2) from the conical precession (2.3), integrated segment by segment "
        f"as a satellite-simulation job, beside the averaged law (2.8) and the closed form "
        f"{closed}",
        inputs=[
            *orientation_inputs(request),
            ("γ₀ (deg)", f"{request.gamma0_deg:g}"),
            ("εB/C, asymmetry", f"{request.epsilon_b_over_c:g}"),
            ("rtol of DOP853", f"{request.rtol:g}"),
            ("samples (of the run)", f"{request.n_points} ({result['n_samples_run']})"),
            ("revolutions per segment", str(request.segment_revolutions or "automatic")),
        ],
        tables=[
            _job_table(job),
            decay,
            agreement,
            *(
                []
                if result.get("across_resonance") is None
                else [crossing_table(result["across_resonance"])]
            ),
            domain_table(result["applicability"]),
        ],
        figures=simulation_figures(request, result),
        replay={},
        warnings=list(result["warnings"]),
    )


# -- Monte Carlo -----------------------------------------------------------------------------
_UNIT_SUFFIXES = (
    ("_deg_s_per_day", "deg/s per day"), ("_per_day", "1/day"),
    ("_rad_s", "rad/s"), ("_deg_s", "deg/s"), ("_per_s2", "1/s²"), ("_per_s", "1/s"),
    ("_n_m", "N·m"), ("_rad", "rad"), ("_deg", "deg"), ("_s", "s"), ("_over_a", "s"),
)  # fmt: skip
_INERTIAS = ("a1", "a2", "c1", "c2", "delta_a", "delta_c")


def parameter_unit(name: str) -> str:
    """The unit of a dispersible parameter, read from its name (``damper.kappa1_per_s``: 1/s)."""
    parts = name.split(".")
    # An entry of a list (``damper.r_over_a_s.1``) has the list's unit.
    leaf = parts[-2] if parts[-1].isdigit() and len(parts) > 1 else parts[-1]
    if leaf in _INERTIAS:
        return "kg·m²"
    if leaf == "j_over_a":
        return "—"
    return next((unit for suffix, unit in _UNIT_SUFFIXES if leaf.endswith(suffix)), "—")


def _nominal_rows(params: dict[str, Any]) -> list[tuple[str, str]]:
    if params["model"] == "coaxial":
        nominal = CoaxialInputs.model_validate(params["base"]).model_dump()
        return coaxial_input_rows(nominal, design_point=True)
    request = SimulationRequest.model_validate(params["base"])
    return [
        *orientation_inputs(request),
        ("γ₀ (deg)", f"{request.gamma0_deg:g}"),
        ("εB/C, asymmetry", f"{request.epsilon_b_over_c:g}"),
        ("samples of each τ fit", str(request.n_points)),
    ]


def _monte_carlo_report(job: Job) -> Report:
    result: dict[str, Any] = job.result or {}
    params = job.params
    symbol, unit, what = monte_carlo_figures.quantity_labels(result)
    dispersions = Table(
        "Dispersions (parameter = nominal + offset)",
        ["parameter", "unit", "distribution", "scale", "sampled mean", "sampled std"],
        [
            [
                d["parameter"], parameter_unit(d["parameter"]),
                "N(0, scale²)" if d["distribution"] == "normal" else "U(−scale, scale)",
                f"{d['scale']:g}" + (" × |nominal|" if d["relative"] else ""),
                *_mean_std(result["parameters"].get(d["parameter"], [])),
            ]
            for d in params["dispersions"]
        ],
    )  # fmt: skip
    stats = [
        ["valid samples", f"{result['n_valid']} of {result['n_samples']}"],
        [f"mean {symbol} ({unit})", significant(result["mean"], 5)],
        [f"sample std of {symbol}, n − 1 ({unit})", significant(result["std"], 5)],
        [
            f"min … max ({unit})",
            f"{significant(result.get('min'), 5)} … {significant(result.get('max'), 5)}",
        ],
        *[
            [f"{k}th percentile ({unit})", significant(v, 5)]
            for k, v in result["percentiles"].items()
        ],
    ]
    tables = [_job_table(job), Table(f"Distribution of {symbol}, the {what}", ["statistic",
              "value"], stats), dispersions]  # fmt: skip
    warnings = []
    if result["n_invalid"]:
        warnings.append(
            f"{result['n_invalid']} of {result['n_samples']} samples were invalid (outside the "
            "physical range or not converged) and are left out of the statistics."
        )
        tables.append(
            Table(
                f"Invalid samples (the first {len(result['invalid'])})",
                ["sample", "reason"],
                [[str(x["sample"]), x["reason"]] for x in result["invalid"]],
            )
        )
    if 0 < result["n_valid"] < 100:
        warnings.append(
            f"Only {result['n_valid']} valid samples: the outer percentiles are rough estimates."
        )
    if not result["n_valid"]:
        warnings.append("No sample was valid: there is no distribution to draw.")
    study = [
        ("model", monte_carlo_figures.model_text(params)),
        ("quantity", f"{symbol} ({unit}), the {what}"),
        ("samples", str(params["n_samples"])),
        ("seed", str(params["seed"])),
        ("percentiles", ", ".join(f"{p:g}" for p in params["percentiles"])),
        ("histogram bins", str(params["histogram_bins"])),
    ]
    return Report(
        title=f"Monte Carlo dispersion study: distribution of {symbol}",
        subtitle=f"{monte_carlo_figures.model_text(params)}; samples drawn once from the seed, "
        "computed as a monte-carlo job",
        inputs=[*study, *(("nominal: " + k, v) for k, v in _nominal_rows(params))],
        tables=tables,
        figures=monte_carlo_figures.monte_carlo_figures(result, params),
        replay={},
        warnings=warnings,
    )


def _mean_std(values: list[float | None]) -> list[str]:
    x = [v for v in values if v is not None]
    if len(x) < 2:
        return ["—", "—"]
    mean = sum(x) / len(x)
    std = (sum((v - mean) ** 2 for v in x) / (len(x) - 1)) ** 0.5
    return [significant(mean, 5), significant(std, 3)]


# -- refit -----------------------------------------------------------------------------------
def _refit_report(job: Job, entries: list[dict[str, Any]]) -> Report:
    result: dict[str, Any] = job.result or {}
    options = result["options"]
    per_dataset = []
    per_interval = []
    warnings = []
    for e in entries:
        item, fit = e["item"], e["fit"]
        per_dataset.append(
            [
                e["name"], item["dataset_id"], e["sha256"] or "—", item.get("fit_id") or "—",
                _count(item.get("n_intervals")),
                f"{significant(item.get('tau_weighted_days'), 4)} ± "
                f"{significant(item.get('tau_weighted_stderr_days'), 2)}",
                significant(item.get("tau_mean_days"), 4), significant(item.get("tau_std_days"), 3),
                f"{significant(item.get('chi2'), 4)} / {_count(item.get('dof'))}",
                significant(item.get("p_value"), 3), item.get("error") or "fitted",
            ]
        )  # fmt: skip
        if item.get("error"):
            warnings.append(f"{e['label']}: not fitted: {item['error']}")
        elif fit is None:
            warnings.append(f"{e['label']}: its fit {item.get('fit_id')} is no longer stored.")
        for iv in (fit or {}).get("intervals", []):
            lo, hi = iv["tau_ci95_days"]
            per_interval.append(
                [e["label"], iv["label"], (iv["t0"] or "—")[:10], str(iv["n_points"]),
                 significant(iv["tau_days"], 4), f"[{significant(lo, 4)}, {significant(hi, 4)}]",
                 significant(iv["omega0_deg_s"], 4), significant(iv["sigma_deg_s"], 3)]
            )  # fmt: skip
            warnings.extend(f"{e['label']}, interval {iv['label']}: {w}" for w in iv["warnings"])
    sigma = options.get("sigma_deg_s")
    threshold = options.get("threshold_deg_s")
    tables = [
        _job_table(job),
        Table(
            f"Fits: {result['n_fitted']} of {result['n_datasets']} datasets",
            ["dataset", "id", "sha256 of the uploaded file", "fit id", "intervals",
             "weighted τ ± stderr (days)", "mean τ (days)", "std τ, n − 1 (days)", "χ² / dof",
             "p", "status"],
            per_dataset,
        ),
        Table(
            "Per interval",
            ["dataset", "interval", "t₀", "N", "τ (days)", "95% CI τ (days)", "Ω₀ (deg/s)",
             "σ = √(L/N) (deg/s)"],
            per_interval,
        ),
    ]  # fmt: skip
    return Report(
        title=f"Refit of {result['n_datasets']} datasets with one set of options",
        subtitle="Ω(t) = Ω₀·exp(−(t − t₀)/τ) (4.2) fitted by least squares to each free-motion "
        "interval of ω₁, every dataset with the same options, as a refit job",
        inputs=[
            ("datasets", str(len(job.params["dataset_ids"]))),
            ("fit method", f"weighted, σ = {sigma} deg/s" if sigma else "unweighted (the paper's)"),
            ("λ = A/C", f"{options['lambda']}"),
            ("ω₀ (deg/s)", f"{options['omega0_deg_s']}"),
            (
                "re-spin threshold (deg/s)",
                significant(threshold, 5) if threshold else "domain lower bound",
            ),
        ],
        tables=tables,
        figures=refit_figures.refit_figures(entries),
        replay={},
        warnings=warnings,
        sha256=entries[0]["sha256"] if len(entries) == 1 else None,
    )


def build_report(source: JobSource, settings: Settings) -> Report:
    """The self-contained report of a succeeded job (read by :func:`job_source`)."""
    job = source.job
    if job.kind == "design-map":
        report = _design_map_report(job, settings)
    elif job.kind == "satellite-simulation":
        report = _satellite_report(job)
    elif job.kind == "monte-carlo":
        report = _monte_carlo_report(job)
    elif job.kind == "refit":
        report = _refit_report(job, source.refit_entries or [])
    else:
        raise Conflict(f"Jobs of kind {job.kind!r} have no report.", field="job_id")
    replay = source.replay
    warnings = list(report.warnings)
    if job.kind == "refit" and replay.get("datasets") is None:
        warnings.append(
            f"The datasets hold {replay['n_points']} points, too many to embed for a replay in "
            f"one request: POST /api/v1/jobs/{job.id}/resubmit recomputes this refit as a job."
        )
    # The analyst's name of the job heads its report (the title is escaped as HTML text).
    title = f"{job.name}: {report.title}" if job.name else report.title
    return dataclasses.replace(report, title=title, replay=replay, warnings=warnings)
