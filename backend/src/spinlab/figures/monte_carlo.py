"""Figures of a Monte Carlo dispersion study (the ``monte-carlo`` job), served as plotly JSON.

The distribution of the studied quantity — the decay time τ of the fit (4.2) for the satellite
with the flywheel damper, a nutation-angle metric of the full equations (2.14)–(2.15) for the
coaxial bodies — as a histogram with its percentiles and mean, as an empirical distribution
function on which the percentiles are read, and against each dispersed parameter, so that the
analyst sees which dispersion drives the spread. Input is the job's result and parameters.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import plotly.graph_objects as go

from spinlab.figures.palette import BASE_LAYOUT, SUBTITLE_MARGIN_TOP, colour, titled
from spinlab.figures.plotly_json import escape_text, figure_json

#: Symbol, unit as printed on an axis, and what the quantity is.
QUANTITIES: dict[str, tuple[str, str, str]] = {
    "tau": ("τ", "days", "decay time of the fit (4.2)"),
    "max_theta": ("max θ", "rad", "largest nutation angle over the burn"),
    "final_theta": ("θ(T)", "rad", "nutation angle at the end of the burn"),
    "mean_theta2": ("⟨θ²⟩", "rad²", "mean square nutation angle (1/T)∫θ² dt"),
}
#: How a dispersed parameter (a field of the study's base) is named on a chart: its symbol in
#: the papers and its unit. A field not listed is shown as it is named in the request.
PARAMETER_LABELS: dict[str, str] = {
    "a1": "A₁ (kg·m²)",
    "a2": "A₂ (kg·m²)",
    "c1": "C₁ (kg·m²)",
    "c2": "C₂ (kg·m²)",
    "delta_a": "Δ_A (kg·m²)",
    "delta_c": "Δ_C (kg·m²)",
    "burn_time_s": "burn time T (s)",
    "sigma0_rad_s": "σ₀ (rad/s)",
    "r0_rad_s": "r₀ (rad/s)",
    "gamma0_rad": "γ(0) (rad)",
    "psi0_rad": "ψ(0) (rad)",
    "transverse_rate_rad_s": "transverse rate √(p₂² + q₂²) (rad/s)",
    "g0": "G(0)",
    "s0_rad": "s₀ (rad)",
    "phi0_rad": "φ(0) (rad)",
    "delta0_rad": "δ(0) (rad)",
    "m_delta_n_m": "M_δ (N·m)",
    "lambda": "λ",
    "omega0_deg_s": "ω₀ (deg/s)",
    "omega_initial_deg_s": "Ω(0) (deg/s)",
    "duration_days": "duration (days)",
    "damper.j_over_a": "ε = J/A",
    "damper.kappa1_per_s": "κ₁ (1/s)",
    "damper.kappa2_per_s2": "κ₂ (1/s²)",
    "damper.r22_plus_r33_over_a": "(R₂₂ + R₃₃)/A (s)",
    **{
        f"damper.r_over_a_s.{i}": f"R{ij}/A (s)"
        for i, ij in enumerate(("₁₁", "₂₂", "₃₃", "₁₂", "₁₃", "₂₃"))
    },
    "external_moment.constant_deg_s_per_day": "M_c/A (deg/s per day)",
    "external_moment.linear_per_day": "k/A (1/day)",
}
MEAN_COLOUR = "#000000"
BAR_COLOUR = "rgba(86, 180, 233, 0.55)"
BAR_LINE = "#0072B2"
#: Points drawn per dispersed parameter in the sensitivity figure; the correlation in its
#: legend uses every valid sample. The samples are independent, so the first ones are a fair
#: subsample.
MAX_SCATTER_POINTS = 2000


def parameter_label(parameter: str) -> str:
    """The symbol and unit of a dispersed parameter, e.g. "A₁ (kg·m²)" for ``a1``."""
    return PARAMETER_LABELS.get(parameter, parameter)


def _symbol(parameter: str) -> str:
    """The symbol alone, e.g. "A₁" for ``a1``, for a hover line that gives the unit after it."""
    return parameter_label(parameter).split(" (")[0]


def quantity_labels(result: dict[str, Any]) -> tuple[str, str, str]:
    """Symbol, unit and description of the studied quantity of a result."""
    quantity = str(result["quantity"])
    return QUANTITIES.get(quantity, (quantity, str(result.get("unit", "")), quantity))


def model_text(params: dict[str, Any]) -> str:
    """Which model and which computation of the quantity the study used."""
    if params.get("model") == "coaxial":
        return "coaxial bodies of variable mass, full equations (2.14)–(2.15)"
    if params.get("tau_method") == "averaged":
        return "satellite with the flywheel damper, τ fitted to the averaged law (2.8)"
    return "satellite with the flywheel damper, τ fitted to ω₁ of the full equations (1.1)–(1.2)"


def _axis_title(result: dict[str, Any]) -> str:
    symbol, unit, _ = quantity_labels(result)
    return f"{symbol} ({unit})"


def _subtitle(result: dict[str, Any], params: dict[str, Any]) -> str:
    dispersed = ", ".join(
        escape_text(_symbol(str(d["parameter"]))) for d in params.get("dispersions", [])
    )
    return (
        f"{model_text(params)}; {result['n_valid']} valid of {result['n_samples']} samples; "
        f"dispersed: {dispersed}; seed {result['seed']}"
    )


def _percentile_label(key: str) -> str:
    return f"P{key}"


def histogram_figure(result: dict[str, Any], params: dict[str, Any]) -> dict[str, Any]:
    """Histogram of the valid samples with a line at every percentile and at the mean."""
    symbol, unit, what = quantity_labels(result)
    hist = result["histogram"]
    edges = np.asarray(hist["edges"], dtype=np.float64)
    counts = np.asarray(hist["counts"], dtype=np.float64)
    centres = 0.5 * (edges[:-1] + edges[1:])
    widths = np.diff(edges)
    fig = go.Figure()
    fig.add_trace(
        go.Bar(
            x=centres,
            y=counts,
            width=widths,
            name=f"samples per bin ({len(counts)} bins)",
            marker={"color": BAR_COLOUR, "line": {"color": BAR_LINE, "width": 1}},
            customdata=np.stack([edges[:-1], edges[1:]], axis=-1),
            hovertemplate=f"{symbol} in [%{{customdata[0]:.4g}}, %{{customdata[1]:.4g}}] {unit}"
            "<br>%{y} samples<extra></extra>",
            meta={"role": "histogram"},
        )
    )
    top = float(counts.max()) * 1.08 if counts.size else 1.0
    for index, (key, value) in enumerate(result["percentiles"].items()):
        fig.add_trace(
            go.Scatter(
                x=[value, value],
                y=[0.0, top],
                mode="lines",
                name=f"{_percentile_label(key)} = {value:.4g} {unit}",
                line={"color": colour(index), "width": 2, "dash": "dash"},
                hovertemplate=f"{key}th percentile: {symbol} = {value:.5g} {unit}<extra></extra>",
                meta={"role": "percentile", "percentile": float(key)},
            )
        )
    mean, std = result["mean"], result["std"]
    fig.add_trace(
        go.Scatter(
            x=[mean, mean],
            y=[0.0, top],
            mode="lines",
            name=f"mean = {mean:.4g} {unit} (std {std:.3g})",
            line={"color": MEAN_COLOUR, "width": 2.5},
            hovertemplate=f"mean {symbol} = {mean:.5g} {unit}, sample std {std:.4g} {unit}"
            "<extra></extra>",
            meta={"role": "mean"},
        )
    )
    fig.update_layout(BASE_LAYOUT)
    fig.update_layout(
        title=titled(f"Distribution of {symbol}, the {what}", _subtitle(result, params)),
        margin={"t": SUBTITLE_MARGIN_TOP},
        xaxis_title=_axis_title(result),
        yaxis={"title": {"text": "samples per bin"}, "range": [0.0, top]},
        bargap=0.0,
        meta={"kind": "monte-carlo", "figure": "histogram", "quantity": result["quantity"]},
    )
    return figure_json(fig)


def _valid(values: list[float | None]) -> np.ndarray:
    return np.array([v for v in values if v is not None], dtype=np.float64)


def cdf_figure(result: dict[str, Any], params: dict[str, Any]) -> dict[str, Any]:
    """Empirical distribution function of the valid samples, with the percentiles marked."""
    symbol, unit, what = quantity_labels(result)
    x = np.sort(_valid(result["values"]))
    fraction = np.arange(1, x.size + 1, dtype=np.float64) / x.size
    fig = go.Figure()
    fig.add_trace(
        go.Scatter(
            x=x,
            y=fraction,
            mode="lines",
            line={"color": BAR_LINE, "width": 2, "shape": "hv"},
            name="fraction of valid samples ≤ x",
            hovertemplate=f"{symbol} = %{{x:.5g}} {unit}<br>fraction ≤ x: %{{y:.4f}}"
            "<extra></extra>",
            meta={"role": "cdf"},
        )
    )
    keys = list(result["percentiles"])
    fig.add_trace(
        go.Scatter(
            x=[result["percentiles"][k] for k in keys],
            y=[float(k) / 100.0 for k in keys],
            mode="markers+text",
            text=[_percentile_label(k) for k in keys],
            textposition="middle right",
            marker={"color": [colour(i) for i in range(len(keys))], "size": 10},
            name="percentiles",
            hovertemplate=f"%{{text}}: {symbol} = %{{x:.5g}} {unit}<extra></extra>",
            meta={"role": "percentiles"},
        )
    )
    fig.update_layout(BASE_LAYOUT)
    fig.update_layout(
        title=titled(f"Empirical distribution of {symbol}, the {what}", _subtitle(result, params)),
        margin={"t": SUBTITLE_MARGIN_TOP},
        xaxis_title=_axis_title(result),
        yaxis={"title": {"text": "fraction of valid samples ≤ x"}, "range": [0.0, 1.02]},
        meta={"kind": "monte-carlo", "figure": "cdf", "quantity": result["quantity"]},
    )
    return figure_json(fig)


def sensitivity_figure(result: dict[str, Any], params: dict[str, Any]) -> dict[str, Any]:
    """The quantity against each dispersed parameter, in standard deviations of its samples.

    One axis serves every parameter whatever its unit: a sample's offset from the parameter's
    sample mean divided by its sample standard deviation. The legend gives Pearson's r of the
    quantity with each parameter over all valid samples.
    """
    symbol, unit, what = quantity_labels(result)
    values = result["values"]
    valid = np.array([v is not None for v in values], dtype=bool)
    y_all = np.array([np.nan if v is None else v for v in values], dtype=np.float64)
    fig = go.Figure()
    for index, (name, sampled) in enumerate(result["parameters"].items()):
        p = np.array([np.nan if v is None else v for v in sampled], dtype=np.float64)
        keep = valid & np.isfinite(p)
        spread = float(np.std(p[keep], ddof=1)) if keep.sum() > 1 else 0.0
        if spread == 0.0:
            continue
        z = (p[keep] - float(np.mean(p[keep]))) / spread
        y = y_all[keep]
        r = float(np.corrcoef(z, y)[0, 1]) if float(np.std(y)) > 0.0 else float("nan")
        # A minus sign, not a hyphen, as in every other number on the page.
        r_text = f"r = {r:+.2f}".replace("-", "−") if np.isfinite(r) else "r undefined"
        shown_name = escape_text(parameter_label(name))
        shown = slice(0, MAX_SCATTER_POINTS)
        fig.add_trace(
            go.Scatter(
                x=z[shown],
                y=y[shown],
                customdata=p[keep][shown],
                mode="markers",
                name=f"{shown_name}: {r_text}",
                marker={"color": colour(index), "size": 5, "opacity": 0.6},
                hovertemplate=f"{shown_name}: %{{customdata:.5g}} (%{{x:+.2f}} σ)"
                f"<br>{symbol} = %{{y:.5g}} {unit}<extra></extra>",
                meta={"role": "parameter", "parameter": name, "pearson_r": r_text},
            )
        )
    fig.update_layout(BASE_LAYOUT)
    fig.update_layout(
        title=titled(
            f"{symbol}, the {what}, against each dispersed parameter",
            "offset of the parameter from its sample mean in sample standard deviations; "
            "r: Pearson correlation over all valid samples",
        ),
        margin={"t": SUBTITLE_MARGIN_TOP},
        xaxis_title="(parameter − sample mean) / sample std (standard deviations)",
        yaxis_title=_axis_title(result),
        meta={"kind": "monte-carlo", "figure": "sensitivity", "quantity": result["quantity"]},
    )
    return figure_json(fig)


def monte_carlo_figures(result: dict[str, Any], params: dict[str, Any]) -> dict[str, Any]:
    """Every figure of a study, by name; none when no sample was valid."""
    if not result.get("n_valid"):
        return {}
    return {
        "histogram": histogram_figure(result, params),
        "cdf": cdf_figure(result, params),
        "sensitivity": sensitivity_figure(result, params),
    }
