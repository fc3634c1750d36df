"""Figures of a spin-decay fit, built once here and served as plotly JSON.

The dashboard renders these exactly; reports embed the same JSON. Input is a stored fit
result (API units: days and deg/s).
"""

from __future__ import annotations

from datetime import datetime, timedelta
from typing import Any

import numpy as np
import plotly.graph_objects as go

from spinlab.figures.palette import (
    BAND_FILL,
    BAND_LINE,
    BASE_LAYOUT,
    SUBTITLE_MARGIN_TOP,
    colour,
    titled,
)
from spinlab.figures.plotly_json import escape_text, figure_json, interval_name
from spinlab.figures.point_thinning import thinned_indices, thinning_note, trace_budget

CURVE_SAMPLES = 120
#: Above this many samples an interval is drawn as a line: thousands of markers (a simulated
#: log) would hide the fitted curve under them.
DENSE_POINTS = 300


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


def _pick(values: list[Any], keep: Any) -> list[Any]:
    return values if len(keep) == len(values) else [values[i] for i in keep]


def _excluded(interval: dict[str, Any]) -> list[bool]:
    """Per point: left out of the fit (fits stored before exclusions have no mask)."""
    mask = interval.get("excluded")
    return [bool(e) for e in mask] if mask else [False] * len(interval["t_days"])


def _symbols(interval: dict[str, Any]) -> list[str]:
    outside = interval.get("outside_domain") or [False] * len(interval["t_days"])
    return ["circle-open" if o else "circle" for o in outside]


def _point_data(interval: dict[str, Any], indices: list[int]) -> list[list[Any]]:
    """Per point ``[interval label, index in the interval, note]``: a click on a point names
    the point to exclude (``excluded_points``) whatever trace it was drawn in. The label is
    escaped like every label in a figure (a hover template may show customdata as markup);
    the dashboard decodes it."""
    label = escape_text(interval["label"])
    outside = interval.get("outside_domain") or [False] * len(interval["t_days"])
    return [[label, i, "outside domain" if outside[i] else ""] for i in indices]


def _add_excluded(fig: go.Figure, interval: dict[str, Any], key: str, what: str, c: str) -> None:
    """The interval's excluded points as crosses in its colour, in its legend group, so that
    they show and hide with it and read as outliers the fit left out."""
    excluded = [i for i, e in enumerate(_excluded(interval)) if e]
    if not excluded:
        return
    label = str(interval["label"])
    name = escape_text(interval_name(label))
    fig.add_trace(
        go.Scatter(
            x=_pick(interval["t_days"], excluded),
            y=_pick(interval[key], excluded),
            mode="markers",
            name=f"{name}: excluded",
            legendgroup=label,
            showlegend=False,
            marker={
                "color": c,
                "size": 10,
                "symbol": "x-thin-open",
                "line": {"width": 2, "color": c},
            },
            customdata=[[escape_text(label), i, "excluded from the fit"] for i in excluded],
            hovertemplate=f"{name}, excluded point %{{customdata[1]}}<br>t − t₀ = %{{x:.3f}} d"
            f"<br>{what} = %{{y:.4f}} deg/s<br>left out of the fit; click to include it again"
            "<extra></extra>",
            meta={"interval": label, "role": "excluded"},
        )
    )


def _kept_thinned(interval: dict[str, Any], key: str, budget: int) -> list[int]:
    """Indices of the fitted (not excluded) points to draw: all of them, or a dense
    interval's min and max per time bin (the excluded ones are drawn apart, every one)."""
    kept = [i for i, e in enumerate(_excluded(interval)) if not e]
    values = interval[key]
    sub = thinned_indices([values[i] for i in kept], budget)
    return [kept[int(j)] for j in sub]


