"""The τ trend of a watched dataset: τ of its successive free-motion intervals, a small chart.

One point per interval the watch refitted (its latest refit), at the date of the interval's
last sample then, with the 95 % interval of the fit (4.2) as error bars; the current interval
is drawn in the second colour. Over weeks and months this shows whether the damping holds.
"""

from __future__ import annotations

from collections.abc import Sequence
from datetime import datetime, timedelta
from typing import Any

import plotly.graph_objects as go

from spinlab.figures.palette import BASE_LAYOUT, colour
from spinlab.figures.plotly_json import escape_text, figure_json, interval_name


def _bars(points: Sequence[dict[str, Any]], upper: bool) -> list[float | None]:
    out: list[float | None] = []
    for p in points:
        tau = p.get("tau_days")
        lo, hi = (p.get("tau_ci95_days") or [None, None])[:2]
        bound = hi if upper else lo
        out.append(None if tau is None or bound is None else abs(bound - tau))
    return out


#: The least time the x axis spans: a single refit's point would get an axis of milliseconds.
MIN_SPAN = timedelta(days=2)


def _date_range(points: Sequence[dict[str, Any]]) -> list[str] | None:
    dates = [datetime.fromisoformat(str(p["last_measurement_at"])) for p in points]
    if not dates:
        return None
    low, high = min(dates), max(dates)
    pad = max((MIN_SPAN - (high - low)) / 2, (high - low) * 0.08, timedelta(hours=6))
    return [(low - pad).isoformat(), (high + pad).isoformat()]


def tau_trend_figure(points: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """The chart of ``points`` (``TauTrendPoint`` as JSON: dates as ISO text, τ in days)."""
    fig = go.Figure()
    for current in (False, True):
        chosen = [p for p in points if bool(p.get("current")) is current]
        if not chosen:
            continue
        fig.add_trace(
            go.Scatter(
                x=[p["last_measurement_at"] for p in chosen],
                y=[p.get("tau_days") for p in chosen],
                error_y={
                    "type": "data",
                    "symmetric": False,
                    "array": _bars(chosen, upper=True),
                    "arrayminus": _bars(chosen, upper=False),
                    "thickness": 1,
                    "width": 2,
                },
                mode="markers" if current else "lines+markers",
                marker={"size": 7 if current else 5, "color": colour(1 if current else 0)},
                line={"color": colour(0), "width": 1},
                name="current interval" if current else "earlier intervals",
                text=[escape_text(interval_name(p["interval_label"])) for p in chosen],
                hovertemplate="%{text}<br>τ = %{y:.2f} days<br>%{x}<extra></extra>",
            )
        )
    layout = {
        **BASE_LAYOUT,
        "height": 120,
        "margin": {"l": 40, "r": 8, "t": 6, "b": 24},
        "showlegend": False,
        "xaxis": {"type": "date", "nticks": 4, "tickfont": {"size": 10}, "tickformat": "%d %b",
                  "hoverformat": "%Y-%m-%d %H:%M", "range": _date_range(points)},
        "yaxis": {"title": {"text": "τ, days", "font": {"size": 10}}, "tickfont": {"size": 10},
                  "nticks": 4},
    }  # fmt: skip
    fig.update_layout(**layout)
    return figure_json(fig)
