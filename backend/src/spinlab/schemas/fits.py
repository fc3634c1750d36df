"""Request and response bodies of the spin-decay fit routes."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from spinlab.schemas.common import FigureJSON


class ExcludedPoint(BaseModel):
    """One point left out of the fit (an outlier): the interval's label and the point's index."""

    model_config = ConfigDict(extra="forbid")

    interval: str = Field(max_length=200, description="Label of the interval")
    index: int = Field(ge=0, description="0-based index of the point in the interval")


class FitOptions(BaseModel):
    """Options of a spin-decay fit; every field is optional."""

    model_config = ConfigDict(populate_by_name=True, extra="forbid")

    sigma_deg_s: float | None = Field(
        None,
        gt=0,
        le=10,
        description="Per-point measurement sigma for a weighted fit (the paper quotes about "
        "0.005 deg/s); null: unweighted least squares as in the paper",
    )
    lam: float = Field(
        0.056,
        alias="lambda",
        gt=0,
        lt=1,
        description="λ = A/C of the satellite, for the applicability domain",
    )
    omega0_deg_s: float = Field(
        0.067, gt=0, le=10, description="Orbital rate ω₀, for the applicability domain"
    )
    threshold_deg_s: float | None = Field(
        None,
        gt=0,
        le=100,
        description="Rate below which a re-spin is due; null: the domain's lower bound",
    )
    excluded_points: list[ExcludedPoint] = Field(
        default_factory=list,
        max_length=100_000,
        description="Points to leave out of the fit (outliers); each keeps its fitted value "
        "and its residual against the curve fitted without it. A fit with exclusions is a new "
        "fit: it never replaces the one without",
    )


class DomainOut(BaseModel):
    omega_min_deg_s: float
    omega_max_deg_s: float
    limited_by_min: str
    limited_by_max: str


class IntervalFitOut(BaseModel):
    label: str
    t0: datetime | None
    n_points: int
    t_days: list[float]
    omega1_deg_s: list[float]
    omega0_deg_s: float | None
    omega0_stderr_deg_s: float | None
    tau_days: float | None
    tau_stderr_days: float | None
    tau_ci95_days: list[float | None] = Field(
        description="[lo, hi]; null where the profile is open"
    )
    ci_method: str
    sigma_deg_s: float | None = Field(description="√(L/N), the paper's quality measure")
    chi2_reduced: float | None
    chi2_p_value: float | None = Field(
        None,
        description="Weighted fits: P(χ²_{N−2} ≥ χ²), the χ² test of the stated sigma; below "
        "0.01 the sigma is rejected and a warning says the intervals that take it as exact are "
        "too narrow. Null for unweighted fits and N = 2",
    )
    omega0_stderr_scaled_deg_s: float | None = Field(
        None,
        description="Weighted fits: the standard error of Ω₀ with the sigma scaled by √χ²ᵣ "
        "(covariance times χ²ᵣ, as lmfit does by default)",
    )
    tau_stderr_scaled_days: float | None = Field(
        None, description="Weighted fits: the standard error of τ with the sigma scaled by √χ²ᵣ"
    )
    tau_ci95_scaled_days: list[float | None] | None = Field(
        None,
        description="Weighted fits: [lo, hi], the 95% profile interval of τ with the sigma "
        "scaled by √χ²ᵣ, {τ : (χ²(τ) − χ²_min)/χ²ᵣ ≤ F(1, N − 2; 0.95)} (for a constant sigma "
        "the unweighted fit's interval); null where open, and null for unweighted fits",
    )
    fitted_deg_s: list[float]
    residuals_deg_s: list[float]
    outside_domain: list[bool]
    respin_after_days: float | None
    respin_date: datetime | None
    warnings: list[str]
    success: bool
    message: str
    paper_tau_days: float | None = Field(None, description="Published τ (built-in example only)")
    paper_sigma_deg_s: float | None = None
    # The full statistics of the fit (fits stored before them have none of these fields).
    n_fitted: int | None = Field(None, description="Points the fit used: N minus the excluded")
    excluded: list[bool] | None = Field(None, description="Per point: left out of the fit")
    omega0_tau_correlation: float | None = Field(
        None, description="Correlation coefficient of Ω₀ and τ from the fit's covariance"
    )
    covariance_deg_s_days: list[list[float]] | None = Field(
        None,
        description="Covariance of (Ω₀ in deg/s, τ in days): [[(deg/s)², deg/s·day], "
        "[deg/s·day, day²]]",
    )
    aic: float | None = Field(
        None,
        description="N ln(χ²/N) + 2k, k = 2 (lmfit's convention); unweighted χ² = L in "
        "(deg/s)², so compare only fits of the same data",
    )
    bic: float | None = Field(None, description="N ln(χ²/N) + k ln N, k = 2 (lmfit's convention)")
    wald_method: str | None = Field(
        None,
        description="student-t (unweighted: estimate ± t(N − 2; 0.975)·stderr) or normal "
        "(weighted, sigma exact: ± 1.960·stderr)",
    )
    tau_wald_ci95_days: list[float] | None = Field(
        None, description="[lo, hi] Wald interval of τ, beside the profile one (tau_ci95_days)"
    )
    omega0_wald_ci95_deg_s: list[float] | None = Field(
        None, description="[lo, hi] Wald interval of Ω₀"
    )
    runs_test_p_value: float | None = Field(
        None,
        description="Exact two-sided p-value of the runs test of the residuals' signs in "
        "time order (Wald–Wolfowitz); null when the residuals do not take both signs",
    )
    runs_test_n_runs: int | None = Field(None, description="Runs of equal sign, R")
    durbin_watson: float | None = Field(
        None, description="Σ(eᵢ − eᵢ₋₁)²/Σeᵢ² of the residuals (divided by sigma if weighted)"
    )
    leverage: list[float] | None = Field(
        None,
        description="Per point: hᵢ of the hat matrix of the linearised model (the fitted "
        "points' sum is 2); for an excluded point the variance of the curve there over s²",
    )
    standardized_residuals: list[float] | None = Field(
        None,
        description="Per point: rᵢ/(s√(1 − hᵢ)) (fitted) or rᵢ/(s√(1 + hᵢ)) (excluded)",
    )


class FitSummaryOut(BaseModel):
    n_intervals: int
    tau_mean_days: float | None
    tau_std_days: float | None
    tau_weighted_days: float | None
    tau_weighted_stderr_days: float | None
    chi2: float | None
    dof: int | None
    p_value: float | None
    warnings: list[str]
    paper_tau_mean_days: float | None = None
    paper_tau_std_days: float | None = None


class FitResultOut(BaseModel):
    options: dict[str, Any]
    domain: DomainOut
    intervals: list[IntervalFitOut]
    summary: FitSummaryOut
    figures: dict[str, FigureJSON] | None = None


class FitOut(FitResultOut):
    id: str
    dataset_id: str
    created_at: datetime
    spinlab_version: str
    revision: int = Field(1, description="The dataset revision whose points were fitted")


class FitList(BaseModel):
    items: list[FitOut]


class FigureSet(BaseModel):
    figures: dict[str, FigureJSON]


class IntervalIn(BaseModel):
    label: str = Field(max_length=200)
    t0: str | None = Field(None, description="ISO 8601 date of the first sample, or null")
    t_days: list[float]
    omega1_deg_s: list[float]


class StatelessFitRequest(FitOptions):
    """The JSON upload shape plus the fit options."""

    name: str = Field("request", max_length=200)
    intervals: list[IntervalIn]
