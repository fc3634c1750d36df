"""Figures of a comparison of stored fits: τ with its 95 % interval per interval, one colour
per fit, and the differences from the reference fit with their 95 % intervals."""

from __future__ import annotations

from typing import Any

import plotly.graph_objects as go

from spinlab.figures.palette import BASE_LAYOUT, colour
from spinlab.figures.plotly_json import escape_text, figure_json, interval_name

#: Two-sided 95 % quantile of the normal distribution, Φ⁻¹(0.975).
Z95 = 1.959963984540054
#: Horizontal spread of one interval's markers, in category widths, so error bars do not overlap.
SPREAD = 0.5


#: Characters of a dataset's name a legend entry keeps (the table has the whole name).
NAME_CHARS = 28


def fit_name(index: int, fit: dict[str, Any], one_dataset: bool) -> str:
    """ "#2 2026-12-18 09:56" for fits of one dataset, "#2 Salyut-7 2026-12-18 09:56" for
    fits of several: the fit's place, its dataset when that tells fits apart, and its time."""
    when = str(fit["created_at"])[:16].replace("T", " ")
    if one_dataset:
        return f"#{index + 1} {when}"
    name = str(fit["dataset_name"])
    short = name if len(name) <= NAME_CHARS else name[: NAME_CHARS - 1] + "…"
    return f"#{index + 1} {escape_text(short)} {when}"


def _one_dataset(comparison: dict[str, Any]) -> bool:
    return len({f["dataset_id"] for f in comparison["fits"]}) == 1


def _offsets(n: int) -> list[float]:
    if n == 1:
        return [0.0]
    return [SPREAD * (k / (n - 1) - 0.5) for k in range(n)]


def _axis(labels: list[str]) -> dict[str, Any]:
    return {
        "title": {"text": "interval"},
        "tickmode": "array",
        "tickvals": list(range(len(labels))),
        "ticktext": [escape_text(interval_name(label)) for label in labels],
        "range": [-0.6, len(labels) - 0.4],
        "zeroline": False,
    }


def tau_figure(comparison: dict[str, Any]) -> dict[str, Any]:
    """τ of every interval in every fit, with its profile 95 % interval as an error bar."""
    fits = comparison["fits"]
    labels = [iv["label"] for iv in comparison["intervals"]]
    offsets = _offsets(len(fits))
    fig = go.Figure()
    for k, fit in enumerate(fits):
        xs, ys, plus, minus, custom = [], [], [], [], []
        for i, iv in enumerate(comparison["intervals"]):
            entry = iv["fits"][k]
            if entry["tau_days"] is None:
                continue
            lo, hi = entry["tau_ci95_days"] or [None, None]
            tau = entry["tau_days"]
            xs.append(i + offsets[k])
            ys.append(tau)
            plus.append(None if hi is None else hi - tau)
            minus.append(None if lo is None else tau - lo)
            shown = escape_text(interval_name(iv["label"]))
            custom.append([shown, "open" if lo is None else f"{lo:.2f}",
                           "open" if hi is None else f"{hi:.2f}"])  # fmt: skip
        name = fit_name(k, fit, _one_dataset(comparison))
        fig.add_trace(
            go.Scatter(
                x=xs,
                y=ys,
                mode="markers",
                name=name,
                legendgroup=fit["fit_id"],
                marker={"color": colour(k), "size": 9, "symbol": "diamond" if k == 0 else "circle"},
                error_y={"type": "data", "symmetric": False, "array": plus,
                         "arrayminus": minus, "color": colour(k), "thickness": 1.5, "width": 4},
                customdata=custom,
                hovertemplate=f"{name}<br>%{{customdata[0]}}: τ = %{{y:.2f}} d"
                "<br>95% CI %{customdata[1]} – %{customdata[2]} d<extra></extra>",
                meta={"fit_id": fit["fit_id"], "role": "tau"},
            )
        )  # fmt: skip
    fig.update_layout(
        **BASE_LAYOUT,
        title_text="τ per interval with its 95% profile interval, per fit (#1 is the reference)",
        xaxis=_axis(labels),
        yaxis_title="τ (days)",
        meta={"kind": "fit-comparison", "figure": "tau"},
    )
    return figure_json(fig)


def differences_figure(comparison: dict[str, Any]) -> dict[str, Any]:
    """τ of every other fit minus the reference's, per interval, ± 1.960 standard errors."""
    fits = comparison["fits"]
    labels = [iv["label"] for iv in comparison["intervals"]]
    others = fits[1:]
    offsets = _offsets(len(others))
    fig = go.Figure()
    for k, fit in enumerate(others):
        xs, ys, errors, custom = [], [], [], []
        for i, iv in enumerate(comparison["intervals"]):
            d = iv["differences"][k]
            if d["delta_tau_days"] is None:
                continue
            xs.append(i + offsets[k])
            ys.append(d["delta_tau_days"])
            se = d["delta_tau_stderr_days"]
            errors.append(None if se is None else Z95 * se)
            p = d["p_value"]
            shown = escape_text(interval_name(iv["label"]))
            custom.append([shown, "—" if se is None else f"{se:.2f}",
                           "—" if p is None else f"{p:.3g}"])  # fmt: skip
        name = fit_name(k + 1, fit, _one_dataset(comparison))
        fig.add_trace(
            go.Scatter(
                x=xs,
                y=ys,
                mode="markers",
                name=f"{name} − #1",
                legendgroup=fit["fit_id"],
                marker={"color": colour(k + 1), "size": 9},
                error_y={"type": "data", "array": errors, "color": colour(k + 1),
                         "thickness": 1.5, "width": 4},
                customdata=custom,
                hovertemplate=f"{name} − #1<br>%{{customdata[0]}}: Δτ = %{{y:.2f}} d"
                " ± %{customdata[1]} (1σ)<br>p = %{customdata[2]}<extra></extra>",
                meta={"fit_id": fit["fit_id"], "role": "difference"},
            )
        )  # fmt: skip
    fig.add_hline(y=0.0, line={"color": "#555", "width": 1})
    fig.update_layout(
        **BASE_LAYOUT,
        title_text="Δτ from the reference fit #1, ± 1.96 standard errors",
        xaxis=_axis(labels),
        yaxis_title="Δτ (days)",
        meta={"kind": "fit-comparison", "figure": "differences"},
    )
    return figure_json(fig)


def comparison_figures(comparison: dict[str, Any]) -> dict[str, dict[str, Any]]:
    return {"tau": tau_figure(comparison), "differences": differences_figure(comparison)}
