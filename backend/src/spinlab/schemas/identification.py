"""Request and response bodies of damper identification (``POST /api/v1/orientation/identify``).

Damper constants in SI with their unit in the name, as in the other orientation routes:
(R₂₂ + R₃₃)/A in s, κ₁ in 1/s, κ₂ in 1/s², J/A dimensionless.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from spinlab.schemas.orientation import Law

FreeParameter = Literal["r22_plus_r33_over_a", "j_over_a", "kappa1_per_s", "kappa2_per_s2"]


class IdentifyDamperIn(BaseModel):
    """The damper model with the parameters the analyst knows; the free one is left out."""

    model_config = ConfigDict(extra="forbid")

    type: Literal["fluid", "flywheel"]
    j_over_a: float | None = Field(None, ge=0, lt=1, description="ε = J/A (flywheel)")
    kappa1_per_s: float | None = Field(None, ge=0, le=1e4, description="κ₁, 1/s (flywheel)")
    kappa2_per_s2: float | None = Field(None, ge=0, le=1e8, description="κ₂, 1/s² (flywheel)")
    axis: list[float] | None = Field(
        None, min_length=3, max_length=3, description="Unit axis n of the flywheel (body frame)"
    )


class IdentifyRequest(BaseModel):
    """A fitted τ with its interval, and the damper parameter that should reproduce it.

    From a stored fit (``dataset_id``, ``fit_id``, ``interval``): τ, its interval, the measured
    rates, λ and ω₀ are the fit's, and the value is refined against fits of (4.2) to the
    averaged law at the fit's own times. Given (``tau_days``, ``tau_ci95_days``,
    ``omega_range_deg_s``): the closed-form inversion of the law's decay time.
    """

    model_config = ConfigDict(populate_by_name=True, extra="forbid")

    damper: IdentifyDamperIn
    free_parameter: FreeParameter = Field(
        description="The one parameter left free: r22_plus_r33_over_a (fluid), or j_over_a, "
        "kappa1_per_s, kappa2_per_s2 (flywheel)"
    )
    dataset_id: str | None = Field(None, max_length=64)
    fit_id: str | None = Field(None, max_length=64)
    interval: str | None = Field(
        None, max_length=200, description="Label of the fitted interval; null: the first"
    )
    tau_days: float | None = Field(None, gt=0, le=1e5, description="The fitted τ, days")
    tau_ci95_days: list[float | None] | None = Field(
        None,
        min_length=2,
        max_length=2,
        description="[lo, hi] interval of τ, days; null for an open end",
    )
    omega_range_deg_s: list[float] | None = Field(
        None, min_length=2, max_length=2, description="The measured rates [lo, hi], deg/s"
    )
    lam: float | None = Field(None, alias="lambda", gt=0, lt=1, description="λ = A/C")
    omega0_deg_s: float | None = Field(None, gt=0, le=10, description="Orbital rate ω₀, deg/s")
    law: Law = Field("exact-average", description="The averaged law: cos²β₀ kept, or (3.1)/(3.3)")


class IdentifiedValueOut(BaseModel):
    value: float = Field(description="The free parameter, in its unit")
    interval: list[float | None] = Field(
        description="[lo, hi]: the part of {p : τ_lo ≤ τ(p) ≤ τ_hi} that holds the value; null "
        "where it reaches the edge of the admissible range"
    )
    branch: str = Field(
        description='"monotone" (R, J/A), or for κ₁, κ₂ on which side of the fastest-damping '
        'value: "below-optimum", "above-optimum"'
    )
    damper: dict[str, object] = Field(
        description="The damper with this value, in the shape of the orientation routes' "
        "damper (to simulate with it)"
    )


class IdentifyOut(BaseModel):
    free_parameter: str
    solutions: list[IdentifiedValueOut] = Field(
        description="Every value that reproduces τ (κ₁ and κ₂ can have two); empty if none"
    )
    confidence_set: list[list[float | None]] = Field(
        description="{p : τ_lo ≤ τ(p) ≤ τ_hi} as disjoint intervals"
    )
    tau_days: float
    tau_ci95_days: list[float | None]
    tau_reachable_days: list[float | None] = Field(
        description="The shortest and longest τ the free parameter can give (null: unbounded)"
    )
    optimum: float | None = Field(description="κ₁* or κ₂*, the fastest-damping value")
    omega_range_deg_s: list[float]
    lam: float = Field(alias="lambda")
    omega0_deg_s: float
    law: str
    refined: bool = Field(description="Refined against fits of (4.2) to the averaged law")
    success: bool
    message: str

    model_config = ConfigDict(populate_by_name=True)
