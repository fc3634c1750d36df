"""Non-gravitational external moments about the longitudinal axis: the ⟨m₁⟩ term of (2.9).

(2.9) reads Ω̇ = 2ε(AP₀)⁻¹⟨Φ₁⟩ + εA⁻¹⟨m₁⟩: the damper drains energy, an external moment m₁
about Ox₁ may pump it in or out. §4 names two candidates for the observed braking and rules
them out by order of magnitude: the eddy-current moment induced by the Earth's magnetic field
and the non-potential aerodynamic moment. Two model moments let an analyst redo that check:

* a constant moment m₁ = M_c (for example a residual thruster or aerodynamic torque);
* a linear dissipative moment m₁ = −kω₁ (the form of an eddy-current moment, k ≥ 0).

Both are given per unit A: M_c/A in rad/s², k/A in 1/s. Along the conical precession (2.3)
ω₁ = Ω, so ⟨m₁⟩/A = M_c/A − (k/A)Ω, and the averaged law becomes

    Ω̇ = εQ₁(Ω) + M_c/A − (k/A)Ω.

Closed forms (K = k/A, M = M_c/A, εα of (3.1), ν = λ/(ω₀(4 − 3λ)) so that sin β₀ = νΩ):

* moment alone, M only:     Ω = Ω₀ + Mt                                     (linear in t)
* moment alone, K only:     Ω = Ω₀ e^(−Kt)                                   (exponential)
* fluid (3.1) + M + K:      Ω = Ω_∞ + (Ω₀ − Ω_∞) e^(−(εα + K)t),  Ω_∞ = M/(εα + K)
* fluid exact + K (M = 0):  Ω̇ = −cΩ + dΩ³ with c = εα + K, d = εαν², a Bernoulli equation:
  Ω⁻² = d/c + (Ω₀⁻² − d/c) e^(2ct)

Other combinations (the exact fluid average with M ≠ 0, the flywheel with either moment) have
no elementary solution and are integrated by :mod:`spinlab.physics.averaged_evolution`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab.parameter_checks import (
    ParameterValueError,
    check_finite,
    check_inertia_ratio,
    check_nonnegative,
    check_positive,
)
from spinlab.physics.averaged_decay import averaged_rate, fluid_alpha_per_s
from spinlab.physics.conical_precession import check_precession_exists
from spinlab.physics.dampers import Damper, FluidDamper

__all__ = [
    "NO_MOMENT",
    "ExternalMoment",
    "RequiredMoments",
    "averaged_rate_with_moment",
    "constant_moment_for_tau",
    "constant_moment_largest_gap",
    "external_moment",
    "external_moment_from_si",
    "fluid_with_moment_closed_form",
    "linear_moment_for_tau",
    "moment_alone_closed_form",
    "required_external_moments",
]


@dataclass(frozen=True)
class ExternalMoment:
    """m₁/A = M_c/A − (k/A)ω₁ about the longitudinal axis Ox₁, per unit axial moment A.

    Attributes
    ----------
    constant_over_a_rad_s2 : float
        M_c/A, rad/s² (either sign: positive spins up for Ω > 0).
    linear_over_a_per_s : float
        k/A ≥ 0, 1/s: the dissipative moment −kω₁.
    """

    constant_over_a_rad_s2: float = 0.0
    linear_over_a_per_s: float = 0.0

    @property
    def is_zero(self) -> bool:
        """Whether both parts vanish."""
        return self.constant_over_a_rad_s2 == 0.0 and self.linear_over_a_per_s == 0.0

    def averaged(self, omega_rad_s: float) -> float:
        """⟨m₁⟩/A along (2.3), where ω₁ = Ω: M_c/A − (k/A)Ω, rad/s²."""
        return self.constant_over_a_rad_s2 - self.linear_over_a_per_s * omega_rad_s


#: No external moment: the paper's examples of §3.
NO_MOMENT = ExternalMoment()


def external_moment(
    constant_over_a_rad_s2: float = 0.0, linear_over_a_per_s: float = 0.0
) -> ExternalMoment:
    """Validated :class:`ExternalMoment` (per unit A); k/A must be finite and ≥ 0."""
    return ExternalMoment(
        check_finite("constant_over_a_rad_s2", constant_over_a_rad_s2),
        check_nonnegative("linear_over_a_per_s", linear_over_a_per_s),
    )


def external_moment_from_si(
    constant_n_m: float, linear_n_m_s: float, a_kg_m2: float
) -> ExternalMoment:
    """:class:`ExternalMoment` from M_c in N·m, k in N·m·s and the axial moment A in kg·m²."""
    a = check_positive("a_kg_m2", a_kg_m2)
    return ExternalMoment(
        check_finite("constant_n_m", constant_n_m) / a,
        check_nonnegative("linear_n_m_s", linear_n_m_s) / a,
    )


def averaged_rate_with_moment(
    lam: float,
    omega0_rad_s: float,
    damper: Damper | None,
    moment: ExternalMoment,
    omega_rad_s: float,
    exact_cos2: bool = True,
) -> float:
    """Ω̇ = εQ₁(Ω) + ⟨m₁⟩/A of (2.9), rad/s²; ``damper`` None means no damper (Q₁ = 0)."""
    damping = (
        0.0 if damper is None else averaged_rate(lam, omega0_rad_s, damper, omega_rad_s, exact_cos2)
    )
    return damping + moment.averaged(omega_rad_s)


def _times(t_s: ArrayLike) -> NDArray[np.float64]:
    t = np.atleast_1d(np.asarray(t_s, dtype=np.float64))
    if t.ndim != 1 or not np.all(np.isfinite(t)) or np.any(t < 0):
        raise ParameterValueError("t_s", "times must be finite and >= 0 (measured from t₀)")
    return t


def moment_alone_closed_form(
    moment: ExternalMoment, omega_initial_rad_s: float, t_s: ArrayLike
) -> NDArray[np.float64]:
    """Ω(t) under the external moment alone (no damper): Ω̇ = M − KΩ, rad/s.

    Ω = Ω₀ + Mt for K = 0 (linear in t), otherwise Ω = M/K + (Ω₀ − M/K)e^(−Kt)
    (for M = 0 the exponential Ω₀e^(−Kt)).
    """
    w0 = check_finite("omega_initial_rad_s", omega_initial_rad_s)
    t = _times(t_s)
    m, k = moment.constant_over_a_rad_s2, moment.linear_over_a_per_s
    if k == 0.0:
        return w0 + m * t
    w_inf = m / k
    return w_inf + (w0 - w_inf) * np.exp(-k * t)


def fluid_with_moment_closed_form(
    lam: float,
    omega0_rad_s: float,
    damper: FluidDamper,
    moment: ExternalMoment,
    omega_initial_rad_s: float,
    t_s: ArrayLike,
    law: str = "closed-form",
) -> NDArray[np.float64]:
    """Ω(t) of the fluid damper's averaged law with the external moment, rad/s.

    Parameters
    ----------
    lam, omega0_rad_s : float
        λ = A/C (0 < λ < 1) and ω₀ (rad/s).
    damper : FluidDamper
        (R₂₂ + R₃₃)/A of (3.1).
    moment : ExternalMoment
    omega_initial_rad_s : float
        Ω₀, rad/s.
    t_s : array_like, shape (m,)
        Times since the start, s (≥ 0).
    law : {"closed-form", "exact-average"}
        "closed-form": (3.1) with cos²β₀ ≈ 1, Ω̇ = −(εα + K)Ω + M, solved as
        Ω_∞ + (Ω₀ − Ω_∞)e^(−(εα + K)t). "exact-average": cos²β₀ kept, only for M = 0, the
        Bernoulli solution Ω⁻² = d/c + (Ω₀⁻² − d/c)e^(2ct), c = εα + K, d = εαν².

    Raises
    ------
    ParameterValueError
        ``field`` "law" for an unknown law, or "exact-average" with M ≠ 0 (no closed form).
    """
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    w0 = check_finite("omega_initial_rad_s", omega_initial_rad_s)
    check_precession_exists(lam, omega0, w0, field="omega_initial_rad_s")
    t = _times(t_s)
    ea = fluid_alpha_per_s(lam, omega0, damper)
    c = ea + moment.linear_over_a_per_s
    m = moment.constant_over_a_rad_s2
    if law == "closed-form":
        if c == 0.0:
            return w0 + m * t
        w_inf = m / c
        return w_inf + (w0 - w_inf) * np.exp(-c * t)
    if law != "exact-average":
        raise ParameterValueError("law", f"must be 'closed-form' or 'exact-average', got {law!r}")
    if m != 0.0:
        raise ParameterValueError(
            "law",
            "the exact average with a constant moment has no closed form; integrate it with "
            "spinlab.physics.averaged_evolution",
        )
    if w0 == 0.0 or c == 0.0:
        return np.full_like(t, w0)
    nu = lam / (omega0 * (4.0 - 3.0 * lam))
    ratio = ea * nu * nu / c
    inv2 = ratio + (1.0 / (w0 * w0) - ratio) * np.exp(2.0 * c * t)
    return math.copysign(1.0, w0) / np.sqrt(inv2)


def linear_moment_for_tau(tau_s: float) -> float:
    """k/A that alone gives the decay time τ: Ω̇ = −(k/A)Ω is (4.1) with k/A = 1/τ, 1/s."""
    return 1.0 / check_positive("tau_s", tau_s)


def constant_moment_for_tau(tau_s: float, omega_initial_rad_s: float, interval_s: float) -> float:
    """M_c/A that alone removes the same spin over an interval as the exponential law, rad/s².

    A constant moment brakes linearly, Ω = Ω₀ + (M_c/A)t, so it cannot follow (4.2) over a
    whole interval; the equivalent one takes Ω from Ω₀ to Ω₀e^(−T/τ) over the interval T:
    M_c/A = −Ω₀(1 − e^(−T/τ))/T. As T → 0 this is the initial slope −Ω₀/τ; the sign opposes Ω₀.
    """
    tau = check_positive("tau_s", tau_s)
    w0 = check_finite("omega_initial_rad_s", omega_initial_rad_s)
    interval = check_positive("interval_s", interval_s)
    return -w0 * -math.expm1(-interval / tau) / interval


def constant_moment_largest_gap(
    tau_s: float, omega_initial_rad_s: float, interval_s: float
) -> tuple[float, float]:
    """Largest gap between the constant moment's line and the exponential (4.2) it replaces.

    With M = M_c/A of :func:`constant_moment_for_tau`, f(t) = Ω₀ + Mt − Ω₀e^(−t/τ) vanishes at
    both ends of [0, T] and has one extremum, where e^(−t/τ) = c := −Mτ/Ω₀ = (1 − e^(−x))/x,
    x = T/τ: t* = −τ ln c and |f(t*)| = |Ω₀|·g with g = δ + (1 − δ) ln(1 − δ), δ = 1 − c.
    For Ω₀ > 0 the line runs above the exponential (f is concave). Small x would cancel
    digits in both δ and g, so there they come from their series: δ = x/2 − x²/6 + x³/24 − …,
    g = Σ_{n≥2} δⁿ/(n(n − 1)).

    Returns
    -------
    gap_rad_s, at_s : float
        |f(t*)| in rad/s (the most a measured Ω could tell the two apart by) and t* in s.
    """
    tau = check_positive("tau_s", tau_s)
    w0 = check_finite("omega_initial_rad_s", omega_initial_rad_s)
    interval = check_positive("interval_s", interval_s)
    x = interval / tau
    if x < 1e-2:
        # δ = Σ_{n≥1} (−1)^(n+1) xⁿ/(n + 1)!; the first term left out is below 1e-19·δ.
        delta = sum((-1) ** (n + 1) * x**n / math.factorial(n + 1) for n in range(1, 8))
    else:
        delta = 1.0 + math.expm1(-x) / x
    if delta < 0.1:
        g = sum(delta**n / (n * (n - 1)) for n in range(2, 24))
    else:
        g = delta + (1.0 - delta) * math.log1p(-delta)
    return abs(w0) * g, -tau * math.log1p(-delta)


@dataclass(frozen=True)
class RequiredMoments:
    """How large either external moment would have to be, alone, to give an observed τ.

    Attributes
    ----------
    tau_s : float
        The observed decay time, s.
    omega_initial_rad_s, interval_s : float
        Ω₀ and the interval T the constant moment is matched over.
    linear_over_a_per_s : float
        k/A = 1/τ, 1/s.
    constant_over_a_rad_s2 : float
        M_c/A of :func:`constant_moment_for_tau`, rad/s² (signed).
    linear_n_m_s, constant_n_m : float or None
        k (N·m·s) and M_c (N·m) for the given A; None without A.
    """

    tau_s: float
    omega_initial_rad_s: float
    interval_s: float
    linear_over_a_per_s: float
    constant_over_a_rad_s2: float
    linear_n_m_s: float | None
    constant_n_m: float | None


def required_external_moments(
    tau_s: float, omega_initial_rad_s: float, interval_s: float, a_kg_m2: float | None = None
) -> RequiredMoments:
    """The linear and the constant moment that would each, alone, explain an observed τ (§4).

    Parameters
    ----------
    tau_s : float
        Observed decay time τ of (4.1), s (5.9–10 days in §4).
    omega_initial_rad_s : float
        Ω₀ at the start of the interval, rad/s.
    interval_s : float
        Length of the free-motion interval, s.
    a_kg_m2 : float, optional
        Axial moment of inertia A, kg·m², to express the moments in N·m·s and N·m.
    """
    k = linear_moment_for_tau(tau_s)
    m = constant_moment_for_tau(tau_s, omega_initial_rad_s, interval_s)
    a = None if a_kg_m2 is None else check_positive("a_kg_m2", a_kg_m2)
    return RequiredMoments(
        tau_s=float(tau_s),
        omega_initial_rad_s=float(omega_initial_rad_s),
        interval_s=float(interval_s),
        linear_over_a_per_s=k,
        constant_over_a_rad_s2=m,
        linear_n_m_s=None if a is None else k * a,
        constant_n_m=None if a is None else m * a,
    )
