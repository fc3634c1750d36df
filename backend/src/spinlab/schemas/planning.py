"""Request and response bodies of the re-spin planner (``POST /api/v1/planning/respin``)."""

from __future__ import annotations

from datetime import datetime
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from spinlab.schemas.common import FigureJSON

#: Largest number of Monte Carlo samples of τ a plan may draw (the numerics' own bound).
MAX_RESPIN_SAMPLES = 2_000_000


class RespinPlanRequest(BaseModel):
    """A re-spin plan from a stored fit, or from an explicit τ mean and spread.

    From a fit (``dataset_id`` and ``fit_id``): τ is the mean and sample deviation of the
    fitted τ across the fit's intervals (``tau_from: "intervals"``, the paper's reading of
    their spread), or one interval's τ and standard error (``"interval"``); λ and ω₀ default
    to the fit's, the current rate and date to the fitted curve at the last sample of the last
    interval. Explicit: ``tau_mean_days`` and ``tau_std_days``, with ``omega_now_deg_s`` and
    ``now``.
    """

    model_config = ConfigDict(populate_by_name=True, extra="forbid")

    dataset_id: str | None = Field(None, max_length=64, description="Dataset of the stored fit")
    fit_id: str | None = Field(None, max_length=64, description="The stored fit")
    tau_from: Literal["intervals", "interval"] = Field(
        "intervals",
        description="From a fit: the mean and sample standard deviation (n − 1) of τ across "
        "its intervals, or one interval's τ and standard error",
    )
    interval: str | None = Field(
        None, max_length=200, description='Label of the interval for "interval"; null: the last'
    )
    tau_mean_days: float | None = Field(None, gt=0, le=1e5, description="Explicit mean of τ")
    tau_std_days: float | None = Field(None, ge=0, le=1e5, description="Explicit spread of τ")
    tau_distribution: Literal["lognormal", "normal"] = Field(
        "lognormal",
        description="Distribution of τ with that mean and deviation: log-normal, or normal "
        "truncated to τ > 0",
    )
    omega_now_deg_s: float | None = Field(
        None, gt=0, le=1e6, description="The current rate |Ω|, deg/s"
    )
    now: datetime | None = Field(
        None, description="Date of the current rate (ISO 8601; without an offset, UTC)"
    )
    lam: float | None = Field(
        None, alias="lambda", gt=0, lt=1, description="λ = A/C, for the domain of (4.1)"
    )
    omega0_deg_s: float | None = Field(None, gt=0, le=10, description="Orbital rate ω₀, deg/s")
    domain_deg_s: list[float] | None = Field(
        None,
        min_length=2,
        max_length=2,
        description="[Ω_min, Ω_max] given instead of computed from λ and ω₀, deg/s",
    )
    omega_restored_deg_s: float | None = Field(
        None,
        gt=0,
        le=1e6,
        description="|Ω| a spin-up restores, deg/s, in (Ω_min, Ω_max]; null: Ω_max",
    )
    horizon_days: float = Field(90.0, gt=0, le=3650, description="How far ahead to plan")
    confidence: float = Field(
        0.95,
        gt=0,
        lt=1,
        description="Probability, per free interval, that |Ω| stays ≥ Ω_min until the next spin-up",
    )
    tau_model: Literal["per-interval", "common"] = Field(
        "per-interval",
        description="Each free interval draws its own τ (the paper's spread between intervals), "
        "or one unknown τ holds for the whole horizon",
    )
    n_samples: int = Field(
        20_000, ge=100, le=MAX_RESPIN_SAMPLES, description="Monte Carlo samples of τ"
    )
    n_forecast: int = Field(201, ge=2, le=10_001, description="Forecast times over the horizon")
    seed: int = Field(0, ge=0, le=2**63 - 1, description="Seed of the draws")


class RespinEventOut(BaseModel):
    date: datetime = Field(description="When to spin up")
    after_days: float = Field(description="Days from now")
    rate_before_deg_s: float = Field(description="Median |Ω| just before the spin-up")
    rate_before_low_deg_s: float = Field(
        description="The (1 − confidence) quantile of |Ω| just before: ≈ Ω_min by construction"
    )
    rate_after_deg_s: float = Field(description="|Ω| the spin-up restores")
    delta_omega_mean_deg_s: float = Field(description="Mean Δω = Ω_r − |Ω| it costs")
    p_exit_before: float = Field(
        description="Probability that |Ω| left the domain in the free interval that ends here"
    )


class RespinForecastOut(BaseModel):
    t_days: list[float] = Field(description="Days from now; a spin-up's time appears twice")
    median_deg_s: list[float]
    lower_deg_s: list[float] = Field(description="Lower end of the central band")
    upper_deg_s: list[float]
    confidence: float


class RespinPlanOut(BaseModel):
    tau_source: str = Field(description="Where τ came from")
    tau_mean_days: float
    tau_std_days: float
    tau_distribution: str
    now: datetime
    omega_now_deg_s: float
    omega_min_deg_s: float = Field(description="Lower bound of the domain")
    omega_max_deg_s: float
    omega_restored_deg_s: float
    horizon_days: float
    confidence: float
    tau_model: str
    n_samples: int
    seed: int
    schedule: list[RespinEventOut]
    n_spinups: int
    first_spinup_days: float = Field(description="May lie beyond the horizon")
    cadence_days: float = Field(description="Time between two spin-ups after the first")
    total_delta_omega_deg_s: float = Field(description="Mean total Δω over the horizon")
    total_delta_omega_quantile_deg_s: float = Field(
        description="Its confidence quantile: with that confidence the spin-ups cost no more"
    )
    p_exit_between_spinups: list[float] = Field(
        description="Per free interval (before the first spin-up, between two, after the last): "
        "probability that |Ω| leaves the domain before the next spin-up"
    )
    p_exit_max: float
    p_exit_horizon: float = Field(description="Probability of any exit over the horizon")
    forecast: RespinForecastOut
    sample_steps: int = Field(description="Samples × (free intervals + forecast times)")
    warnings: list[str]
    message: str
    figures: dict[str, FigureJSON] | None = None
