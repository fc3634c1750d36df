"""Watches: the refit of a watched dataset's current interval and its re-spin forecast."""

from __future__ import annotations

from typing import Any

from spinlab import units
from spinlab.schemas.fits import FitOptions
from spinlab.services.spin_decay import watch_forecast
from spinlab.services.spin_decay.fit_series import SeriesInput


def refit_current_interval(
    series: SeriesInput, options: FitOptions, confidence: float, horizon_days: float
) -> dict[str, Any]:
    return watch_forecast.refit_current_interval(series, options, confidence, horizon_days)


def check_threshold(options: FitOptions) -> float:
    """The re-spin threshold of the options, deg/s (:class:`InputError` if there is none):
    the check a watch's options pass before its refits are queued as jobs."""
    return watch_forecast.respin_threshold(options)[1] / units.DEG


def tau_trend_figures(trends: list[list[dict[str, Any]]]) -> list[dict[str, Any]]:
    """The τ trend chart of each watched dataset (:mod:`spinlab.figures.watch`)."""
    from spinlab.figures.watch import tau_trend_figure

    return [tau_trend_figure(points) for points in trends]
