"""Request and response bodies of ``POST /api/v1/fits/compare``: stored fits side by side."""

from __future__ import annotations

from datetime import datetime

from pydantic import BaseModel, ConfigDict, Field

from spinlab.schemas.common import FigureJSON

#: Most fits one comparison puts side by side (a chart with more is unreadable).
MAX_COMPARED_FITS = 12


class FitComparisonRequest(BaseModel):
    """Two or more stored fits (of one dataset with other options, or of different datasets);
    the first is the reference every difference is taken from."""

    model_config = ConfigDict(extra="forbid")

    fit_ids: list[str] = Field(
        min_length=2,
        max_length=MAX_COMPARED_FITS,
        description="Ids of the stored fits; the first is the reference",
    )


class ComparedFitOut(BaseModel):
    fit_id: str
    dataset_id: str
    dataset_name: str
    created_at: datetime
    options_text: str = Field(description="The fit's options in one line (method, λ, ω₀, excluded)")
    n_intervals: int
    tau_mean_days: float | None
    tau_std_days: float | None
    tau_weighted_days: float | None
    tau_weighted_stderr_days: float | None


class IntervalTauOut(BaseModel):
    """One fit's τ of the interval; null fields where that fit has no such interval."""

    fit_id: str
    present: bool
    tau_days: float | None = None
    tau_stderr_days: float | None = None
    tau_ci95_days: list[float | None] | None = Field(None, description="Profile [lo, hi]")
    n_fitted: int | None = None


class TauDifferenceOut(BaseModel):
    """τ of a fit minus τ of the reference, with the uncertainty of the difference."""

    fit_id: str
    delta_tau_days: float | None
    delta_tau_stderr_days: float | None = Field(
        description="√(s₁² + s₂²), the two fits' standard errors taken as independent"
    )
    delta_tau_ci95_days: list[float] | None = Field(description="Δτ ± 1.960·stderr")
    z: float | None
    p_value: float | None = Field(description="Two-sided, normal: 2(1 − Φ(|z|))")


class IntervalComparisonOut(BaseModel):
    label: str
    fits: list[IntervalTauOut] = Field(description="In the order of fit_ids")
    differences: list[TauDifferenceOut] = Field(
        description="Every fit after the reference, minus the reference"
    )


class SummaryDifferenceOut(BaseModel):
    fit_id: str
    delta_tau_weighted_days: float | None
    delta_tau_weighted_stderr_days: float | None
    delta_tau_mean_days: float | None
    delta_tau_mean_stderr_days: float | None = Field(
        description="√(sd₁²/n₁ + sd₂²/n₂): the standard error of a difference of means"
    )


class FitComparisonOut(BaseModel):
    reference_fit_id: str
    fits: list[ComparedFitOut]
    intervals: list[IntervalComparisonOut] = Field(
        description="Intervals matched by label, in the order they first appear"
    )
    summary_differences: list[SummaryDifferenceOut]
    warnings: list[str]
    figures: dict[str, FigureJSON] | None = None
