"""Request and response bodies of the coaxial-bodies routes (design-space workspace).

Everything is in SI units, with the unit in the field name: inertias in kg·m² (``a1``,
``delta_a``), rates in rad/s, angles in rad, times in s. Defaults are the worked example of §4
of the coaxial paper.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from spinlab.physics.coaxial_analytic import LINE_RTOL, Region
from spinlab.physics.coaxial_params import (
    GAMMA_LIMIT_RAD,
    MAX_ANGLE_RAD,
    MAX_BURN_TIME_S,
    MAX_G0,
    MAX_INERTIA_KG_M2,
    MAX_RATE_RAD_S,
    MAX_TORQUE_N_M,
    MIN_BURN_TIME_S,
    MIN_INERTIA_KG_M2,
)
from spinlab.physics.coaxial_presets import (
    PAPER_DELTA_A_RANGE,
    PAPER_DELTA_C_RANGE,
    PAPER_EXAMPLE_INPUTS,
    PAPER_L0_READING,
)
from spinlab.schemas.common import FigureJSON

Metric = Literal["mean_theta2", "final_theta", "max_theta"]
REGION_DOC = (
    "D above the line Δ_A = k·Δ_C (4.10), where condition (4.8) holds and the nutation "
    "decreases; N below it; L on the line, within a relative tolerance: |Δ_A/A − Δ_C/C₁| ≤ "
    f"{LINE_RTOL:g}·max(|Δ_A/A|, |Δ_C/C₁|) (rounding noise cannot decide between D and N there)"
)

METRIC_UNITS: dict[str, str] = {"mean_theta2": "rad²", "final_theta": "rad", "max_theta": "rad"}

_PAPER: dict[str, Any] = dict(PAPER_EXAMPLE_INPUTS)
_INERTIA_RANGE = f"{MIN_INERTIA_KG_M2:g} to {MAX_INERTIA_KG_M2:g} kg·m²"
_RATE_RANGE = f"|rate| ≤ {MAX_RATE_RAD_S:g} rad/s"
_ANGLE_RANGE = "|angle| ≤ 2π"


class CentreOfMassIn(BaseModel):
    """Mass and centre-of-mass offset during the burn: the term m(t)ρ_C²(t) of (2.12).

    The origin is the initial centre of mass (ρ_C(0) = 0); mass and offset along the common
    axis change linearly over the burn, as the inertias do (3.1): m(t) = m₀ + (m_f − m₀)t/T,
    ρ_C(t) = ρ_Cf·t/T. The full equations then integrate (2.12) with the reduced equatorial
    inertia A₃(t) − m(t)ρ_C²(t); ρ_Cf = 0 gives (2.15) exactly. The closed forms (3.10),
    (4.4), (4.5) do not have the term.
    """

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    mass_initial_kg: float = Field(
        gt=0, le=1e7, description="m₀, mass of the system at ignition, kg"
    )
    mass_final_kg: float = Field(gt=0, le=1e7, description="m_f, mass at burn-out, kg")
    rho_c_final_m: float = Field(
        ge=-1e3,
        le=1e3,
        description="ρ_Cf = ρ_C(T), offset of the centre of mass along the axis at burn-out, m "
        "(either sign; only ρ_C² enters (2.12)). A₃(t) − m(t)ρ_C²(t) must stay positive.",
    )


class CoaxialInputs(BaseModel):
    """Inertias, burn and initial state of two coaxial bodies of variable mass.

    Body 1 (a spinning solid-rocket motor) loses inertia linearly over the burn, (3.1):
    A₁(t) = A₁ − Δ_A·t/T, C₁(t) = C₁ − Δ_C·t/T; body 2 keeps A₂, C₂. Defaults are the worked
    example of §4 of the coaxial paper. Give exactly one of ``transverse_rate_rad_s`` (with
    ``transverse_rate_sign``) and ``g0``; giving ``g0`` alone replaces the default transverse
    rate.

    The paper's example gives "L₀ = 1.1 rad/s". L₀ is defined as the dimensionless amplitude
    G(0) of (3.2), but G = 1.1 would break the small-nutation assumption (3.7); the defaults
    read it as the initial transverse rate 1.1 rad/s with q₂(0) = +1.1 rad/s
    (transverse_rate_sign = 1), i.e. G(0) = 1.1/ω ≈ −0.306 with ω = −C₁σ₀/A = −3.6 rad/s; the
    other sign is transverse_rate_sign = -1 (see that field for why the preset uses +1).
    """

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    a1: float = Field(
        _PAPER["a1"],
        ge=MIN_INERTIA_KG_M2,
        le=MAX_INERTIA_KG_M2,
        description=f"A₁, equatorial inertia of body 1 at t = 0, kg·m² ({_INERTIA_RANGE})",
    )
    a2: float = Field(
        _PAPER["a2"],
        ge=MIN_INERTIA_KG_M2,
        le=MAX_INERTIA_KG_M2,
        description=f"A₂, equatorial inertia of body 2, kg·m² ({_INERTIA_RANGE})",
    )
    c1: float = Field(
        _PAPER["c1"],
        ge=MIN_INERTIA_KG_M2,
        le=MAX_INERTIA_KG_M2,
        description=f"C₁, axial inertia of body 1 at t = 0, kg·m² ({_INERTIA_RANGE})",
    )
    c2: float = Field(
        _PAPER["c2"],
        ge=MIN_INERTIA_KG_M2,
        le=MAX_INERTIA_KG_M2,
        description=f"C₂, axial inertia of body 2, kg·m² ({_INERTIA_RANGE})",
    )
    delta_a: float = Field(
        _PAPER["delta_a"],
        gt=-MAX_INERTIA_KG_M2,
        lt=MAX_INERTIA_KG_M2,
        description="Δ_A = A₁ − A₁(T), the change of A₁ over the burn, kg·m²; |Δ_A| < A₁ (the "
        "final inertia stays positive (4.2) and at most doubles)",
    )
    delta_c: float = Field(
        _PAPER["delta_c"],
        gt=-MAX_INERTIA_KG_M2,
        lt=MAX_INERTIA_KG_M2,
        description="Δ_C = C₁ − C₁(T), the change of C₁ over the burn, kg·m²; |Δ_C| < C₁ (the "
        "final inertia stays positive (4.2) and at most doubles)",
    )
    burn_time_s: float = Field(
        _PAPER["burn_time_s"],
        ge=MIN_BURN_TIME_S,
        le=MAX_BURN_TIME_S,
        description=f"Burn time T, s ({MIN_BURN_TIME_S:g} to {MAX_BURN_TIME_S:g} s)",
    )
    sigma0_rad_s: float = Field(
        _PAPER["sigma0_rad_s"],
        ge=-MAX_RATE_RAD_S,
        le=MAX_RATE_RAD_S,
        description=f"σ₀, initial spin of body 1 relative to body 2, rad/s ({_RATE_RANGE})",
    )
    r0_rad_s: float = Field(
        _PAPER["r0_rad_s"],
        ge=-MAX_RATE_RAD_S,
        le=MAX_RATE_RAD_S,
        description=f"r₀, initial axial rate of body 2, rad/s ({_RATE_RANGE})",
    )
    gamma0_rad: float = Field(
        _PAPER["gamma0_rad"],
        gt=-GAMMA_LIMIT_RAD,
        lt=GAMMA_LIMIT_RAD,
        description=f"γ(0) of (2.14), rad (|γ| < {GAMMA_LIMIT_RAD:g}: (2.14) is singular at "
        "|γ| = π/2)",
    )
    psi0_rad: float = Field(
        _PAPER["psi0_rad"],
        ge=-MAX_ANGLE_RAD,
        le=MAX_ANGLE_RAD,
        description=f"ψ(0) of (2.14), rad ({_ANGLE_RANGE})",
    )
    transverse_rate_rad_s: float | None = Field(
        _PAPER["transverse_rate_rad_s"],
        ge=0,
        le=MAX_RATE_RAD_S,
        description="Initial transverse rate √(p₂² + q₂²) of body 2, rad/s, in the direction "
        "(p₂, q₂)(0) = ±(sin s₀, cos s₀) that transverse_rate_sign gives "
        f"(0 to {MAX_RATE_RAD_S:g} rad/s).",
    )
    transverse_rate_sign: Literal[1, -1] = Field(
        _PAPER["transverse_rate_sign"],
        description="Sign of the initial transverse rate: 1 gives (p₂(0), q₂(0)) = "
        "w·(sin s₀, cos s₀) and G(0) = w/ω, -1 the opposite direction and G(0) = −w/ω (w = "
        "transverse_rate_rad_s). Only with transverse_rate_rad_s; g0 carries its own sign. "
        + PAPER_L0_READING,
    )
    g0: float | None = Field(
        None,
        ge=-MAX_G0,
        le=MAX_G0,
        description="Signed dimensionless amplitude G(0) = L₀ of (3.2), instead of "
        f"transverse_rate_rad_s (|G(0)| ≤ {MAX_G0:g})",
    )
    s0_rad: float = Field(
        _PAPER["s0_rad"],
        ge=-MAX_ANGLE_RAD,
        le=MAX_ANGLE_RAD,
        description=f"s₀, initial phase F(0) of (3.2), rad ({_ANGLE_RANGE})",
    )
    phi0_rad: float = Field(
        0.0,
        ge=-MAX_ANGLE_RAD,
        le=MAX_ANGLE_RAD,
        description=f"φ(0) of (2.14), rad ({_ANGLE_RANGE})",
    )
    delta0_rad: float = Field(
        0.0,
        ge=-MAX_ANGLE_RAD,
        le=MAX_ANGLE_RAD,
        description=f"δ(0), relative angle of body 1, rad ({_ANGLE_RANGE})",
    )
    m_delta_n_m: float = Field(
        0.0,
        ge=-MAX_TORQUE_N_M,
        le=MAX_TORQUE_N_M,
        description="Constant internal torque M_δ between the bodies, N·m (0 in the paper; "
        f"|M_δ| ≤ {MAX_TORQUE_N_M:g} N·m)",
    )
    centre_of_mass: CentreOfMassIn | None = Field(
        None,
        description="Mass and centre-of-mass offset of (2.12); none: (2.15), the paper's "
        "equations without the term",
    )

    @model_validator(mode="before")
    @classmethod
    def _g0_replaces_rate(cls, data: Any) -> Any:
        # Giving g0 alone means "not the default transverse rate"; giving both is refused
        # by the numerics, naming transverse_rate_rad_s.
        if isinstance(data, dict) and data.get("g0") is not None:
            data = {"transverse_rate_rad_s": None, **data}
        return data


class SimulateRequest(CoaxialInputs):
    """One design point: the full equations (2.14)–(2.15) beside every approximation."""

    n_samples: int = Field(1001, ge=2, description="Uniform output samples over [0, T]")


class CandidateIn(BaseModel):
    """A labelled design point {Δ_A, Δ_C}."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    label: str = Field(min_length=1, max_length=40, description="Unique label of the point")
    delta_a: float = Field(
        gt=-MAX_INERTIA_KG_M2, lt=MAX_INERTIA_KG_M2, description="Δ_A, kg·m² (|Δ_A| < A₁)"
    )
    delta_c: float = Field(
        gt=-MAX_INERTIA_KG_M2, lt=MAX_INERTIA_KG_M2, description="Δ_C, kg·m² (|Δ_C| < C₁)"
    )


