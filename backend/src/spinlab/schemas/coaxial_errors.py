"""Request and response bodies of the scan of the coaxial paper's approximation errors.

Where can the closed forms (3.6), (3.8), (3.10), (4.4) and (4.5) be trusted? One family of
design points through a base case, with one small parameter varied — the amplitude |G| of
(3.2) or μ = Δ_A/A of (4.2) — and every closed form's error against the full equations
(2.14)–(2.15) at each member, with the scaling law fitted to it and the exponent the theory
predicts (:mod:`spinlab.physics.coaxial_error_scaling`).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from spinlab.physics.coaxial_error_scaling import MAX_VALUES, MIN_VALUES
from spinlab.schemas.coaxial import CoaxialInputs
from spinlab.schemas.common import FigureJSON

ScanParameter = Literal["g", "mu"]

#: Default values of each family: G from 0.01 to 0.32 (the paper's example has |G| = 0.306),
#: μ from 0.025 to 0.2 (the paper's map reaches μ ≈ 0.46).
DEFAULT_VALUES: dict[str, list[float]] = {
    "g": [0.01, 0.02, 0.04, 0.08, 0.16, 0.32],
    "mu": [0.025, 0.05, 0.1, 0.2],
}


class ApproximationErrorsRequest(BaseModel):
    """A family of design points through ``base`` along one small parameter of the theory.

    ``parameter = "g"`` sets G(0) = sign(G_base)·value and scales γ₀, ψ₀ with it (angles
    O(ε), as (3.7)–(3.8) assume); run it on a base without a burn (Δ_A = Δ_C = 0) or on the
    line (4.10) to see the G-errors alone. ``parameter = "mu"`` sets Δ_A = value·A and scales
    Δ_C with Δ_A (the design direction is kept); run it at a small G (``base.g0`` = −0.005,
    say) to see the μ-errors alone. One full integration per value.
    """

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    base: CoaxialInputs = Field(
        default_factory=CoaxialInputs, description="The case the family runs through"
    )
    parameter: ScanParameter = Field(
        "g", description="g: the amplitude |G| of (3.2); mu: μ = Δ_A/A of (4.2)"
    )
    values: list[Annotated[float, Field(gt=0, lt=1)]] | None = Field(
        None,
        min_length=MIN_VALUES,
        max_length=MAX_VALUES,
        description=f"{MIN_VALUES} to {MAX_VALUES} distinct values of the parameter in (0, 1) "
        "(dimensionless); default: G 0.01–0.32 or μ 0.025–0.2, doubling",
    )
    n_samples: int = Field(
        1001,
        ge=101,
        le=20_001,
        description="Samples of each full run over [0, T], on which the largest errors are taken",
    )

    @field_validator("values")
    @classmethod
    def _distinct(cls, values: list[float] | None) -> list[float] | None:
        if values is not None and len(set(values)) != len(values):
            raise ValueError("the values must be distinct")
        return values


class ScalingLawOut(BaseModel):
    """error ≈ floor + prefactor · x^exponent, fitted over [x_min, x_max]."""

    exponent: float = Field(description="p")
    prefactor: float = Field(description="C")
    floor: float = Field(description="Constant part (0 for a pure power law)")
    rms_log_residual: float = Field(
        description="RMS of ln(law) − ln(error) over the points: how well the law fits them"
    )
    x_min: float
    x_max: float


class ClosedFormErrorsOut(BaseModel):
    """The relative errors of one closed form along the family, and its scaling laws."""

    name: str = Field(description="Key of the closed form, e.g. fresnel_angles_3_10")
    label: str = Field(description="What it is, with its equation number")
    error_of: str = Field(description="What the error measures and relative to what")
    relative_errors: list[float | None] = Field(description="One per value (null: not finite)")
    power_law: ScalingLawOut | None = Field(description="Pure power law C·x^p")
    floored_law: ScalingLawOut | None = Field(description="floor + C·x^p, the floor free")
    theory_exponent: float | None = Field(
        description="The exponent the theory predicts along this family, if it predicts one"
    )
    theory_with_floor: bool = Field(
        description="Whether the predicted law holds only above a floor"
    )
    theory_reason: str | None = Field(description="Why the theory predicts that exponent")
    at_solver_accuracy: bool = Field(
        description="Every error is below 1e-7: the closed form is exact along this family, "
        "and what is left is the integrator's error (no law to read from it)"
    )
    fitted_law: Literal["power", "floored"] | None = Field(
        description="The law to compare with the theory (floored where the theory has a floor)"
    )


class ApproximationErrorScanOut(BaseModel):
    """Errors of every closed form against the full equations along the family."""

    inputs: dict[str, Any] = Field(description="The request as validated (defaults filled in)")
    parameter: ScanParameter
    parameter_label: str = Field(description="The parameter with its symbol")
    values: list[float] = Field(description="The parameter's values, ascending")
    closed_forms: list[ClosedFormErrorsOut]
    mean_theta2_bound: list[float | None] = Field(
        description="Bound on the relative error of (4.5) from averaging over a finite burn, "
        "per value (the floor under its G² law)"
    )
    success: bool = Field(description="Whether every full integration reached T")
    message: str
    warnings: list[str] = Field(default_factory=list)
    figures: dict[str, FigureJSON] | None = None
