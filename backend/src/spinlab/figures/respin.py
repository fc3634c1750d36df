"""The figure of a re-spin plan: the forecast of |Ω| with its band, the domain and the
spin-ups, as plotly JSON (the report embeds it; the dashboard draws exactly it)."""

from __future__ import annotations

from typing import Any

import plotly.graph_objects as go

from spinlab.figures.palette import BAND_FILL, BAND_LINE, BASE_LAYOUT, colour
from spinlab.figures.plotly_json import figure_json


def forecast_figure(plan: dict[str, Any]) -> dict[str, Any]:
    """|Ω(t)| under the plan: median, central band, Ω_min/Ω_max, and the planned spin-ups.

    Between spin-ups |Ω| follows (4.2) with τ drawn from the plan's distribution; the band is
    the central ``confidence`` range of the draws at each forecast time.
    """
    forecast = plan["forecast"]
    t = forecast["t_days"]
    band = f"{forecast['confidence']:.0%} band"
    fig = go.Figure()
    fig.add_trace(
        go.Scatter(x=t, y=forecast["upper_deg_s"], mode="lines", line={"width": 0},
                   hoverinfo="skip", showlegend=False, meta={"role": "band-upper"})
    )  # fmt: skip
    fig.add_trace(
        go.Scatter(x=t, y=forecast["lower_deg_s"], mode="lines", line={"width": 0},
                   fill="tonexty", fillcolor=BAND_FILL, name=band, meta={"role": "band-lower"},
                   hovertemplate=f"{band}, lower end<br>%{{x:.2f}} days from now"
                   "<br>|Ω| = %{y:.4f} deg/s<extra></extra>")
    )  # fmt: skip
    fig.add_trace(
        go.Scatter(x=t, y=forecast["median_deg_s"], mode="lines",
                   line={"color": colour(0), "width": 2}, name="median |Ω|",
                   meta={"role": "median"},
                   hovertemplate="median |Ω|<br>%{x:.2f} days from now"
                   "<br>|Ω| = %{y:.4f} deg/s<extra></extra>")
    )  # fmt: skip
    spinups = plan["schedule"]
    fig.add_trace(
        go.Scatter(
            x=[e["after_days"] for e in spinups],
            y=[e["rate_before_deg_s"] for e in spinups],
            mode="markers",
            marker={"color": colour(1), "size": 10, "symbol": "triangle-up"},
            name="spin-up",
            customdata=[
                [str(e["date"])[:10], e["rate_after_deg_s"], e["p_exit_before"]] for e in spinups
            ],
            hovertemplate="spin-up on %{customdata[0]} (day %{x:.2f})"
            "<br>median |Ω| before %{y:.4f} deg/s, after %{customdata[1]:.4f} deg/s"
            "<br>P(left the domain before) = %{customdata[2]:.3f}<extra></extra>",
            meta={"role": "spin-up"},
        )
    )
    for value, label in ((plan["omega_min_deg_s"], "Ω_min"), (plan["omega_max_deg_s"], "Ω_max")):
        fig.add_hline(y=value, line={"color": BAND_LINE, "dash": "dash"},
                      annotation_text=label, annotation_position="top left")  # fmt: skip
    fig.update_layout(
        **BASE_LAYOUT,
        title_text=f"Forecast of |Ω| with {plan['n_spinups']} planned spin-up(s)",
        xaxis_title=f"days from {str(plan['now'])[:10]}",
        yaxis_title="|Ω| (deg/s)",
        meta={"kind": "respin", "figure": "forecast"},
    )
    return figure_json(fig)
