"""Bodies of the watch routes: a dataset refitted and forecast after every append."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, Field

from spinlab.schemas.fits import FitOptions


class WatchRequest(FitOptions):
    """The fit options of the refits, the re-spin threshold (``threshold_deg_s``; null: the
    applicability domain's lower bound), the confidence and the horizon of the forecast."""

    confidence: float = Field(
        0.95,
        gt=0,
        lt=1,
        description="Probability that |Ω| is still above the threshold at the due time; also "
        "the content of the prediction interval of the crossing",
    )
    horizon_days: float = Field(
        30.0, gt=0, le=3650, description="How far ahead the re-spin plan looks, days"
    )


class ForecastOut(BaseModel):
    revision: int = Field(description="The dataset revision refitted")
    interval_label: str = Field(description="The current (last) interval, the one refitted")
    computed_at: datetime
    last_measurement_at: datetime = Field(
        description="Date of the last sample; for a log without dates, when it was appended"
    )
    n_points: int
    tau_days: float | None
    tau_ci95_days: list[float | None]
    omega0_deg_s: float | None
    omega1_deg_s: float | None = Field(description="The fitted rate at the last measurement, deg/s")
    omega1_measured_deg_s: float
    sigma_deg_s: float | None
    threshold_deg_s: float
    confidence: float
    respin_due_at: datetime | None = Field(
        description="When |Ω| reaches the threshold at the stated confidence (the re-spin is "
        "due): before it |Ω| stays above the threshold with that probability"
    )
    respin_median_at: datetime | None
    respin_interval: list[datetime | None] = Field(
        description="Central prediction interval (of the stated confidence) of the crossing"
    )
    n_spinups_in_horizon: int | None
    warnings: list[str]


class WatchOut(BaseModel):
    dataset_id: str
    name: str
    options: WatchRequest
    created_at: datetime
    latest: ForecastOut | None
    history: list[ForecastOut] = Field(
        description="Every refit, oldest first: τ of successive intervals over time"
    )


WatchStatus = Literal["ok", "due-soon", "overdue", "no-forecast"]


class TauTrendPoint(BaseModel):
    """τ of one free-motion interval, as its latest refit gave it."""

    interval_label: str
    last_measurement_at: datetime = Field(description="The interval's last sample then")
    tau_days: float | None
    tau_ci95_days: list[float | None]
    n_points: int
    current: bool = Field(description="Whether this is the current (last) interval")


class WatchSummary(BaseModel):
    """A watched dataset as the Watch view shows it, at the time of the answer."""

    dataset_id: str
    name: str
    status: WatchStatus = Field(
        description="overdue: the re-spin is due already; due-soon: within 48 h (the shipped "
        "alert's horizon); ok: later; no-forecast: no refit gave a due time"
    )
    respin_due_in_days: float | None = Field(
        description="Days from now to the due time at the watch's confidence (negative: overdue)"
    )
    respin_interval_in_days: list[float | None] = Field(
        description="Days from now to the ends of the prediction interval of the crossing"
    )
    latest: ForecastOut | None
    n_refits: int
    tau_trend: list[TauTrendPoint] = Field(
        description="τ of each interval the watch refitted, oldest first (its latest refit)"
    )
    tau_trend_figure: dict[str, Any] | None = Field(
        None, description="Plotly figure JSON of tau_trend (a small chart), with ?figures=true"
    )


class WatchList(BaseModel):
    items: list[WatchSummary] = Field(description="Every watched dataset, by name")
    computed_at: datetime = Field(description="The time the days to the re-spin count from")
    alert_horizon_days: float = Field(description="The horizon of the due-soon status, days")
