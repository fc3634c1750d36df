"""Request and response bodies of the orientation-regime routes (§1–3 of the damping paper).

Angles and rates are in deg and deg/s, times in days, damper constants in SI, each with its
unit in the field name. Physical ranges (0 < λ < 1, a unit damper axis, non-negative damping,
the existence of the conical precession, the synchronous limit) are checked by the numerics
and answered with 422 naming the field; the schema only fixes types and the obvious bounds.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

from spinlab.schemas.common import FigureJSON

Law = Literal["exact-average", "closed-form"]

#: Largest damper constants accepted: beyond them the damper's own time scale is under a
#: millisecond, a million times faster than anything it damps, and its powers overflow.
MAX_KAPPA1_PER_S = 1e4
MAX_KAPPA2_PER_S2 = 1e8
MAX_R22_PLUS_R33_OVER_A_S = 1e9
#: Longest run of any request, days (a century): the synchronous limit and the job's own
#: bounds are far tighter for every damper, this keeps the arithmetic of the days finite.
MAX_DURATION_DAYS = 36_525.0

MAX_RATE_DEG_S = 1e9
"""Bound on any spin rate in a request, deg/s: far above the precession's existence limit
ω₀|4 − 3λ|/λ for every accepted λ and ω₀, so it only keeps the arithmetic finite."""


class FlywheelDamperIn(BaseModel):
    """The elastic flywheel damper of example 2, §3: q̈ + κ₁q̇ + κ₂q + n·ω̇ = 0."""

    model_config = ConfigDict(extra="forbid")

    type: Literal["flywheel"]
    j_over_a: float = Field(
        ge=0,
        lt=1,
        description="ε = J/A, the flywheel's axial moment over the carrier's axial moment "
        "(dimensionless, 0 ≤ ε < 1)",
    )
    kappa1_per_s: float = Field(
        ge=0,
        le=MAX_KAPPA1_PER_S,
        description="κ₁ = g₁/J, viscous friction of the flywheel, 1/s (0 to "
        f"{MAX_KAPPA1_PER_S:g}: a friction time of at least 0.1 ms; 0 switches the dissipation "
        "off)",
    )
    kappa2_per_s2: float = Field(
        ge=0,
        le=MAX_KAPPA2_PER_S2,
        description="κ₂ = g₂/J, stiffness of the flywheel's spring, 1/s² (0 to "
        f"{MAX_KAPPA2_PER_S2:g}: a spring period of at least a millisecond)",
    )
    axis: list[Annotated[float, Field(ge=-1, le=1)]] = Field(
        min_length=3,
        max_length=3,
        description="Unit vector n = [n₁, n₂, n₃] of the flywheel axis in the body frame "
        "Ox₁x₂x₃ (dimensionless, |n| = 1 to within 1e-6; not normalised for you)",
    )


class FluidDamperIn(BaseModel):
    """The cavity with viscous fluid of example 1, §3: m = Rω̈ + ω×(Rω̇) on the body.

    The averaged laws need only (R₂₂ + R₃₃)/A; the full equations (1.1)–(1.2) need the whole
    symmetric tensor R, given per unit axial moment A (R/A in seconds, the analysts' form of
    R in kg·m²·s: divide each entry by A in kg·m²). Give either or both; with the tensor, the
    averaged laws use its R₂₂ + R₃₃ and a ``r22_plus_r33_over_a`` given beside it must agree.
    """

    model_config = ConfigDict(extra="forbid")

    type: Literal["fluid"]
    r22_plus_r33_over_a: float | None = Field(
        None,
        ge=0,
        le=MAX_R22_PLUS_R33_OVER_A_S,
        description="(R₂₂ + R₃₃)/A of Chernousko's matrix R, in seconds (0 to "
        f"{MAX_R22_PLUS_R33_OVER_A_S:g} s; the small parameter ε absorbed); "
        "εα = 2ω₀²((R₂₂ + R₃₃)/A)(1 − λ)/(4 − 3λ) of (3.1). Optional when r_over_a_s is given",
    )
    r_over_a_s: (
        list[Annotated[float, Field(ge=-MAX_R22_PLUS_R33_OVER_A_S, le=MAX_R22_PLUS_R33_OVER_A_S)]]
        | None
    ) = Field(
        None,
        min_length=6,
        max_length=6,
        description="The whole tensor R/A in the body axes Ox₁x₂x₃, seconds, as six entries "
        "[R₁₁, R₂₂, R₃₃, R₁₂, R₁₃, R₂₃]/A (R in kg·m²·s divided by A in kg·m²); symmetric "
        "positive semi-definite (R = 0 is the rigid body). Needed by the full equations "
        "(POST /api/v1/orientation/simulate)",
    )


DamperIn = Annotated[FlywheelDamperIn | FluidDamperIn, Field(discriminator="type")]
#: The tags pydantic puts in the location of an error inside the union (``damper.flywheel.
#: kappa1_per_s``): the request has no such member, so a 422 names ``damper.kappa1_per_s``.
DAMPER_TAGS = frozenset({"flywheel", "fluid"})


class SatelliteParameters(BaseModel):
    """λ and ω₀ of the satellite on its circular orbit."""

    model_config = ConfigDict(populate_by_name=True, extra="forbid")

    lam: float = Field(
        alias="lambda",
        gt=0,
        lt=1,
        description="λ = A/C, axial over equatorial moment of inertia (the theory needs 0 < λ < 1)",
    )
    omega0_deg_s: float = Field(
        gt=0, le=10, description="Orbital rate ω₀, deg/s (0.067 for the paper's 90-minute orbit)"
    )


class PrecessionRequest(SatelliteParameters):
    omega_deg_s: float = Field(
        ge=-MAX_RATE_DEG_S, le=MAX_RATE_DEG_S, description="Spin rate Ω = ω₁, deg/s"
    )


class PrecessionOut(BaseModel):
    """The conical precession (2.3) at one Ω."""

    exists: bool = Field(description="|λΩ| < ω₀|4 − 3λ|, the existence condition of (2.3)")
    omega_deg_s: float
    omega_over_omega0: float
    beta0_deg: float | None = Field(
        description="Tilt β₀(Ω) = arcsin(λΩ/(ω₀(4 − 3λ))) of the symmetry axis from the local "
        "vertical, deg; null where the precession does not exist"
    )
    cos2_beta0: float | None = Field(description="cos²β₀, the factor dropped in (3.1)/(3.3)")
    p0_deg_s: float = Field(
        description="Rate P₀ = 4(1 − λ)Ω/(4 − 3λ) of the spin angle γ in the orbital frame, deg/s"
    )
    transverse_rate_deg_s: float | None = Field(
        description="Amplitude ω₀cos β₀ of ω₂ = ω₀cos β₀ cos γ and ω₃ = −ω₀cos β₀ sin γ, deg/s"
    )
    existence_limit_deg_s: float = Field(description="ω₀|4 − 3λ|/λ: (2.3) needs |Ω| below it")
    in_applicability_domain: bool = Field(
        description="Whether |Ω| lies in the domain of the exponential law (4.1) "
        "(cos²β₀ ≥ 0.99, above the largest resonance)"
    )


class ResonancesRequest(SatelliteParameters):
    l_max: int = Field(
        8,
        ge=1,
        le=200,
        description="(2.7): spin harmonics l = 1..l_max; (2.6): orbital harmonics |l| ≤ l_max "
        "(at most 200)",
    )
    m_max: int | None = Field(
        None,
        ge=0,
        le=200,
        description="Given: the conditions (2.6) with spin harmonics 0 ≤ m ≤ m_max, for "
        "perturbations periodic in the orbital position u = ω₀t; null: the conditions (2.7)",
    )


class ResonanceOut(BaseModel):
    l: int = Field(description="(2.7): harmonic of the spin angle; (2.6): of the orbit (× ω₀)")
    m: int | None = Field(description="(2.6): harmonic of the spin angle (× P₀); null for (2.7)")
    omega_deg_s: float = Field(description="The resonant spin rate Ω > 0, deg/s")
    omega_over_omega0: float
    p0_deg_s: float = Field(description="P₀(Ω) at the resonance, deg/s")
    beta0_deg: float = Field(description="β₀(Ω) at the resonance, deg")
    condition: str = Field(description='"(2.7)" or "(2.6)"')
    kind: str = Field(description='"natural frequency" or "commensurability" (lω₀ + mP₀ = 0)')


class ResonancesOut(BaseModel):
    condition: str
    resonances: list[ResonanceOut] = Field(description="Sorted by Ω")


class ApplicabilityRequest(SatelliteParameters):
    cos2_min: float = Field(
        0.99, gt=0, lt=1, description="Threshold on cos²β₀(Ω); the paper uses 0.99"
    )
    l_max: int = Field(8, ge=1, le=200, description="Highest harmonic of (2.7) searched (1..200)")


class LimitedBy(BaseModel):
    min: str = Field(description='What sets the lower bound, e.g. "resonance l=1 (2.7)"')
    max: str = Field(description='What sets the upper bound, e.g. "cos²β₀ ≥ 0.99"')


class ApplicabilityOut(BaseModel):
    """The band of |Ω| where the exponential decay law (4.1) applies."""

    omega_min_deg_s: float = Field(description="Lower bound: the largest resonance of (2.7)")
    omega_max_deg_s: float = Field(description="Upper bound: where cos²β₀(Ω) falls to cos2_min")
    omega_min_over_omega0: float
    omega_max_over_omega0: float
    limited_by: LimitedBy
    is_empty: bool = Field(description="No Ω satisfies both conditions (e.g. λ ≳ 0.17)")
    cos2_min: float
    existence_limit_deg_s: float = Field(description="Bound ω₀(4 − 3λ)/λ of the precession (2.3)")
    p0_at_min_deg_s: float = Field(description="P₀ at the lower bound (the paper's '1.96ω₀')")
    resonances: list[ResonanceOut] = Field(description="All resonances of (2.7), l = 1..l_max")
    warnings: list[str] = Field(
        [], description="What the band means for the answer, e.g. that it is empty (is_empty)"
    )
    figures: dict[str, FigureJSON] | None = Field(
        None, description="With ?figures=true: beta0 (β₀(Ω) with resonances and the band)"
    )


class DecayRequest(SatelliteParameters):
    """Inputs shared by the averaged law and the full simulation."""

    omega_initial_deg_s: float = Field(
        ge=-MAX_RATE_DEG_S,
        le=MAX_RATE_DEG_S,
        description="Ω at t = 0, deg/s; the conical precession (2.3) must exist there and |Ω| "
        "must lie above the largest resonance of (2.7)",
    )
    duration_days: float = Field(
        gt=0,
        le=MAX_DURATION_DAYS,
        allow_inf_nan=False,
        description=f"Length of the run, days (at most {MAX_DURATION_DAYS:g} days); at most the "
        "synchronous limit (the time the "
        "averaged law takes to bring |Ω| down to the largest resonance)",
    )


class ExternalMomentIn(BaseModel):
    """m₁/A = M_c/A − (k/A)ω₁ about the longitudinal axis: the ⟨m₁⟩ term of (2.9).

    §4 names two such moments and rules them out by order of magnitude: the eddy-current
    moment of the Earth's magnetic field (the form −kω₁) and the non-potential aerodynamic
    moment (about constant over a revolution). Both are given per unit axial moment A, as the
    rates they change Ω by. ``POST /api/v1/orientation/required-moments`` says how large
    either would have to be, alone, to give an observed τ.
    """

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    constant_deg_s_per_day: float = Field(
        0.0,
        ge=-1e3,
        le=1e3,
        description="M_c/A of a constant moment, as the change of Ω it alone makes, deg/s per "
        "day (positive spins up for Ω > 0)",
    )
    linear_per_day: float = Field(
        0.0,
        ge=0,
        le=1e3,
        description="k/A of the dissipative moment −kω₁, 1/day: alone it gives (4.1) with "
        "τ = 1/(k/A)",
    )


class DecayLawRequest(DecayRequest):
    damper: DamperIn
    external_moment: ExternalMomentIn | None = Field(
        None,
        description="An external moment about Ox₁ beside the damper, the ⟨m₁⟩ of (2.9) (none "
        "in the paper's examples); the closed form keeps it for the fluid damper only",
    )
    law: Law = Field(
        "exact-average",
        description='"exact-average": Ω̇ = εQ₁(Ω) of (2.8)/(2.9) with cos²β₀ kept; '
        '"closed-form": (3.1) for the fluid damper, (3.4) for the flywheel (cos²β₀ ≈ 1)',
    )
    n_points: int = Field(201, ge=2, description="Samples of Ω(t), uniform in t")


class SimulationRequest(DecayRequest):
    """The full equations from the conical precession (2.3) at Ω(0).

    Unlike the averaged routes, Ω(0) may lie below the largest resonance and the run may pass
    it: the answer then lays the full equations beside (2.8) across the resonances.
    """

    damper: DamperIn = Field(
        description="The flywheel (3.2) or the viscous-fluid cavity; the cavity's full equations "
        "need its whole tensor, damper.r_over_a_s"
    )
    external_moment: ExternalMomentIn | None = Field(
        None,
        description="An external moment about Ox₁ beside the damper (the m₁ of (1.1), the "
        "⟨m₁⟩ of (2.9))",
    )
    rtol: float = Field(1e-10, ge=1e-13, le=1e-3, description="Relative tolerance of DOP853")
    n_points: int = Field(
        2001, ge=2, description="Samples of every series, uniform in t (decimated from the run)"
    )
    gamma0_deg: float = Field(
        0.0, ge=-360, le=360, allow_inf_nan=False, description="Initial spin angle γ, deg (±360)"
    )
    epsilon_b_over_c: float = Field(
        0.0, ge=-0.5, le=0.5, description="Small asymmetry εB/C: the moment about Ox₂ is C + εB"
    )


class FlywheelCoefficientsOut(BaseModel):
    """a, b, c of (3.3) (with c = √κ₂·(4 − 3λ)/(4(1 − λ)))."""

    a_per_s3: float
    b_per_s: float
    c_per_s: float
    j_over_a: float
    tau_exponential_days: float | None = Field(
        description="b²/(εa): τ of the κ₂ = 0, |Ω| ≪ b exponential limit; null if κ₂ > 0 or "
        "without dissipation"
    )


class FluidCoefficientsOut(BaseModel):
    eps_alpha_per_s: float = Field(description="εα of (3.1), 1/s")
    tau_days: float | None = Field(description="1/(εα), the time constant of (3.1)")


class ResonancePassageOut(BaseModel):
    """A regular resonant point that the solution of (2.8) crossed."""

    resonance: ResonanceOut
    omega_deg_s: float = Field(description="Signed Ω at the crossing, ±Ω_r, deg/s")
    t_days: float = Field(description="Time of the crossing, days")
    direction: Literal["down", "up"] = Field(description="Whether |Ω| falls or rises there")
    rate_deg_s_per_day: float = Field(description="Ω̇ = F(Ω_r) at the crossing, deg/s per day")


class SingularPointOut(BaseModel):
    """A point of the Ω axis that (2.8) cannot carry a solution through."""

    kind: Literal["P0 = 0", "equilibrium at a resonance", "existence limit"]
    omega_deg_s: float
    resonance: ResonanceOut | None
    t_days: float | None = Field(description="When it was reached (null: only approached)")
    message: str


class AveragedEvolutionOut(BaseModel):
    """(2.8) integrated between and through the resonances of (2.7) (§2, after (2.8))."""

    resonances: list[ResonanceOut] = Field(description="Every resonance of (2.7), Ω_r > 0")
    intervals_deg_s: list[tuple[float, float]] = Field(
        description="Intervals of |Ω| between consecutive resonant points, deg/s: inside each "
        "(2.8) holds with error O(ε) over times ~1/ε"
    )
    passages: list[ResonancePassageOut] = Field(description="Regular resonances crossed")
    stop: SingularPointOut | None = Field(description="A singular point reached: the end")
    approach: SingularPointOut | None = Field(
        description="A singular point the solution tends to without reaching it"
    )


class DecayLawOut(BaseModel):
    """Ω(t) under an averaged law, with its local decay time −Ω/Ω̇."""

    law: Law
    damper_type: Literal["flywheel", "fluid"]
    t_days: list[float]
    omega_deg_s: list[float]
    tau_days_local: list[float | None] = Field(
        description="−Ω/Ω̇ under the same law, days (null where Ω̇ = 0)"
    )
    synchronous_limit_days: float | None = Field(
        description="Time for the exact average to reach the largest resonance (null: never)"
    )
    evolution: AveragedEvolutionOut | None = Field(
        None,
        description="When the exact average starts below the largest resonance or reaches it: "
        "the evolution between and through the resonances (null: the run stays above them)",
    )
    flywheel: FlywheelCoefficientsOut | None
    fluid: FluidCoefficientsOut | None
    applicability: ApplicabilityOut
    success: bool
    message: str
    warnings: list[str] = Field(
        [],
        description="Where the answer's assumptions do not hold: an empty applicability domain "
        "(the law then describes no exponential decay), Ω outside the domain",
    )
    figures: dict[str, FigureJSON] | None = None


class DeviationSegmentOut(BaseModel):
    """The deviation of the full equations from (2.8) between two consecutive passages."""

    t_start_days: float = Field(description="From the start or a passage, days")
    t_end_days: float = Field(description="To the next passage or the end, days")
    resonance_at_start: ResonanceOut | None = Field(
        description="The resonance passed at t_start_days (null for the first stretch)"
    )
    n_revolutions: int = Field(description="Complete orbital revolutions inside the stretch")
    max_abs_deviation: float | None = Field(
        description="max |full mean / (2.8) mean − 1| over them (null without a revolution)"
    )
    mean_deviation: float | None = Field(description="Mean of full mean / (2.8) mean − 1")


class AcrossResonanceOut(BaseModel):
    """The full equations beside (2.8) across resonances (§2, after (2.8)), per revolution."""

    revolution_mid_days: list[float] = Field(description="Mid-times of the revolutions, days")
    full_mean_deg_s: list[float | None] = Field(description="Mean ω₁ of the full equations")
    averaged_mean_deg_s: list[float | None] = Field(
        description="Mean Ω of (2.8) over the same revolutions (null after a stop)"
    )
    relative_deviation: list[float | None] = Field(description="full / averaged − 1")
    segments: list[DeviationSegmentOut] = Field(description="One per stretch between passages")
    max_deviation_before: float | None = Field(
        description="max |deviation| before the first passage"
    )
    max_deviation_after: float | None = Field(
        description="max |deviation| after it (null without a passage)"
    )


class OrientationSimulationOut(BaseModel):
    """The full equations (1.1)–(1.2) with either damper against the averaged theory.

    Every series has one value per entry of ``t_days``; values that do not exist (the trend of
    a run shorter than one orbital revolution) are null.
    """

    damper_type: Literal["flywheel", "fluid"] = Field(
        description="Flywheel: the damper's own equation; fluid: the moment m = Rω̈ + ω×(Rω̇)"
    )
    t_days: list[float]
    omega1_deg_s: list[float] = Field(description="ω₁ of the full solution")
    omega1_trend_deg_s: list[float | None] = Field(
        description="Slow trend of ω₁: the means over consecutive orbital revolutions, "
        "interpolated to the samples between the first and the last mid-revolution time "
        "(null within half a revolution of either end)"
    )
    averaged_deg_s: list[float | None] = Field(
        description="Ω(t) of the exact averaged law (2.8)/(2.9), the external moment's ⟨m₁⟩ "
        "included; across resonances integrated through them (null after a singular point "
        "where it stops)"
    )
    closed_form_deg_s: list[float] = Field(
        description="Ω(t) of the closed form: (3.4) for the flywheel ((2.9) with cos²β₀ ≈ 1 "
        "when an external moment is given), (3.1) with the moment for the fluid damper"
    )
    residual_deg_s: list[float | None] = Field(description="trend − averaged")
    orientation_error_deg: list[float] = Field(
        description="Angle between the symmetry axis Ox₁ and the local vertical −OX₃"
    )
    beta_deg: list[float]
    delta_deg: list[float]
    tau_local_days: list[float | None] = Field(
        description="−Ω/Ω̇ of (3.3) along the averaged law, days"
    )
    fitted_tau_days: float | None = Field(
        description="τ of the spin-decay fit (4.2) to the simulated ω₁ (every sample of the run)"
    )
    fitted_tau_averaged_days: float | None = Field(
        description="τ of the same fit to the averaged law on the same samples"
    )
    tau_exponential_days: float | None = Field(
        description="b²/(εa), the κ₂ = 0 exponential limit of (3.4); null if κ₂ > 0"
    )
    max_relative_deviation: float | None = Field(
        description="max |trend − averaged| / |averaged| where the trend exists (O(ε) over "
        "times ~1/ε by the averaging theorem)"
    )
    invariant_drift: float | None = Field(
        description="max |h + E_d − W − h(0)| / max(|h(0)|, ω₀²): drift of the Jacobi integral "
        "plus the energy the damper dissipated minus the work W of the external moment, a "
        "check of the integration"
    )
    beta0_initial_deg: float
    p0_initial_deg_s: float
    synchronous_limit_days: float | None
    applicability: ApplicabilityOut
    n_samples_run: int = Field(description="Samples of the run the series were decimated from")
    nfev: int
    nsteps: int
    success: bool
    message: str
    evolution: AveragedEvolutionOut | None = Field(
        None,
        description="When the run starts below the largest resonance or reaches it: (2.8) "
        "between and through the resonances (null: the run stays above them)",
    )
    across_resonance: AcrossResonanceOut | None = Field(
        None,
        description="With evolution: the full equations beside (2.8) per orbital revolution, "
        "and their deviation on each stretch between passages",
    )
    warnings: list[str]
    figures: dict[str, FigureJSON] | None = Field(
        None,
        description="With ?figures=true: omega, orientation_error, residuals, beta0, and "
        "across_resonance when the run meets a resonance",
    )


class OrientationPresetOut(BaseModel):
    """The paper's parameters, ready to post to the routes above."""

    lam: float = Field(serialization_alias="lambda")
    omega0_deg_s: float
    omega_initial_deg_s: float
    duration_days: float
    damper: FlywheelDamperIn
    fluid_damper: FluidDamperIn = Field(
        description="A viscous-fluid damper with τ = 1/(εα) equal to the paper's mean τ"
    )
    rtol: float
    n_points: int
    notes: str = Field(description="Where the values come from")


