"""Averaged spin decay Ω̇ = εQ₁(Ω), equations (2.8)/(2.9), for the dampers of §3.

Viscous-fluid damper (example 1)::

    Ω̇ = −½ω₀²((R₂₂ + R₃₃)/A) P₀(Ω) cos²β₀(Ω)            exact average
    Ω̇ = −εαΩ,   εα = 2ω₀²((R₂₂ + R₃₃)/A)(1 − λ)/(4 − 3λ)  (3.1), cos²β₀ ≈ 1

Flywheel damper (example 2), with k = (4 − 3λ)/(4(1 − λ)) so that Ω = kP₀::

    εQ₁ = −ε κ₁ω₀²(n₂² + n₃²) P₀³ cos²β₀ / (2[(κ₂ − P₀²)² + κ₁²P₀²])   exact average
    Ω̇ = −εaΩ³ / [(c² − Ω²)² + b²Ω²]                                   (3.3), cos²β₀ ≈ 1
    b = κ₁k,  a = ½bω₀²(n₂² + n₃²),  c = √κ₂·k  (ERRATA: c must be a rate)

with the implicit solution (3.4) (ERRATA: last term −½c⁴(Ω⁻² − Ω₀⁻²))::

    ½(Ω² − Ω₀²) + (b² − 2c²) ln(Ω/Ω₀) − ½c⁴(Ω⁻² − Ω₀⁻²) = −εa(t − t₀)

and its limits: (3.5) Ω = Ω₀[1 − 2εaΩ₀⁻²t]^½ for |Ω| ≫ max(b, c); the power law
Ω = Ω₀[1 + 2εaΩ₀²c⁻⁴t]^−½ for |Ω| ≪ min(c, c²/b) (ERRATA: Ω₀², not Ω₀⁻²); and for κ₂ = 0,
|Ω| ≪ b, the exponential Ω = Ω₀exp(−εab⁻²t), i.e. (3.1) with α = a/b².

Every law is odd in Ω: the sign of Ω is kept, and Ω never crosses zero.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq

from spinlab.parameter_checks import (
    ParameterValueError,
    check_finite,
    check_inertia_ratio,
    check_positive,
)
from spinlab.physics.conical_precession import check_precession_exists
from spinlab.physics.dampers import Damper, FluidDamper, FlywheelDamper
from spinlab.physics.resonances import largest_resonance

__all__ = [
    "LAWS",
    "DecayLaw",
    "FlywheelCoefficients",
    "averaged_rate",
    "closed_form_34",
    "decay_law",
    "fluid_alpha_per_s",
    "fluid_exact_closed_form",
    "flywheel_coefficients",
    "kappa2_zero_exponential",
    "large_omega_35",
    "omega_over_p0",
    "rate_33",
    "sin_beta0_per_omega",
    "small_omega_power_law",
    "synchronous_limit_s",
]

LAWS = ("exact-average", "closed-form")


@dataclass(frozen=True)
class FlywheelCoefficients:
    """Coefficients of (3.3): a (1/s³), b and c (1/s), and eps = J/A (dimensionless)."""

    a: float
    b: float
    c: float
    eps: float


def omega_over_p0(lam: float) -> float:
    """k = Ω/P₀ = (4 − 3λ)/(4(1 − λ)) along the conical precession (2.3) (unchecked λ)."""
    return (4.0 - 3.0 * lam) / (4.0 * (1.0 - lam))


def sin_beta0_per_omega(lam: float, omega0: float) -> float:
    """ν of sin β₀ = νΩ, ν = λ/(ω₀(4 − 3λ)), (2.3), 1/(rad/s) (unchecked inputs)."""
    return lam / (omega0 * (4.0 - 3.0 * lam))


def fluid_alpha_per_s(lam: float, omega0_rad_s: float, damper: FluidDamper) -> float:
    """εα = 2ω₀²((R₂₂ + R₃₃)/A)(1 − λ)/(4 − 3λ) of (3.1), 1/s."""
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    return 2.0 * omega0**2 * damper.r22_plus_r33_over_a_s * (1.0 - lam) / (4.0 - 3.0 * lam)


def flywheel_coefficients(
    lam: float, omega0_rad_s: float, damper: FlywheelDamper
) -> FlywheelCoefficients:
    """a, b, c and ε of (3.3) from κ₁, κ₂, n and ε = J/A (with c = √κ₂·(4 − 3λ)/(4(1 − λ)))."""
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    k = omega_over_p0(lam)
    b = damper.kappa1_per_s * k
    return FlywheelCoefficients(
        a=0.5 * b * omega0**2 * damper.transverse_axis2,
        b=b,
        c=math.sqrt(damper.kappa2_per_s2) * k,
        eps=damper.j_over_a,
    )


def averaged_rate(
    lam: float, omega0_rad_s: float, damper: Damper, omega_rad_s: float, exact_cos2: bool = True
) -> float:
    """Ω̇ = εQ₁(Ω) of (2.8)/(2.9) for either damper, rad/s².

    Parameters
    ----------
    lam, omega0_rad_s : float
        λ = A/C and ω₀ (rad/s).
    damper : FluidDamper or FlywheelDamper
    omega_rad_s : float
        Ω, rad/s.
    exact_cos2 : bool, optional
        Keep the factor cos²β₀(Ω) (True) or set it to 1 as in (3.1)/(3.3) (False).
    """
    nu = sin_beta0_per_omega(lam, omega0_rad_s)
    cos2 = 1.0 - (nu * omega_rad_s) ** 2 if exact_cos2 else 1.0
    p0 = omega_rad_s / omega_over_p0(lam)
    if isinstance(damper, FluidDamper):
        return -0.5 * omega0_rad_s**2 * damper.r22_plus_r33_over_a_s * p0 * cos2
    k1, k2 = damper.kappa1_per_s, damper.kappa2_per_s2
    den = (k2 - p0 * p0) ** 2 + (k1 * p0) ** 2
    if den == 0.0:
        return 0.0
    num = damper.j_over_a * k1 * omega0_rad_s**2 * damper.transverse_axis2 * p0**3 * cos2
    return -num / (2.0 * den)


def rate_33(coef: FlywheelCoefficients, omega_rad_s: float) -> float:
    """Right-hand side of (3.3): −εaΩ³/[(c² − Ω²)² + b²Ω²], rad/s²."""
    w = omega_rad_s
    den = (coef.c**2 - w * w) ** 2 + (coef.b * w) ** 2
    return 0.0 if den == 0.0 else -coef.eps * coef.a * w**3 / den


def _as_times(t_s: ArrayLike) -> NDArray[np.float64]:
    t = np.atleast_1d(np.asarray(t_s, dtype=np.float64))
    if t.ndim != 1 or not np.all(np.isfinite(t)) or np.any(t < 0):
        raise ParameterValueError("t_s", "times must be finite and >= 0 (measured from t₀)")
    return t


def closed_form_34(
    coef: FlywheelCoefficients, omega_initial_rad_s: float, t_s: ArrayLike
) -> NDArray[np.float64]:
    """Ω(t) from the implicit solution (3.4) of (3.3), solved for Ω by bracketed root finding.

    Parameters
    ----------
    coef : FlywheelCoefficients
    omega_initial_rad_s : float
        Ω₀ = Ω(t₀), rad/s, non-zero.
    t_s : array_like, shape (m,)
        Times since t₀, s (≥ 0).

    Returns
    -------
    ndarray, shape (m,)
        Ω(t), rad/s, with the sign of Ω₀.
    """
    w0 = check_finite("omega_initial_rad_s", omega_initial_rad_s)
    t = _as_times(t_s)
    if w0 == 0.0:
        return np.zeros_like(t)
    x0 = abs(w0)
    a, b, c, eps = coef.a, coef.b, coef.c, coef.eps
    if a * eps == 0.0:
        return np.full_like(t, w0)
    lin = b * b - 2.0 * c * c
    c4 = c**4

    def lhs(u: float, rhs: float) -> float:
        # in u = ln(x/x0), so the bracket is scale-free
        x = x0 * math.exp(u)
        return (
            0.5 * (x * x - x0 * x0) + lin * u - 0.5 * c4 * (1.0 / (x * x) - 1.0 / (x0 * x0)) + rhs
        )

    out = np.empty_like(t)
    for i, ti in enumerate(t):
        rhs = eps * a * ti
        if rhs == 0.0:
            out[i] = x0
            continue
        if b == 0.0 and c == 0.0:
            # (3.3) degenerates to Ω̇ = −εa/Ω, which reaches Ω = 0 in finite time.
            out[i] = math.sqrt(max(x0 * x0 - 2.0 * rhs, 0.0))
            continue
        lo = -1.0
        while lhs(lo, rhs) > 0.0:
            lo *= 2.0
            if lo < -745.0:  # x below the smallest double: Ω has decayed to 0
                break
        if lhs(lo, rhs) > 0.0:
            out[i] = 0.0
            continue
        u = brentq(lhs, lo, 0.0, args=(rhs,), xtol=1e-15, rtol=4 * np.finfo(float).eps)
        out[i] = x0 * math.exp(u)
    return math.copysign(1.0, w0) * out


def large_omega_35(
    coef: FlywheelCoefficients, omega_initial_rad_s: float, t_s: ArrayLike
) -> NDArray[np.float64]:
    """(3.5): Ω = Ω₀[1 − 2εaΩ₀⁻²t]^½, the limit |Ω| ≫ max(b, c) of (3.4); 0 after it vanishes."""
    w0 = check_finite("omega_initial_rad_s", omega_initial_rad_s)
    t = _as_times(t_s)
    if w0 == 0.0:
        return np.zeros_like(t)
    arg = np.maximum(1.0 - 2.0 * coef.eps * coef.a * t / w0**2, 0.0)
    out: NDArray[np.float64] = w0 * np.sqrt(arg)
    return out


def small_omega_power_law(
    coef: FlywheelCoefficients, omega_initial_rad_s: float, t_s: ArrayLike
) -> NDArray[np.float64]:
    """Ω = Ω₀[1 + 2εaΩ₀²c⁻⁴t]^−½, the limit |Ω| ≪ min(c, c²/b) of (3.4) (needs κ₂ > 0)."""
    w0 = check_finite("omega_initial_rad_s", omega_initial_rad_s)
    t = _as_times(t_s)
    if coef.c == 0.0:
        raise ParameterValueError("kappa2_per_s2", "the small-|Ω| power law needs κ₂ > 0")
    return w0 / np.sqrt(1.0 + 2.0 * coef.eps * coef.a * w0**2 * t / coef.c**4)


def kappa2_zero_exponential(
    coef: FlywheelCoefficients, omega_initial_rad_s: float, t_s: ArrayLike
) -> NDArray[np.float64]:
    """Ω = Ω₀exp(−εab⁻²t), the limit κ₂ = 0, |Ω| ≪ b of (3.4) ((3.1) with α = a/b²)."""
    w0 = check_finite("omega_initial_rad_s", omega_initial_rad_s)
    t = _as_times(t_s)
    if coef.b == 0.0:
        return np.full_like(t, w0)
    return w0 * np.exp(-coef.eps * coef.a / coef.b**2 * t)


def fluid_exact_closed_form(
    lam: float, omega0_rad_s: float, damper: FluidDamper, omega_initial_rad_s: float, t_s: ArrayLike
) -> NDArray[np.float64]:
    """Solution of the fluid damper's exact average Ω̇ = −εαΩ cos²β₀(Ω) = −εαΩ(1 − ν²Ω²).

    With ν = λ/(ω₀(4 − 3λ)) it is logistic in Ω²: Ω² = Y/(1 + ν²Y),
    Y = Ω₀²e^(−2εαt)/(1 − ν²Ω₀²). Reduces to (3.1)'s exponential as ν → 0.
    """
    w0 = check_finite("omega_initial_rad_s", omega_initial_rad_s)
    t = _as_times(t_s)
    ea = fluid_alpha_per_s(lam, omega0_rad_s, damper)
    nu = sin_beta0_per_omega(lam, omega0_rad_s)
    y = w0**2 * np.exp(-2.0 * ea * t) / (1.0 - (nu * w0) ** 2)
    return math.copysign(1.0, w0) * np.sqrt(y / (1.0 + nu**2 * y))


@dataclass(frozen=True)
class DecayLaw:
    """Ω(t) under an averaged law, and its local decay time.

    Attributes
    ----------
    t_s : ndarray, shape (m,)
        Times since the start, s.
    omega_rad_s : ndarray, shape (m,)
        Ω(t), rad/s.
    tau_local_s : ndarray, shape (m,)
        −Ω/Ω̇ under the same law, s (inf where Ω̇ = 0).
    law : str
        "exact-average" (Ω̇ = εQ₁ with the exact cos²β₀) or "closed-form" ((3.1)/(3.4)).
    success : bool
    message : str
    """

    t_s: NDArray[np.float64]
    omega_rad_s: NDArray[np.float64]
    tau_local_s: NDArray[np.float64]
    law: str
    success: bool
    message: str


def _local_tau(rates: NDArray[np.float64], omega: NDArray[np.float64]) -> NDArray[np.float64]:
    with np.errstate(divide="ignore", invalid="ignore"):
        tau = np.where(rates != 0.0, -omega / rates, np.inf)
    return tau


def decay_law(
    lam: float,
    omega0_rad_s: float,
    damper: Damper,
    omega_initial_rad_s: float,
    t_s: ArrayLike,
    law: str = "exact-average",
) -> DecayLaw:
    """Ω(t) under the averaged evolution (2.8)/(2.9) of either damper.

    Parameters
    ----------
    lam, omega0_rad_s : float
        λ = A/C (0 < λ < 1) and ω₀ (rad/s).
    damper : FluidDamper or FlywheelDamper
    omega_initial_rad_s : float
        Ω at t = 0, rad/s; the conical precession (2.3) must exist there.
    t_s : array_like, shape (m,)
        Output times since the start, s, non-decreasing, ≥ 0.
    law : {"exact-average", "closed-form"}
        "exact-average": Ω̇ = εQ₁(Ω) with cos²β₀ kept (closed form for the fluid damper,
        DOP853 at rtol 1e-11 for the flywheel). "closed-form": (3.1) for the fluid damper,
        (3.4) for the flywheel (both with cos²β₀ ≈ 1).
    """
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    check_precession_exists(lam, omega0, omega_initial_rad_s, field="omega_initial_rad_s")
    t = _as_times(t_s)
    if np.any(np.diff(t) < 0):
        raise ParameterValueError("t_s", "times must be non-decreasing")
    if law not in LAWS:
        raise ParameterValueError("law", f"must be one of {LAWS}, got {law!r}")
    w0 = omega_initial_rad_s
    exact = law == "exact-average"
    success, message = True, "closed form"
    if isinstance(damper, FluidDamper):
        if exact:
            omega = fluid_exact_closed_form(lam, omega0, damper, w0, t)
        else:
            omega = w0 * np.exp(-fluid_alpha_per_s(lam, omega0, damper) * t)
    elif exact:
        if t.size == 0 or t[-1] == 0.0:
            omega = np.full_like(t, w0)
        else:
            sol = solve_ivp(
                lambda _t, y: [averaged_rate(lam, omega0, damper, y[0])],
                (0.0, float(t[-1])),
                [w0],
                method="DOP853",
                t_eval=t,
                rtol=1e-11,
                atol=1e-14 * abs(w0),
            )
            success, message = bool(sol.success), str(sol.message)
            omega = sol.y[0] if sol.success else np.full_like(t, np.nan)
    else:
        omega = closed_form_34(flywheel_coefficients(lam, omega0, damper), w0, t)
    if isinstance(damper, FlywheelDamper) and not exact:
        coef = flywheel_coefficients(lam, omega0, damper)
        rates = np.array([rate_33(coef, w) for w in omega])
    else:
        rates = np.array([averaged_rate(lam, omega0, damper, w, exact_cos2=exact) for w in omega])
    return DecayLaw(
        t_s=t,
        omega_rad_s=omega,
        tau_local_s=_local_tau(rates, omega),
        law=law,
        success=success,
        message=message,
    )


def synchronous_limit_s(
    lam: float, omega0_rad_s: float, damper: Damper, omega_initial_rad_s: float, l_max: int = 8
) -> float:
    """Time for the exact averaged law to bring |Ω| down to the largest resonance of (2.7).

    Below that value the spin harmonics lock onto the natural oscillations of the axis
    (P₀ ≈ ω₀√(4 − 3λ), l = 1) and the averaged theory (2.8), with it every comparison with the
    full equations, loses its O(ε) accuracy (§2). Computed as the quadrature
    t = ∫ dΩ/|εQ₁(Ω)| from the resonance to |Ω₀|.

    Returns
    -------
    float
        Seconds; 0.0 if |Ω₀| is already at or below the resonance, inf without dissipation.
    """
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    check_precession_exists(lam, omega0, omega_initial_rad_s, field="omega_initial_rad_s")
    w_res = largest_resonance(lam, omega0, l_max=l_max).omega_rad_s
    x0 = abs(omega_initial_rad_s)
    if x0 <= w_res:
        return 0.0
    if averaged_rate(lam, omega0, damper, x0) == 0.0:
        return math.inf

    def dt_dw(w: float) -> float:
        return -1.0 / averaged_rate(lam, omega0, damper, w)

    # in ln Ω the integrand varies slowly (≈ τ for an exponential law)
    value, _ = quad(lambda u: math.exp(u) * dt_dw(math.exp(u)), math.log(w_res), math.log(x0))
    return float(value)
