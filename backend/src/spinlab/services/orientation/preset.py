"""The orientation workspace's starting point: the paper's complex and a damper of its τ."""

from __future__ import annotations

from spinlab import units
from spinlab.schemas.orientation import FluidDamperIn, FlywheelDamperIn, OrientationPresetOut

# The paper's Salyut-7 / Kosmos-1686 complex (§4) and a flywheel damper that gives its τ.
PRESET_LAMBDA = 0.056
PRESET_OMEGA0_DEG_S = 0.067
PRESET_OMEGA_INITIAL_DEG_S = 0.45
PRESET_DURATION_DAYS = 10.0
PRESET_FLYWHEEL = {"j_over_a": 0.043, "kappa1_per_s": 0.02, "kappa2_per_s2": 0.0}
PRESET_AXIS = (0.0, 1.0, 0.0)
PRESET_TAU_DAYS = 8.5
PRESET_NOTES = (
    "λ = 0.056 and ω₀ = 0.067 deg/s are the paper's values for the Salyut-7 / Kosmos-1686 "
    "complex (§4); Ω(0) = 0.45 deg/s is about the rate after a spin-up, just inside the domain "
    "0.13 ≤ |Ω| ≤ 0.46 deg/s of the exponential law. The flywheel has no spring (κ₂ = 0), so "
    "that (3.4) tends to the exponential law (3.1) with α = a/b² and τ = b²/(εa) = "
    "2κ₁k/(εω₀²(n₂² + n₃²)), k = (4 − 3λ)/(4(1 − λ)); κ₁ = 0.02 1/s puts b = κ₁k ≈ 2.5 times "
    "the top of the domain, so the local τ changes by only about 15 % across it; its axis is "
    "transverse (n = Ox₂). J/A = 0.043 then gives τ = 8.0 days in the exponential limit, and "
    "the fit (4.2) to a 10-day run from 0.45 deg/s about 8.5 days, the paper's mean. The "
    "fluid damper's (R₂₂ + R₃₃)/A makes 1/(εα) of (3.1) exactly 8.5 days."
)


def preset() -> OrientationPresetOut:
    """The paper's λ and ω₀ with a flywheel damper of the measured τ, and a fluid alternative."""
    lam, omega0 = PRESET_LAMBDA, units.deg_s_to_rad_s(PRESET_OMEGA0_DEG_S)
    # εα = 1/τ of (3.1) solved for (R₂₂ + R₃₃)/A.
    r_over_a = (4.0 - 3.0 * lam) / (
        2.0 * omega0**2 * (1.0 - lam) * units.days_to_s(PRESET_TAU_DAYS)
    )
    return OrientationPresetOut(
        lam=lam,
        omega0_deg_s=PRESET_OMEGA0_DEG_S,
        omega_initial_deg_s=PRESET_OMEGA_INITIAL_DEG_S,
        duration_days=PRESET_DURATION_DAYS,
        damper=FlywheelDamperIn(type="flywheel", axis=list(PRESET_AXIS), **PRESET_FLYWHEEL),
        fluid_damper=FluidDamperIn(type="fluid", r22_plus_r33_over_a=r_over_a),
        rtol=1e-10,
        n_points=2001,
        notes=PRESET_NOTES,
    )
