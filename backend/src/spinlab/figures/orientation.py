"""Figures of the orientation regime, built once here and served as plotly JSON.

β₀(Ω) of the conical precession (2.3) with the resonances of (2.7) and the applicability band
of (4.1); Ω(t) of the full equations (1.1)–(1.2) — raw ω₁ and its per-revolution trend — over
the averaged law (2.8) and the closed form (3.4); the orientation error; the residuals; and Ω(t)
with the local τ of an averaged law alone. Inputs are results in API units (deg, deg/s, days),
as the orientation routes return them; the dashboard and the reports draw exactly this JSON.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go

from spinlab import units
from spinlab.figures.palette import BAND_FILL, BAND_LINE, BASE_LAYOUT, QUALITATIVE
from spinlab.figures.plotly_json import figure_json
from spinlab.physics.conical_precession import beta0_curve_rad

#: One colour per series, the same in every figure and report.
RAW_COLOUR = QUALITATIVE[5]
TREND_COLOUR = QUALITATIVE[0]
AVERAGED_COLOUR = QUALITATIVE[1]
CLOSED_FORM_COLOUR = QUALITATIVE[2]
RESONANCE_COLOUR = QUALITATIVE[3]
MARK_COLOUR = QUALITATIVE[6]
TAU_COLOUR = QUALITATIVE[4]

BETA0_SAMPLES = 600
_BAND_TEXT = "applicability domain of (4.1)"


def _layout(fig: go.Figure, title: str, **layout: Any) -> None:
    # The house layout first, then this figure's own: a key of both is this figure's.
    fig.update_layout(**BASE_LAYOUT)
    fig.update_layout(title_text=title, **layout)


def _sin_beta0_factor(lam: float, omega0_deg_s: float) -> float:
    # sin β₀ = λΩ/(ω₀(4 − 3λ)) of (2.3); the ratio is unit-free, so deg/s serve as well as rad/s.
    return lam / (omega0_deg_s * (4.0 - 3.0 * lam))


def beta0_figure(
    lam: float,
    omega0_deg_s: float,
    applicability: dict[str, Any],
    *,
    omega_mark_deg_s: float | None,
) -> dict[str, Any]:
    """β₀(Ω) of (2.3) up to the existence limit, the resonances of (2.7) and the band of (4.1).

    The axes open on the part that matters (up to a few times the band's upper bound); the
    whole curve, up to β₀ = 90° at the existence limit, is there when the analyst zooms out.
    """
    omega0 = units.deg_s_to_rad_s(omega0_deg_s)
    limit = float(applicability["existence_limit_deg_s"])
    grid = np.linspace(0.0, limit, BETA0_SAMPLES, endpoint=False)[1:]
    beta0 = np.degrees(beta0_curve_rad(lam, omega0, grid * units.DEG))
    omega_max = float(applicability["omega_max_deg_s"])
    omega_min = float(applicability["omega_min_deg_s"])
    x_hi = min(limit, 2.5 * max(omega_max, omega_min, abs(omega_mark_deg_s or 0.0) * 1.2))
    y_hi = 1.15 * math.degrees(math.asin(min(1.0, _sin_beta0_factor(lam, omega0_deg_s) * x_hi)))

    fig = go.Figure()
    fig.add_trace(
        go.Scatter(
            x=grid.tolist(),
            y=beta0.tolist(),
            mode="lines",
            name="β₀(Ω) of the conical precession (2.3)",
            line={"color": TREND_COLOUR, "width": 2},
            hovertemplate="Ω = %{x:.4f} deg/s<br>β₀ = %{y:.3f}°<extra></extra>",
            meta={"role": "beta0"},
        )
    )
    res = applicability.get("resonances") or []
    if res:
        fig.add_trace(
            go.Scatter(
                x=[r["omega_deg_s"] for r in res],
                y=[r["beta0_deg"] for r in res],
                mode="markers",
                name="resonances of (2.7), l = 1…",
                marker={"color": RESONANCE_COLOUR, "size": 9, "symbol": "x"},
                customdata=[[r["l"], r["omega_over_omega0"], r["p0_deg_s"]] for r in res],
                hovertemplate="resonance l = %{customdata[0]} (2.7)<br>Ω = %{x:.4f} deg/s "
                "= %{customdata[1]:.3f} ω₀<br>P₀ = %{customdata[2]:.4f} deg/s"
                "<br>β₀ = %{y:.3f}°<extra></extra>",
                meta={"role": "resonances"},
            )
        )
    if not applicability.get("is_empty", False):
        fig.add_vrect(
            x0=omega_min,
            x1=omega_max,
            fillcolor=BAND_FILL,
            line={"color": BAND_LINE, "width": 1, "dash": "dot"},
            layer="below",
            annotation_text=_BAND_TEXT,
            annotation_position="top left",
        )
    if omega_mark_deg_s is not None:
        fig.add_vline(
            x=abs(omega_mark_deg_s),
            line={"color": MARK_COLOUR, "width": 1, "dash": "dash"},
            annotation_text="Ω(0)",
            annotation_position="bottom right",
        )
    _layout(
        fig,
        "Tilt β₀ of the precession axis against the spin rate Ω",
        xaxis={"title": {"text": "Ω (deg/s)"}, "range": [0.0, x_hi]},
        yaxis={"title": {"text": "β₀ (deg)"}, "range": [0.0, y_hi]},
        meta={"kind": "orientation", "figure": "beta0"},
    )
    return figure_json(fig)


def _add_band(fig: go.Figure, applicability: dict[str, Any]) -> None:
    if applicability.get("is_empty", False):
        return
    fig.add_hrect(
        y0=applicability["omega_min_deg_s"],
        y1=applicability["omega_max_deg_s"],
        fillcolor=BAND_FILL,
        line={"color": BAND_LINE, "width": 1, "dash": "dot"},
        layer="below",
        annotation_text=_BAND_TEXT,
        annotation_position="top right",
    )


def _line(
    x: Sequence[float],
    y: Sequence[float | None],
    name: str,
    colour: str,
    *,
    width: float = 2,
    dash: str = "solid",
    hover: str,
    role: str,
    yaxis: str | None = None,
) -> go.Scatter:
    trace = go.Scatter(
        x=x,
        y=y,
        mode="lines",
        name=name,
        line={"color": colour, "width": width, "dash": dash},
        hovertemplate=hover + "<extra></extra>",
        meta={"role": role},
    )
    if yaxis is not None:
        trace.update(yaxis=yaxis)
    return trace


def closed_form_name(result: dict[str, Any], external_moment: bool = False) -> str:
    """(3.4) of the flywheel, (3.1) of the fluid damper (with the external moment if any).

    (3.4) has no term for an external moment: with one the flywheel's series is (2.9).
    """
    if result.get("damper_type") == "fluid":
        return "(3.1)"
    return "(2.9)" if external_moment else "(3.4)"


def omega_figure(result: dict[str, Any], *, external_moment: bool = False) -> dict[str, Any]:
    """ω₁ of the full solution and its trend over the averaged law (2.8) and the closed form."""
    t = result["t_days"]
    closed_name = closed_form_name(result, external_moment)
    hover = "t = %{x:.3f} d<br>%{fullData.name}: %{y:.5f} deg/s"
    fig = go.Figure()
    fig.add_trace(
        _line(
            t,
            result["omega1_deg_s"],
            "ω₁, full equations",
            RAW_COLOUR,
            width=1,
            hover=hover,
            role="raw",
        )
    )
    fig.add_trace(
        _line(
            t,
            result["omega1_trend_deg_s"],
            "ω₁ per-revolution mean",
            TREND_COLOUR,
            width=2.5,
            hover=hover,
            role="trend",
        )
    )
    fig.add_trace(
        _line(
            t,
            result["averaged_deg_s"],
            "averaged law (2.8), exact cos²β₀",
            AVERAGED_COLOUR,
            dash="dash",
            hover=hover,
            role="averaged",
        )
    )
    fig.add_trace(
        _line(
            t,
            result["closed_form_deg_s"],
            f"closed form {closed_name}, cos²β₀ ≈ 1",
            CLOSED_FORM_COLOUR,
            dash="dot",
            hover=hover,
            role="closed-form",
        )
    )
    _add_band(fig, result["applicability"])
    if result.get("evolution") is not None:
        # the resonances the run meets and where (2.8) passed them
        _add_resonances(fig, {**result, "omega_deg_s": result["omega1_deg_s"]})
    _layout(
        fig,
        "Spin rate: full equations (1.1)–(1.2) against the averaged theory",
        xaxis_title="t (days)",
        yaxis_title="Ω, ω₁ (deg/s)",
        meta={"kind": "orientation", "figure": "omega"},
    )
    return figure_json(fig)


def orientation_error_figure(
    result: dict[str, Any], *, lam: float, omega0_deg_s: float
) -> dict[str, Any]:
    """Angle between Ox₁ and the local vertical, with β₀(Ω) along the averaged law beside it."""
    t = result["t_days"]
    factor = _sin_beta0_factor(lam, omega0_deg_s)
    quasi_static = [
        None if w is None else math.degrees(math.asin(min(1.0, abs(w) * factor)))
        for w in result["averaged_deg_s"]
    ]
    hover = "t = %{x:.3f} d<br>%{fullData.name}: %{y:.3f}°"
    fig = go.Figure()
    fig.add_trace(
        _line(
            t,
            result["orientation_error_deg"],
            "angle Ox₁ to −OX₃, full equations",
            TREND_COLOUR,
            width=1.5,
            hover=hover,
            role="orientation-error",
        )
    )
    fig.add_trace(
        _line(
            t,
            quasi_static,
            "|β₀(Ω)| along the averaged law",
            AVERAGED_COLOUR,
            dash="dash",
            hover=hover,
            role="beta0-averaged",
        )
    )
    _layout(
        fig,
        "Orientation error: angle between the symmetry axis and the local vertical",
        xaxis_title="t (days)",
        yaxis_title="orientation error (deg)",
        meta={"kind": "orientation", "figure": "orientation_error"},
    )
    return figure_json(fig)


def residuals_figure(result: dict[str, Any], *, external_moment: bool = False) -> dict[str, Any]:
    """Full minus averaged: the trend's deviation, O(ε) by the averaging theorem, and (3.4)'s."""
    t = result["t_days"]
    averaged = result["averaged_deg_s"]
    closed = [
        None if a is None else c - a
        for c, a in zip(result["closed_form_deg_s"], averaged, strict=True)
    ]
    closed_name = closed_form_name(result, external_moment)
    raw = [
        None if a is None else w - a for w, a in zip(result["omega1_deg_s"], averaged, strict=True)
    ]
    hover = "t = %{x:.3f} d<br>%{fullData.name}: %{y:.2e} deg/s"
    fig = go.Figure()
    fig.add_trace(
        _line(
            t,
            raw,
            "ω₁ − averaged law (short-period motion)",
            RAW_COLOUR,
            width=1,
            hover=hover,
            role="raw-residual",
        )
    )
    fig.add_trace(
        _line(
            t,
            result["residual_deg_s"],
            "ω₁ trend − averaged law",
            TREND_COLOUR,
            hover=hover,
            role="residual",
        )
    )
    fig.add_trace(
        _line(
            t,
            closed,
            f"closed form {closed_name} − averaged law",
            CLOSED_FORM_COLOUR,
            dash="dot",
            hover=hover,
            role="closed-form-residual",
        )
    )
    # The cos²β₀ ≈ 1 error of (3.4) is larger than the O(ε) residual and would flatten it:
    # listed in the legend, drawn on a click.
    fig.data[-1].visible = "legendonly"
    fig.add_hline(y=0.0, line={"color": "#555", "width": 1})
    _layout(
        fig,
        "Residuals of the full solution against the averaged law (2.8)",
        xaxis_title="t (days)",
        yaxis={"title": {"text": "residual (deg/s)"}, "exponentformat": "power"},
        meta={"kind": "orientation", "figure": "residuals"},
    )
    return figure_json(fig)


def simulation_figures(
    result: dict[str, Any], *, lam: float, omega0_deg_s: float, external_moment: bool = False
) -> dict[str, dict[str, Any]]:
    """Every figure of a simulation, by name; ``external_moment`` names the closed form (2.9)."""
    figures = {
        "omega": omega_figure(result, external_moment=external_moment),
        "orientation_error": orientation_error_figure(result, lam=lam, omega0_deg_s=omega0_deg_s),
        "residuals": residuals_figure(result, external_moment=external_moment),
        "beta0": beta0_figure(
            lam,
            omega0_deg_s,
            result["applicability"],
            omega_mark_deg_s=result["omega1_deg_s"][0],
        ),
    }
    if result.get("across_resonance") is not None:
        figures["across_resonance"] = across_resonance_figure(result)
    return figures


def across_resonance_figure(result: dict[str, Any]) -> dict[str, Any]:
    """The full equations beside (2.8) across resonances: per-revolution means, and their ratio.

    Upper panel: the mean of ω₁ of the full equations and of Ω of (2.8) over each orbital
    revolution, with the resonant rates of (2.7) the run meets and the passages of (2.8) marked.
    Lower panel: full / averaged − 1, O(ε) between resonances (§2, after (2.8)); a passage
    through a resonance that the motion excites shows as a step in it.
    """
    across = result["across_resonance"]
    mid = across["revolution_mid_days"]
    hover = "t = %{x:.3f} d<br>%{fullData.name}: %{y:.5f} deg/s"
    fig = go.Figure()
    fig.add_trace(
        _line(
            mid,
            across["full_mean_deg_s"],
            "ω₁ per revolution, full equations",
            TREND_COLOUR,
            width=2.5,
            hover=hover,
            role="full-mean",
        )
    )
    fig.add_trace(
        _line(
            mid,
            across["averaged_mean_deg_s"],
            "Ω per revolution, (2.8) through the resonances",
            AVERAGED_COLOUR,
            dash="dash",
            hover=hover,
            role="averaged-mean",
        )
    )
    resonance_marks = {
        "omega_deg_s": [w for w in across["full_mean_deg_s"] if w is not None],
        "t_days": mid,
        "applicability": {"resonances": (result.get("evolution") or {}).get("resonances", [])},
        "evolution": result.get("evolution"),
    }
    _add_resonances(fig, resonance_marks)
    fig.add_trace(
        _line(
            mid,
            across["relative_deviation"],
            "full / averaged − 1",
            RAW_COLOUR,
            width=1.5,
            hover="t = %{x:.3f} d<br>deviation %{y:.2e}",
            role="deviation",
            yaxis="y2",
        )
    )
    for p in (result.get("evolution") or {}).get("passages", []):
        fig.add_vline(x=p["t_days"], line={"color": RESONANCE_COLOUR, "width": 1, "dash": "dot"})
    _layout(
        fig,
        "Full equations beside the averaged law (2.8) across resonances",
        xaxis_title="t (days)",
        yaxis={"title": {"text": "mean per revolution (deg/s)"}, "domain": [0.38, 1.0]},
        yaxis2={
            "title": {"text": "relative deviation"},
            "domain": [0.0, 0.28],
            "anchor": "x",
            "exponentformat": "power",
        },
        meta={"kind": "orientation", "figure": "across_resonance"},
    )
    return figure_json(fig)


def _add_resonances(fig: go.Figure, result: dict[str, Any]) -> None:
    """The resonant rates of (2.7) the run meets, and where Ω passed them."""
    omega = [w for w in result["omega_deg_s"] if w is not None]
    t = result["t_days"]
    if not omega or not t:
        return
    sign = 1.0 if omega[0] >= 0 else -1.0
    top = max(abs(w) for w in omega)
    bottom = min(abs(w) for w in omega)
    levels = [
        r
        for r in result["applicability"]["resonances"]
        if bottom <= r["omega_deg_s"] <= top  # the ones the run meets
    ]
    if levels:
        xs: list[float | None] = []
        ys: list[float | None] = []
        texts: list[str | None] = []
        for r in levels:
            label = f"l = {r['l']}" if r["m"] is None else f"l = {r['l']}, m = {r['m']}"
            xs += [t[0], t[-1], None]
            ys += [sign * r["omega_deg_s"]] * 2 + [None]
            texts += [f"{label} of {r['condition']}"] * 2 + [None]
        fig.add_trace(
            go.Scatter(
                x=xs,
                y=ys,
                text=texts,
                mode="lines",
                name="resonances of (2.7)",
                line={"color": RESONANCE_COLOUR, "width": 1, "dash": "dot"},
                hovertemplate="resonance %{text}<br>Ω = %{y:.5f} deg/s<extra></extra>",
                meta={"role": "resonances"},
            )
        )
    passages = (result.get("evolution") or {}).get("passages") or []
    if passages:
        fig.add_trace(
            go.Scatter(
                x=[p["t_days"] for p in passages],
                y=[p["omega_deg_s"] for p in passages],
                mode="markers",
                name="passage of a resonance",
                marker={"color": RESONANCE_COLOUR, "size": 8, "symbol": "x"},
                hovertemplate="passed at t = %{x:.3f} d<br>Ω = %{y:.5f} deg/s<extra></extra>",
                meta={"role": "passages"},
            )
        )


def decay_law_figure(result: dict[str, Any]) -> dict[str, Any]:
    """Ω(t) of one averaged law, and its local decay time −Ω/Ω̇ on a second axis."""
    t = result["t_days"]
    law = "exact average (2.8)" if result["law"] == "exact-average" else "closed form"
    if result["law"] == "closed-form":
        law += " (3.4)" if result["damper_type"] == "flywheel" else " (3.1)"
    fig = go.Figure()
    fig.add_trace(
        _line(
            t,
            result["omega_deg_s"],
            f"Ω(t), {law}",
            AVERAGED_COLOUR,
            hover="t = %{x:.3f} d<br>Ω = %{y:.5f} deg/s",
            role="omega",
        )
    )
    fig.add_trace(
        _line(
            t,
            result["tau_days_local"],
            "local τ = −Ω/Ω̇",
            TAU_COLOUR,
            dash="dash",
            hover="t = %{x:.3f} d<br>τ = %{y:.3f} d",
            role="tau-local",
            yaxis="y2",
        )
    )
    _add_band(fig, result["applicability"])
    _add_resonances(fig, result)
    _layout(
        fig,
        f"Averaged spin decay of the {result['damper_type']} damper: {law}",
        xaxis_title="t (days)",
        yaxis={"title": {"text": "Ω (deg/s)"}},
        yaxis2={
            "title": {"text": "local τ (days)"},
            "overlaying": "y",
            "side": "right",
            "showgrid": False,
            # Four significant digits: a local τ that barely changes read 8.5104, 8.5225, ….
            "tickformat": ".4~g",
            "nticks": 6,
        },
        meta={"kind": "orientation", "figure": "decay"},
    )
    fig.update_layout(margin={"r": 70})  # room for the second axis
    return figure_json(fig)


def required_moments_figure(
    t_days: Sequence[float],
    exponential_deg_s: Sequence[float],
    line_deg_s: Sequence[float],
    *,
    gap_at_days: float,
    gap_between_deg_s: tuple[float, float],
    tau_days: float,
) -> dict[str, Any]:
    """Ω(t) over one interval under either external moment alone (§4's check of (2.9)).

    The linear moment −kω₁ with k/A = 1/τ gives the observed exponential (4.2) itself; the
    constant moment takes Ω along a straight line to the same end, and the vertical segment
    marks where the two are farthest apart.
    """
    fig = go.Figure()
    fig.add_trace(
        _line(
            t_days,
            exponential_deg_s,
            "exponential (4.2) = −kω₁ alone",
            AVERAGED_COLOUR,
            hover=f"τ = {tau_days:.4g} d<br>t = %{{x:.3f}} d<br>Ω = %{{y:.5f}} deg/s",
            role="exponential",
        )
    )
    fig.add_trace(
        _line(
            t_days,
            line_deg_s,
            "constant M_c alone",
            CLOSED_FORM_COLOUR,
            dash="dash",
            hover="t = %{x:.3f} d<br>Ω = %{y:.5f} deg/s",
            role="constant",
        )
    )
    low, high = gap_between_deg_s
    fig.add_trace(
        go.Scatter(
            x=[gap_at_days, gap_at_days],
            y=[low, high],
            mode="lines+markers",
            name=f"largest gap {abs(high - low):.3g} deg/s",
            line={"color": MARK_COLOUR, "width": 2},
            marker={"size": 7},
            hovertemplate="t = %{x:.3f} d<br>Ω = %{y:.5f} deg/s<extra></extra>",
            meta={"role": "gap"},
        )
    )
    _layout(
        fig,
        "Ω under either moment alone",
        xaxis_title="t − t₀ (days)",
        yaxis={"title": {"text": "Ω (deg/s)"}},
        meta={"kind": "orientation", "figure": "required-moments"},
    )
    return figure_json(fig)
