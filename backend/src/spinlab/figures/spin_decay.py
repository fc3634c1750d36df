"""Figures of a spin-decay fit, built once here and served as plotly JSON.

The dashboard renders these exactly; reports embed the same JSON. Input is a stored fit
result (API units: days and deg/s).
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import plotly.graph_objects as go

from spinlab.figures.palette import BAND_FILL, BAND_LINE, BASE_LAYOUT, colour

CURVE_SAMPLES = 120


def _figure_json(fig: go.Figure) -> dict[str, Any]:
    loaded: dict[str, Any] = json.loads(fig.to_json())
    return loaded


def _curve_end_days(interval: dict[str, Any]) -> float:
    """The fitted curve runs on to the re-spin time, but not far past the data."""
    t = interval.get("t_days") or [0.0]
    t_end = max(t[-1], interval.get("respin_after_days") or 0.0)
    return float(min(t_end, t[-1] * 1.5 + 1.0))


def _x_range(result: dict[str, Any]) -> list[float]:
    """One time axis for the decay and residual figures, so linked views start aligned."""
    end = max((_curve_end_days(iv) for iv in result["intervals"]), default=1.0)
    pad = 0.03 * max(end, 1.0)
    return [-pad, end + pad]


def _curve(interval: dict[str, Any]) -> tuple[list[float], list[float]] | None:
    omega0, tau = interval.get("omega0_deg_s"), interval.get("tau_days")
    if omega0 is None or tau is None or not interval.get("t_days"):
        return None
    grid = np.linspace(0.0, _curve_end_days(interval), CURVE_SAMPLES)
    return grid.tolist(), (omega0 * np.exp(-grid / tau)).tolist()


def decay_figure(result: dict[str, Any]) -> dict[str, Any]:
    """Measured ω₁ and the fitted Ω(t) = Ω₀·exp(−(t−t₀)/τ) (4.2) of every interval."""
    fig = go.Figure()
    for index, interval in enumerate(result["intervals"]):
        label = str(interval["label"])
        c = colour(index)
        tau = interval.get("tau_days")
        tau_text = f"τ = {tau:.2f} d" if tau is not None else "τ not estimated"
        outside = interval.get("outside_domain") or []
        symbols = ["circle-open" if o else "circle" for o in outside] or "circle"
        fig.add_trace(
            go.Scatter(
                x=interval["t_days"],
                y=interval["omega1_deg_s"],
                mode="markers",
                name=f"{label}: measured",
                legendgroup=label,
                marker={"color": c, "size": 8, "symbol": symbols},
                customdata=[[label, "outside domain" if o else ""] for o in outside] or None,
                hovertemplate="interval %{customdata[0]}<br>t − t₀ = %{x:.3f} d"
                "<br>ω₁ = %{y:.4f} deg/s<br>%{customdata[1]}<extra></extra>",
                meta={"interval": label, "role": "measured"},
            )
        )
        curve = _curve(interval)
        if curve is not None:
            fig.add_trace(
                go.Scatter(
                    x=curve[0],
                    y=curve[1],
                    mode="lines",
                    name=f"{label}: fit, {tau_text}",
                    legendgroup=label,
                    line={"color": c, "width": 2},
                    hovertemplate=f"interval {label} fit<br>t − t₀ = %{{x:.3f}} d"
                    "<br>Ω = %{y:.4f} deg/s<extra></extra>",
                    meta={"interval": label, "role": "fit"},
                )
            )
    domain = result["domain"]
    fig.add_hrect(
        y0=domain["omega_min_deg_s"],
        y1=domain["omega_max_deg_s"],
        fillcolor=BAND_FILL,
        line={"color": BAND_LINE, "width": 1, "dash": "dot"},
        layer="below",
        annotation_text="applicability domain of (4.1)",
        annotation_position="top right",
    )
    fig.update_layout(
        **BASE_LAYOUT,
        title_text="Spin rate ω₁ and fitted exponential decay per interval",
        xaxis={"title": {"text": "t − t₀ (days)"}, "range": _x_range(result)},
        yaxis_title="ω₁ (deg/s)",
        meta={"kind": "spin-decay", "figure": "decay"},
    )
    return _figure_json(fig)


def residuals_figure(result: dict[str, Any]) -> dict[str, Any]:
    """Residuals ω₁ − Ω(tᵢ) of every interval, with the paper's 0.005 deg/s accuracy marked."""
    fig = go.Figure()
    for index, interval in enumerate(result["intervals"]):
        label = str(interval["label"])
        fig.add_trace(
            go.Scatter(
                x=interval["t_days"],
                y=interval["residuals_deg_s"],
                mode="markers+lines",
                name=label,
                legendgroup=label,
                marker={"color": colour(index), "size": 7},
                line={"color": colour(index), "width": 1, "dash": "dot"},
                hovertemplate=f"interval {label}<br>t − t₀ = %{{x:.3f}} d"
                "<br>residual = %{y:.4f} deg/s<extra></extra>",
                meta={"interval": label, "role": "residual"},
            )
        )
    fig.add_hrect(y0=-0.005, y1=0.005, fillcolor="rgba(0,0,0,0.06)", line_width=0, layer="below")
    fig.add_hline(y=0.0, line={"color": "#555", "width": 1})
    fig.update_layout(
        **BASE_LAYOUT,
        title_text="Residuals ω₁ − Ω(tᵢ) (band: ±0.005 deg/s measurement accuracy)",
        xaxis={"title": {"text": "t − t₀ (days)"}, "range": _x_range(result)},
        yaxis_title="residual (deg/s)",
        meta={"kind": "spin-decay", "figure": "residuals"},
    )
    return _figure_json(fig)


def fit_figures(result: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Every figure of a fit, by name."""
    return {"decay": decay_figure(result), "residuals": residuals_figure(result)}
