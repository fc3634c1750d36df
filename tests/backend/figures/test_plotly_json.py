"""User text in figures is shown as typed, never as plotly markup; one config for every chart.

plotly reads trace names, hover templates, annotations, titles and tick labels as pseudo-HTML:
an interval labelled ``<a href="…">CLICK</a>`` became a clickable link in the dashboard and in
report.html. Every figure that shows a label is built here with hostile labels, and every string
plotly displays is checked for markup that came from the label.
"""

from __future__ import annotations

import functools
import html
import math
from collections.abc import Callable, Iterator
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from spinlab.figures import coaxial, fit_comparison, monte_carlo, orientation, refit, spin_decay
from spinlab.figures.plotly_json import PLOT_CONFIG, escape_text, interval_name

LINK = '<a href="https://evil.example/login">CLICK</a>'
HOSTILE_LABELS = [
    LINK,
    "<b>bold</b><br>next",
    "%{x} and %{customdata[0]}",
    "A & B <i>",
    "<span style='font-size:80px'>big</span>",
]
# Attributes plotly does not display: kept as the raw label so the dashboard can match on them.
NOT_DISPLAYED = {"legendgroup", "meta", "uid"}


def _displayed_strings(value: Any, key: str = "") -> Iterator[str]:
    if key in NOT_DISPLAYED:
        return
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for k, v in value.items():
            yield from _displayed_strings(v, k)
    elif isinstance(value, list):
        for v in value:
            yield from _displayed_strings(v, key)


def _interval(label: str, index: int) -> dict[str, Any]:
    t = [0.0, 1.0, 2.0, 3.0, 4.0]
    tau, omega0 = 8.0 + index, 0.5
    omega = [omega0 * math.exp(-x / tau) for x in t]
    return {
        "label": label,
        "t_days": t,
        "omega1_deg_s": omega,
        "residuals_deg_s": [0.001, -0.002, 0.0, 0.001, -0.001],
        "outside_domain": [False] * 5,
        "tau_days": tau,
        "omega0_deg_s": omega0,
        "respin_after_days": 10.0,
        "tau_ci95_days": [tau - 1, tau + 1],
        "ci_method": "profile",
        "n_points": 5,
    }


def _fit(labels: list[str]) -> dict[str, Any]:
    return {
        "intervals": [_interval(label, i) for i, label in enumerate(labels)],
        "domain": {"omega_min_deg_s": 0.1, "omega_max_deg_s": 0.6},
        "summary": {"tau_weighted_days": 8.5, "tau_weighted_stderr_days": 0.3, "n_intervals": 2},
    }


def _design_map(labels: list[str]) -> dict[str, Any]:
    delta_a = [0.0, 0.5, 1.0]
    delta_c = [0.0, 0.1, 0.2]
    grid = [[0.1 * (i + j) for j in range(3)] for i in range(3)]
    return {
        "metric": "max_theta",
        "k": 5.0,
        "grid": {
            "delta_a": delta_a,
            "delta_c": delta_c,
            "metric_full": grid,
            "metric_averaged": grid,
            "criterion": grid,
            "region": [["D", "N", "N"], ["D", "L", "N"], ["D", "D", "L"]],
        },
        "candidates": [
            {
                "label": label,
                "rank": i + 1,
                "delta_a": 0.5,
                "delta_c": 0.1,
                "criterion": 0.0,
                "region": "L",
                "metric_full": 0.2,
                "metric_averaged": 0.2,
            }
            for i, label in enumerate(labels)
        ],
    }


def _curves(labels: list[str]) -> list[dict[str, Any]]:
    t = [0.1 * i for i in range(60)]
    theta = [0.1 + 0.02 * math.sin(3 * x) + 0.01 * x for x in t]
    return [
        {
            "label": label,
            "rank": i + 1 if i else None,
            "region": "D",
            "delta_a": 0.5,
            "delta_c": 0.1,
            "t_s": t,
            "theta_rad": theta,
            "theta_averaged_rad": theta,
            "theta_approx_rad": theta,
        }
        for i, label in enumerate(labels)
    ]


def _calendar(labels: list[str]) -> dict[str, Any]:
    fit = _fit(labels)
    for k, iv in enumerate(fit["intervals"]):
        iv["t0"] = f"1986-10-{1 + 7 * k:02d}T00:00:00"
        iv["excluded"] = [False, False, False, False, True]
    figure = spin_decay.calendar_figure(fit)
    assert figure is not None
    return figure


def _comparison(labels: list[str]) -> dict[str, Any]:
    """Two fits of two datasets named by the labels, with intervals labelled by them."""
    tau = {"fit_id": "f", "present": True, "tau_days": 8.0, "tau_stderr_days": 0.5,
           "tau_ci95_days": [7.0, 9.0], "n_fitted": 5}  # fmt: skip
    diff = {"fit_id": "g", "delta_tau_days": 0.5, "delta_tau_stderr_days": 0.7,
            "delta_tau_ci95_days": [-0.9, 1.9], "z": 0.7, "p_value": 0.48}  # fmt: skip
    return {
        "fits": [
            {"fit_id": f"fit-{k}", "dataset_id": f"d{k}", "dataset_name": label,
             "created_at": "2026-12-18T09:56:00Z"}
            for k, label in enumerate(labels)
        ],
        "intervals": [
            {"label": label, "fits": [tau] * len(labels), "differences": [diff] * (len(labels) - 1)}
            for label in labels
        ],
    }  # fmt: skip