class DesignMapGrid(BaseModel):
    """The Fig. 3 map over an n_a × n_c grid of {Δ_A, Δ_C}: what the route and the job share.

    The synchronous route (:class:`DesignMapRequest`) adds the θ(t) curves; the
    ``design-map`` job (``spinlab.services.coaxial.design_map_job.DesignMapParams``) adds its
    chunking. The number of cells is bounded apart: ``max_sync_cells`` for the route, 2²⁰
    (1024 × 1024) for a job.
    """

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    base: CoaxialInputs = Field(
        default_factory=CoaxialInputs,
        description="Everything but the design point (its delta_a/delta_c are ignored)",
    )
    delta_a_range: tuple[float, float] = Field(
        PAPER_DELTA_A_RANGE, description="[lo, hi] of Δ_A, kg·m²; −A₁ < lo < hi < A₁ (4.2)"
    )
    delta_c_range: tuple[float, float] = Field(
        PAPER_DELTA_C_RANGE, description="[lo, hi] of Δ_C, kg·m²; −C₁ < lo < hi < C₁ (4.2)"
    )
    n_a: int = Field(
        64, ge=2, le=1024, description="Grid points along Δ_A (ends included, at most 1024)"
    )
    n_c: int = Field(
        64, ge=2, le=1024, description="Grid points along Δ_C (ends included, at most 1024)"
    )
    metric: Metric = Field(
        "mean_theta2",
        description="mean_theta2: (1/T)∫θ² dt over the burn (rad²); final_theta: θ(T) (rad); "
        "max_theta: max θ over the burn (rad)",
    )
    candidates: list[CandidateIn] = Field(
        default_factory=list, max_length=100, description="Design points to rank by (4.9)"
    )