def _thinned_title(text: str, thinned: list[tuple[str, int, int]]) -> dict[str, Any]:
    """The title, with a subtitle saying which series are thinned for drawing and how much."""
    if not thinned:
        return {"text": text}
    if len(thinned) == 1:
        name, drawn, total = thinned[0]
        which = f"{name}: {thinning_note(drawn, total)}"
    else:
        most = max(total for _, _, total in thinned)
        which = (
            f"{len(thinned)} dense intervals thinned to at most {max(d for _, d, _ in thinned):,} "
            f"points each (of up to {most:,}; min and max per time bin, hover for each)"
        )
    return titled(text, f"{which}; every point is in the fit's CSV export")


def _thinned_layout(title: dict[str, Any], thinned: list[tuple[str, int, int]]) -> dict[str, Any]:
    layout: dict[str, Any] = {"title": title}
    if thinned:
        layout["margin"] = {"t": SUBTITLE_MARGIN_TOP}
    return layout


def decay_figure(result: dict[str, Any]) -> dict[str, Any]:
    """Measured ω₁ and the fitted Ω(t) = Ω₀·exp(−(t−t₀)/τ) (4.2) of every interval.

    The legend has one entry per interval (its measurements and its fit toggle together). A
    dense interval draws at most :func:`~spinlab.figures.point_thinning.trace_budget` of its
    measurements (min and max per time bin), and says so in its hover label and the subtitle.
    """
    fig = go.Figure()
    budget = trace_budget(len(result["intervals"]))
    thinned: list[tuple[str, int, int]] = []
    for index, interval in enumerate(result["intervals"]):
        label = str(interval["label"])
        name = escape_text(interval_name(label))
        c = colour(index)
        tau = interval.get("tau_days")
        tau_text = f"τ = {tau:.2f} d" if tau is not None else "τ not estimated"
        total = len(interval["t_days"])
        keep = _kept_thinned(interval, "omega1_deg_s", budget)
        dense = total > DENSE_POINTS
        note = ""
        if len(keep) < total:
            thinned.append((name, len(keep), total))
            note = f"<br>{thinning_note(len(keep), total)}"
        fig.add_trace(
            go.Scatter(
                x=_pick(interval["t_days"], keep),
                y=_pick(interval["omega1_deg_s"], keep),
                mode="lines" if dense else "markers",
                name=f"{name}: {tau_text}",
                legendgroup=label,
                marker={"color": c, "size": 8, "symbol": _pick(_symbols(interval), keep)},
                line={"color": c, "width": 1},
                opacity=0.6 if dense else 1.0,
                customdata=_point_data(interval, keep),
                hovertemplate=f"{name}, measured<br>t − t₀ = %{{x:.3f}} d"
                f"<br>ω₁ = %{{y:.4f}} deg/s{note}<br>%{{customdata[2]}}<extra></extra>",
                meta={
                    "interval": label,
                    "role": "measured",
                    "points_drawn": len(keep),
                    "points_total": total,
                },
            )
        )
        _add_excluded(fig, interval, "omega1_deg_s", "ω₁", c)
        curve = _curve(interval)
        if curve is not None:
            fig.add_trace(
                go.Scatter(
                    x=curve[0],
                    y=curve[1],
                    mode="lines",
                    name=f"{name}: fit, {tau_text}",
                    legendgroup=label,
                    showlegend=False,
                    line={"color": c, "width": 2.5 if dense else 2},
                    hovertemplate=f"{name}, fit (4.2), {tau_text}<br>t − t₀ = %{{x:.3f}} d"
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
        xaxis={"title": {"text": "t − t₀ (days)"}, "range": _x_range(result)},
        yaxis_title="ω₁ (deg/s)",
        meta={"kind": "spin-decay", "figure": "decay"},
    )
    title = "Spin rate ω₁ and fitted exponential decay per interval"
    fig.update_layout(_thinned_layout(_thinned_title(title, thinned), thinned))
    return figure_json(fig)


def residuals_figure(result: dict[str, Any]) -> dict[str, Any]:
    """Residuals ω₁ − Ω(tᵢ) of every interval, with the paper's 0.005 deg/s accuracy marked.

    A dense interval draws its largest and smallest residual per time bin, as in
    :func:`decay_figure`, so every outlier stays visible.
    """
    fig = go.Figure()
    budget = trace_budget(len(result["intervals"]))
    thinned: list[tuple[str, int, int]] = []
    for index, interval in enumerate(result["intervals"]):
        label = str(interval["label"])
        name = escape_text(interval_name(label))
        total = len(interval["t_days"])
        dense = total > DENSE_POINTS
        keep = _kept_thinned(interval, "residuals_deg_s", budget)
        note = ""
        if len(keep) < total:
            thinned.append((name, len(keep), total))
            note = f"<br>{thinning_note(len(keep), total)}"
        fig.add_trace(
            go.Scatter(
                x=_pick(interval["t_days"], keep),
                y=_pick(interval["residuals_deg_s"], keep),
                # Residuals are independent points: a line between them would suggest a trend.
                mode="markers",
                name=name,
                legendgroup=label,
                marker={"color": colour(index), "size": 3 if dense else 7},
                customdata=_point_data(interval, keep),
                hovertemplate=f"{name}<br>t − t₀ = %{{x:.3f}} d"
                f"<br>residual = %{{y:.4f}} deg/s{note}<extra></extra>",
                meta={
                    "interval": label,
                    "role": "residual",
                    "points_drawn": len(keep),
                    "points_total": total,
                },
            )
        )
        _add_excluded(fig, interval, "residuals_deg_s", "residual", colour(index))
    fig.add_hrect(y0=-0.005, y1=0.005, fillcolor="rgba(0,0,0,0.06)", line_width=0, layer="below")
    fig.add_hline(y=0.0, line={"color": "#555", "width": 1})
    fig.update_layout(
        **BASE_LAYOUT,
        xaxis={"title": {"text": "t − t₀ (days)"}, "range": _x_range(result)},
        yaxis_title="residual (deg/s)",
        meta={"kind": "spin-decay", "figure": "residuals"},
    )
    title = "Residuals ω₁ − Ω(tᵢ) (band: ±0.005 deg/s measurement accuracy)"
    fig.update_layout(_thinned_layout(_thinned_title(title, thinned), thinned))
    return figure_json(fig)


def _dates(t0: datetime, days: list[float]) -> list[str]:
    return [(t0 + timedelta(days=float(d))).isoformat() for d in days]


def calendar_figure(result: dict[str, Any]) -> dict[str, Any] | None:
    """The log on absolute dates: every interval's measurements and its fitted curve (4.2)
    placed at t₀ + t, and a mark at every spin-up (the start of each interval after the
    first, where ω₁ jumps up). ``None`` when an interval has no date (a log in days from an
    unknown origin has no calendar), or when the log or its curves reach past the last date
    a calendar can show (year 9999)."""
    intervals = result["intervals"]
    if not intervals or any(not iv.get("t0") for iv in intervals):
        return None
    try:
        return _calendar_figure(intervals, result["domain"])
    except OverflowError:
        return None


def _calendar_figure(intervals: list[dict[str, Any]], domain: Any) -> dict[str, Any]:
    fig = go.Figure()
    budget = trace_budget(len(intervals))
    starts: list[tuple[str, float, str]] = []
    for index, interval in enumerate(intervals):
        label = str(interval["label"])
        name = escape_text(interval_name(label))
        c = colour(index)
        t0 = datetime.fromisoformat(str(interval["t0"]))
        excluded = _excluded(interval)
        kept = _kept_thinned(interval, "omega1_deg_s", budget)
        dense = len(interval["t_days"]) > DENSE_POINTS
        tau = interval.get("tau_days")
        tau_text = f"τ = {tau:.2f} d" if tau is not None else "τ not estimated"
        fig.add_trace(
            go.Scatter(
                x=_dates(t0, _pick(interval["t_days"], kept)),
                y=_pick(interval["omega1_deg_s"], kept),
                mode="lines" if dense else "markers",
                # The interval's name only: the calendar's legend has a spin-up entry too, and
                # τ is in the hover text and the decay chart's legend.
                name=name,
                legendgroup=label,
                marker={"color": c, "size": 7},
                line={"color": c, "width": 1},
                customdata=_point_data(interval, kept),
                hovertemplate=f"{name}, measured<br>%{{x|%Y-%m-%d %H:%M}}"
                "<br>ω₁ = %{y:.4f} deg/s<extra></extra>",
                meta={"interval": label, "role": "measured"},
            )
        )
        gone = [i for i, e in enumerate(excluded) if e]
        if gone:
            fig.add_trace(
                go.Scatter(
                    x=_dates(t0, _pick(interval["t_days"], gone)),
                    y=_pick(interval["omega1_deg_s"], gone),
                    mode="markers",
                    name=f"{name}: excluded",
                    legendgroup=label,
                    showlegend=False,
                    marker={"color": c, "size": 9, "symbol": "x-thin-open",
                            "line": {"width": 2, "color": c}},
                    customdata=[[escape_text(label), i, "excluded from the fit"] for i in gone],
                    hovertemplate=f"{name}, excluded point %{{customdata[1]}}"
                    "<br>%{x|%Y-%m-%d %H:%M}<br>ω₁ = %{y:.4f} deg/s<extra></extra>",
                    meta={"interval": label, "role": "excluded"},
                )
            )  # fmt: skip
        curve = _curve(interval)
        if curve is not None:
            fig.add_trace(
                go.Scatter(
                    x=_dates(t0, curve[0]),
                    y=curve[1],
                    mode="lines",
                    name=f"{name}: fit, {tau_text}",
                    legendgroup=label,
                    showlegend=False,
                    line={"color": c, "width": 2},
                    hovertemplate=f"{name}, fit (4.2), {tau_text}<br>%{{x|%Y-%m-%d %H:%M}}"
                    "<br>Ω = %{y:.4f} deg/s<extra></extra>",
                    meta={"interval": label, "role": "fit"},
                )
            )
        if index > 0 and interval["omega1_deg_s"]:
            starts.append((t0.isoformat(), float(interval["omega1_deg_s"][0]), label))
    if starts:
        fig.add_trace(
            go.Scatter(
                x=[s[0] for s in starts],
                y=[s[1] for s in starts],
                mode="markers",
                name="spin-up",
                marker={"color": "#333", "size": 11, "symbol": "triangle-up"},
                customdata=[[escape_text(interval_name(s[2]))] for s in starts],
                hovertemplate="spin-up: %{customdata[0]} starts<br>%{x|%Y-%m-%d %H:%M}"
                "<br>ω₁ = %{y:.4f} deg/s<extra></extra>",
                meta={"role": "spin-up"},
            )
        )
        for start, _, _ in starts:
            fig.add_vline(x=start, line={"color": "#888", "width": 1, "dash": "dot"})
    fig.add_hrect(
        y0=domain["omega_min_deg_s"],
        y1=domain["omega_max_deg_s"],
        fillcolor=BAND_FILL,
        line={"color": BAND_LINE, "width": 1, "dash": "dot"},
        layer="below",
    )
    fig.update_layout(
        **BASE_LAYOUT,
        title_text="The log on the calendar: intervals, spin-ups and fitted decay",
        xaxis={"title": {"text": "date"}, "type": "date"},
        yaxis_title="ω₁ (deg/s)",
        meta={"kind": "spin-decay", "figure": "calendar"},
    )
    return figure_json(fig)


def fit_figures(result: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Every figure of a fit, by name (the calendar only for a log with dates)."""
    figures = {"decay": decay_figure(result), "residuals": residuals_figure(result)}
    calendar = calendar_figure(result)
    if calendar is not None:
        figures["calendar"] = calendar
    return figures