FigureBuilder = Callable[[list[str]], dict[str, Any]]
LABELLED_FIGURES: dict[str, FigureBuilder] = {
    "spin-decay decay": lambda labels: spin_decay.decay_figure(_fit(labels)),
    "spin-decay residuals": lambda labels: spin_decay.residuals_figure(_fit(labels)),
    "spin-decay calendar": lambda labels: _calendar(labels),
    "fit comparison tau": lambda labels: fit_comparison.tau_figure(_comparison(labels)),
    "fit comparison differences": lambda labels: fit_comparison.differences_figure(
        _comparison(labels)
    ),
    "refit tau": lambda labels: refit.tau_figure(
        [{"label": label, "name": label, "fit": _fit(labels)} for label in labels]
    ),
    "design map": lambda labels: coaxial.design_map_figure(_design_map(labels)),
    "theta curves": lambda labels: coaxial.theta_figure(_curves(labels)),
    "theta envelope": lambda labels: coaxial.theta_envelope_figure(_curves(labels)),
}


@pytest.mark.parametrize("label", HOSTILE_LABELS)
@pytest.mark.parametrize("figure", sorted(LABELLED_FIGURES))
def test_labels_are_escaped_in_every_figure_that_shows_them(figure: str, label: str) -> None:
    built = LABELLED_FIGURES[figure]([label, "plain"])
    shown = list(_displayed_strings({"data": built["data"], "layout": built["layout"]}))
    escaped = escape_text(label)
    assert any(escaped in s for s in shown), f"{figure} does not show the label at all"
    for s in shown:
        # The label's markup never reaches plotly as markup.
        assert "evil.example" not in s or "&lt;a href=" in s
        assert "<a " not in s and "<span" not in s and "<i>" not in s, s
        assert "%{x} and" not in s, s


def test_the_issue_link_is_escaped_in_the_decay_figure_legend_and_hover() -> None:
    data = spin_decay.decay_figure(_fit([LINK]))["data"]
    measured = next(t for t in data if t["meta"]["role"] == "measured")
    assert measured["name"].startswith(
        "interval &lt;a href=&#34;https://evil.example/login&#34;&gt;"
    )
    assert "&lt;/a&gt;" in measured["hovertemplate"]
    assert measured["legendgroup"] == LINK


@given(st.text(max_size=60))
def test_escaped_text_has_no_markup_and_reads_back_as_typed(text: str) -> None:
    escaped = escape_text(text)
    assert not set("<>\"'%") & set(escaped)
    assert html.unescape(escaped) == text


@pytest.mark.parametrize(
    ("label", "name"),
    [
        ("3", "interval 3"),
        ("interval 5", "interval 5"),
        ("Interval A", "Interval A"),
        ("", "interval "),
    ],
)
def test_interval_is_said_once(label: str, name: str) -> None:
    assert interval_name(label) == name


@functools.cache
def _all_figures() -> dict[str, dict[str, Any]]:
    figures = {name: build(["a", "b"]) for name, build in LABELLED_FIGURES.items()}
    applicability = {
        "existence_limit_deg_s": 5.0,
        "omega_min_deg_s": 0.1,
        "omega_max_deg_s": 0.6,
        "resonances": [],
        "is_empty": False,
    }
    figures["beta0"] = orientation.beta0_figure(0.05, 0.06, applicability, omega_mark_deg_s=0.3)
    mc_result = {
        "quantity": "max_theta",
        "histogram": {"edges": [0.0, 1.0, 2.0], "counts": [3, 4]},
        "percentiles": {"5": 0.2, "95": 1.8},
        "mean": 1.0,
        "std": 0.5,
        "values": [0.5, 1.0, 1.5, 0.7],
        "parameters": {"a1": [1.0, 2.0, 3.0, 2.5]},
        "n_valid": 4,
        "n_samples": 4,
        "seed": 1,
    }
    params = {"model": "coaxial", "dispersions": [{"parameter": "a1"}]}
    for name, fig in monte_carlo.monte_carlo_figures(mc_result, params).items():
        figures[f"monte carlo {name}"] = fig
    return figures


@pytest.mark.parametrize("name", sorted(_all_figures()))
def test_every_figure_carries_the_shared_config_without_cloud_buttons(name: str) -> None:
    config = _all_figures()[name]["config"]
    assert config == PLOT_CONFIG
    assert config["displaylogo"] is False
    assert config["showSendToCloud"] is False
    assert config["showEditInChartStudio"] is False
    assert config["showLink"] is False
    assert "sendDataToCloud" in config["modeBarButtonsToRemove"]