class DesignMapRequest(DesignMapGrid):
    """The Fig. 3 map over an n_a × n_c grid of {Δ_A, Δ_C}, with ranked candidates.

    At most 64 × 64 = 4096 cells are computed synchronously (``limit: max_sync_cells``);
    larger grids go to the jobs API, ``POST /api/v1/jobs`` with kind ``design-map`` and this
    body (without ``curve_labels``/``curve_samples``) as ``params``.
    """

    curve_labels: list[str] = Field(
        default_factory=list,
        max_length=24,
        description="Labels of candidates whose θ(t) curves to include in the answer",
    )
    curve_samples: int = Field(501, ge=2, le=20_001, description="Samples of each θ(t) curve")


class CurvePointIn(CandidateIn):
    """A design point whose θ(t) is wanted; ``rank`` keeps a map candidate's number and colour."""

    rank: int | None = Field(
        None, ge=1, description="Rank of the point among the map's candidates, if it is one"
    )


class CurvesRequest(BaseModel):
    """θ(t) of chosen design points (Fig. 4): full equations and approximations."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    base: CoaxialInputs = Field(default_factory=CoaxialInputs)
    candidates: list[CurvePointIn] = Field(min_length=1, max_length=24)
    n_samples: int = Field(501, ge=2, le=20_001, description="Samples of each curve over [0, T]")
    include_reference: bool = Field(
        True, description="Add the constant-inertia curve (Δ_A = Δ_C = 0), the reference of Fig. 4"
    )


class ApproximationErrorsOut(BaseModel):
    """Largest deviations of the closed forms from the full equations over [0, T].

    A member is null where the approximation itself is not finite (far outside its
    assumptions, e.g. an inertia change that makes a closed form overflow).
    """

    exact_phase_rate_rad_s: float | None = Field(
        description="(p₂, q₂) of (3.2) with the exact phase (3.4)"
    )
    truncated_rate_rad_s: float | None = Field(description="(p₂, q₂) of the truncated rates (3.6)")
    transverse_rate_drift_rad_s: float | None = Field(
        description="Drift of √(p₂² + q₂²) of the full solution (conserved under (2.15))"
    )
    small_angle_theta_rad: float | None = Field(description="√(γ² + ψ²) (3.8) against the exact θ")
    fresnel_gamma_rad: float | None = Field(description="γ of the Fresnel solution (3.10)")
    fresnel_psi_rad: float | None = Field(description="ψ of (3.10)")
    fresnel_theta_rad: float | None = Field(description="√(γ² + ψ²) of (3.10) against the exact θ")
    averaged_gamma_rad: float | None = Field(description="γ of the averaged solution (4.4)")
    averaged_psi_rad: float | None = Field(description="ψ of (4.4)")
    averaged_theta_rad: float | None = Field(description="√(γ² + ψ²) of (4.4) against the exact θ")
    mean_theta2_averaged_rel: float | None = Field(description="Relative error of ⟨θ²⟩ of (4.5)")
    final_theta_averaged_rad: float | None = Field(description="θ(T) of (4.4)")
    max_theta_averaged_rad: float | None = Field(description="max θ of (4.4)")


class SimulationOut(BaseModel):
    """The full equations and every approximation on the same samples."""

    inputs: dict[str, Any] = Field(description="The request as validated (defaults filled in)")
    t_s: list[float]
    theta_rad: list[float | None] = Field(description="Exact nutation angle θ, full equations")
    theta_small_angle_rad: list[float | None] = Field(
        description="√(γ² + ψ²) (3.8) of the full solution"
    )
    theta_approx_rad: list[float] = Field(description="√(γ² + ψ²) of the Fresnel solution (3.10)")
    theta_averaged_rad: list[float] = Field(description="√(γ² + ψ²) of the averaged solution (4.4)")
    gamma_rad: list[float | None]
    psi_rad: list[float | None]
    phi_rad: list[float | None]
    delta_rad: list[float | None]
    p2_rad_s: list[float | None]
    q2_rad_s: list[float | None]
    r2_rad_s: list[float | None]
    sigma_rad_s: list[float | None]
    gamma_approx_rad: list[float] = Field(description="γ of (3.10)")
    psi_approx_rad: list[float] = Field(description="ψ of (3.10)")
    gamma_averaged_rad: list[float] = Field(description="γ of (4.4)")
    psi_averaged_rad: list[float] = Field(description="ψ of (4.4)")
    g: float = Field(description="Signed amplitude G = L₀ of (3.2), constant under (3.3)")
    transverse_rate_rad_s: float = Field(description="|ωG|, initial √(p₂² + q₂²)")
    omega_rad_s: float = Field(description="Characteristic rate ω of (3.2)")
    kappa_rad_s2: float = Field(description="κ of (3.5)")
    tau_bar: float = Field(description="τ̄ = κT/(2ω) of §4")
    mu: float = Field(description="μ = Δ_A/A of §4")
    fresnel_case: int = Field(description="Case 1 or 2 of (3.10)")
    criterion: float = Field(description="Δ_A/A − Δ_C/C₁ of (4.9)")
    region: Region = Field(description=REGION_DOC)
    k: float = Field(description="Slope A/C₁ of the line Δ_A = k·Δ_C (4.10)")
    mean_theta2: float | None = Field(description="(1/T)∫θ² dt, full equations, rad²")
    mean_theta2_small_angle: float | None = Field(description="(1/T)∫(γ² + ψ²) dt, rad²")
    mean_theta2_averaged: float = Field(description="⟨θ²⟩ of (4.5), rad²")
    final_theta_rad: float | None = Field(description="θ(T), full equations")
    final_theta_averaged_rad: float = Field(description="θ(T) of (4.4)")
    max_theta_rad: float | None = Field(description="max θ over the burn, full equations")
    max_theta_averaged_rad: float = Field(description="max θ of (4.4)")
    t_max_theta_s: float | None = Field(description="Time of max θ, full equations")
    errors: ApproximationErrorsOut
    warnings: list[str] = Field(description="Where the approximations' assumptions do not hold")
    success: bool = Field(description="Whether the full integration reached T")
    message: str
    figures: dict[str, FigureJSON] | None = None


class LineOut(BaseModel):
    """Two points of the line Δ_A = k·Δ_C (4.10) at the ends of the Δ_C range."""

    delta_c: list[float] = Field(description="kg·m²")
    delta_a: list[float] = Field(description="kg·m²")


class GridOut(BaseModel):
    """Arrays over the grid: row i for delta_a[i], column j for delta_c[j]."""

    delta_a: list[float] = Field(description="kg·m²")
    delta_c: list[float] = Field(description="kg·m²")
    metric_full: list[list[float | None]] = Field(
        description="The metric from the full equations; null where a cell's integration failed"
    )
    metric_averaged: list[list[float]] = Field(description="The metric from (4.5)/(4.4)")
    criterion: list[list[float]] = Field(description="Δ_A/A − Δ_C/C₁ of (4.9)")
    region: list[list[Region]] = Field(description=REGION_DOC)


class RankedCandidateOut(BaseModel):
    label: str
    rank: int = Field(description="1 farthest above the line (largest criterion)")
    delta_a: float = Field(description="kg·m²")
    delta_c: float = Field(description="kg·m²")
    criterion: float = Field(description="Δ_A/A − Δ_C/C₁ of (4.9)")
    signed_distance: float = Field(description="Distance from the line, positive above, kg·m²")
    region: Region = Field(description=REGION_DOC)
    metric_full: float | None
    metric_averaged: float | None


class ReferenceOut(BaseModel):
    """The chosen metric for constant inertias (Δ_A = Δ_C = 0), the reference of Fig. 4."""

    metric_full: float | None
    metric_averaged: float


class CurveOut(BaseModel):
    """θ(t) of one design point: full equations and the approximations (Fig. 4)."""

    label: str
    rank: int | None = Field(description="Rank among the map's candidates, if given")
    reference: bool = Field(description="True for the constant-inertia curve")
    delta_a: float = Field(description="kg·m²")
    delta_c: float = Field(description="kg·m²")
    criterion: float = Field(description="Δ_A/A − Δ_C/C₁ of (4.9)")
    region: Region = Field(description=REGION_DOC)
    t_s: list[float]
    theta_rad: list[float | None] = Field(description="Exact θ, full equations")
    theta_small_angle_rad: list[float | None] = Field(description="√(γ² + ψ²) (3.8), full")
    theta_approx_rad: list[float] = Field(description="√(γ² + ψ²) of the Fresnel solution (3.10)")
    theta_averaged_rad: list[float] = Field(description="√(γ² + ψ²) of (4.4)")
    success: bool


class DesignMapOut(BaseModel):
    inputs: dict[str, Any] = Field(description="The request as validated (defaults filled in)")
    k: float = Field(description="Slope A/C₁ of the line (4.10)")
    line: LineOut
    metric: Metric
    metric_unit: str
    grid: GridOut
    candidates: list[RankedCandidateOut] = Field(description="Sorted by rank")
    constant_inertia: ReferenceOut
    curves: list[CurveOut] | None = Field(
        None, description="θ(t) of the candidates named in curve_labels"
    )
    n_failed_cells: int
    success: bool = Field(description="Whether every cell's integration reached T")
    message: str
    figures: dict[str, FigureJSON] | None = None


class CurvesOut(BaseModel):
    inputs: dict[str, Any]
    curves: list[CurveOut]
    figures: dict[str, FigureJSON] | None = None


class PresetOut(BaseModel):
    """The §4 example of the coaxial paper, ready to post to the simulate and map routes."""

    inputs: CoaxialInputs
    delta_a_range: tuple[float, float] = Field(description="kg·m²")
    delta_c_range: tuple[float, float] = Field(description="kg·m²")
    n_a: int
    n_c: int
    metric: Metric
    candidates: list[CandidateIn] = Field(
        description="Seven illustrative design points, four in D and three in N. The "
        "coordinates of the points of Fig. 3 are not in the text (the figure did not "
        "survive), so these are not the paper's points."
    )
    notes: list[str]