class RequiredMomentsRequest(BaseModel):
    """An observed decay time τ of (4.1) over one free-motion interval (§4: 5.9–10 days)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    tau_days: float = Field(ge=1e-3, le=1e5, description="Observed τ, days (at least 1e-3)")
    omega_initial_deg_s: float = Field(
        ge=-MAX_RATE_DEG_S,
        le=MAX_RATE_DEG_S,
        description="Ω₀ at the start of the interval, deg/s (not 0)",
    )
    interval_days: float = Field(
        gt=0, le=1e4, description="Length of the interval the constant moment is matched over"
    )
    a_kg_m2: float | None = Field(
        None, gt=0, le=1e12, description="Axial moment of inertia A, to answer in N·m too"
    )


class RequiredMomentsOut(BaseModel):
    """The linear and the constant moment that would each, alone, explain the observed τ."""

    tau_days: float
    omega_initial_deg_s: float
    interval_days: float
    linear_per_day: float = Field(description="k/A = 1/τ of the moment −kω₁, 1/day")
    constant_deg_s_per_day: float = Field(
        description="M_c/A that takes Ω from Ω₀ to Ω₀e^(−T/τ) over the interval T, deg/s per "
        "day (a constant moment brakes linearly: it cannot follow (4.2) over the interval)"
    )
    linear_n_m_s: float | None = Field(description="k = A·(k/A), N·m·s (null without A)")
    constant_n_m: float | None = Field(description="M_c = A·(M_c/A), N·m (null without A)")
    constant_largest_gap_deg_s: float = Field(
        description="Largest |Ω| gap over the interval between the constant moment's straight "
        "line and the exponential (4.2) it replaces, deg/s: measurements this much apart tell "
        "the two laws apart"
    )
    constant_largest_gap_at_days: float = Field(
        description="Time after the start of the interval at which that gap is largest, days"
    )
    figures: dict[str, FigureJSON] | None = Field(
        None,
        description="With ?figures=true: omega (Ω(t) over the interval under each moment "
        "alone, beside the observed exponential)",
    )
