"""Resonance values of Ω, conditions (2.6) and (2.7) of the damping paper.

The series (2.5) for the quasi-stationary rotations exist and are unique when, with
d₁ = 7 − 6λ − 9λ(1 − λ) sin²β₀ and d₂ = 3(1 − λ)(4 − 3λ) cos²β₀,

* (2.7), perturbations independent of the orbital position u = ω₀t:
  (lP₀)⁴ − d₁(lP₀ω₀)² + d₂ω₀⁴ ≠ 0 and P₀ ≠ 0, l = 0, 1, 2, ...;
* (2.6), perturbations 2π-periodic in u:
  (lω₀ + mP₀)⁴ − d₁ω₀²(lω₀ + mP₀)² + d₂ω₀⁴ ≠ 0 and lω₀ + mP₀ ≠ 0, |l| + |m| > 0.

The quartic is the characteristic polynomial of the small oscillations of the symmetry axis
about the conical precession: at β₀ = 0 its roots are exactly (x/ω₀)² = 4 − 3λ and 3(1 − λ),
so a resonance is a harmonic of the spin (or of spin and orbit) hitting one of those two
natural frequencies. β₀ and P₀ both depend on Ω (2.3), and the resonances are solved with that
dependence kept: with w = Ω/ω₀, P₀/ω₀ = μw, sin β₀ = νw, μ = 4(1 − λ)/(4 − 3λ),
ν = λ/(4 − 3λ), so (2.7) is an exact quadratic in w² and (2.6) an exact quartic in w.

The resonances are points on the Ω axis. (The paper's "largest resonant value 1.96ω₀" for
λ = 0.05 is the value of P₀ at the l = 1 resonance; Ω there is 1.99ω₀.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from numpy.polynomial import Polynomial

from spinlab.parameter_checks import (
    ParameterValueError,
    check_finite,
    check_inertia_ratio,
    check_positive,
)

__all__ = [
    "Resonance",
    "condition_26",
    "condition_27",
    "largest_resonance",
    "resonances",
]

#: Hard cap on harmonic orders, to bound the work of one call.
MAX_HARMONIC = 200


@dataclass(frozen=True)
class Resonance:
    """One resonant value of Ω.

    Attributes
    ----------
    l : int
        For (2.7): the harmonic of the spin angle ψ (multiplies P₀). For (2.6): the harmonic
        of the orbital position u (multiplies ω₀), as in the paper.
    m : int or None
        For (2.6): the harmonic of ψ (multiplies P₀); None for (2.7).
    omega_rad_s : float
        The resonant spin rate Ω > 0, rad/s.
    omega_over_omega0 : float
        Ω/ω₀.
    p0_rad_s : float
        P₀(Ω) at the resonance, rad/s.
    beta0_rad : float
        β₀(Ω) at the resonance, rad.
    condition : str
        "(2.7)" or "(2.6)".
    kind : str
        "natural frequency" when the quartic vanishes, "commensurability" when
        lω₀ + mP₀ = 0.
    """

    l: int
    m: int | None
    omega_rad_s: float
    omega_over_omega0: float
    p0_rad_s: float
    beta0_rad: float
    condition: str
    kind: str


def _coefficients(lam: float) -> tuple[float, float, float, float, float]:
    mu = 4.0 * (1.0 - lam) / (4.0 - 3.0 * lam)
    nu = lam / (4.0 - 3.0 * lam)
    k = 9.0 * lam * (1.0 - lam)
    e = 7.0 - 6.0 * lam
    g = 3.0 * (1.0 - lam) * (4.0 - 3.0 * lam)
    return mu, nu, k, e, g


def _check_common(lam: float, omega0_rad_s: float) -> tuple[float, float]:
    return check_inertia_ratio(lam), check_positive("omega0_rad_s", omega0_rad_s)


def _check_order(field: str, value: int, minimum: int) -> int:
    if isinstance(value, bool) or int(value) != value:
        raise ParameterValueError(field, f"must be an integer, got {value!r}")
    n = int(value)
    if not minimum <= n <= MAX_HARMONIC:
        raise ParameterValueError(field, f"must lie in [{minimum}, {MAX_HARMONIC}], got {n}")
    return n


def condition_27(
    lam: float,
    omega0_rad_s: float,
    omega_rad_s: float,
    l: int,
) -> float:
    """Left-hand side of the first condition (2.7), divided by ω₀⁴ (dimensionless).

    Parameters
    ----------
    lam : float
        Inertia ratio λ = A/C, 0 < λ < 1.
    omega0_rad_s : float
        Orbital rate ω₀, rad/s.
    omega_rad_s : float
        Spin rate Ω, rad/s; the conical precession must exist there.
    l : int
        Harmonic of ψ.

    Returns
    -------
    float
        (lP₀/ω₀)⁴ − d₁(lP₀/ω₀)² + d₂ at this Ω; zero at a resonance.
    """
    return condition_26(lam, omega0_rad_s, omega_rad_s, 0, l)


def condition_26(
    lam: float,
    omega0_rad_s: float,
    omega_rad_s: float,
    l: int,
    m: int,
) -> float:
    """Left-hand side of the first condition (2.6), divided by ω₀⁴ (dimensionless).

    ``l`` multiplies ω₀ and ``m`` multiplies P₀, as in the paper; (2.7) is the case l = 0
    with the paper's l renamed m.
    """
    lam, omega0 = _check_common(lam, omega0_rad_s)
    omega = check_finite("omega_rad_s", omega_rad_s)
    mu, nu, k, e, g = _coefficients(lam)
    w = omega / omega0
    s = (nu * w) ** 2
    if s >= 1.0:
        raise ParameterValueError(
            "omega_rad_s", "no conical precession at this Ω: |λΩ| ≥ ω₀|4 − 3λ| (2.3)"
        )
    y = l + m * mu * w
    d1 = e - k * s
    d2 = g * (1.0 - s)
    return y**4 - d1 * y**2 + d2


def _roots_27(lam: float, lh: int) -> list[float]:
    """Positive roots w = Ω/ω₀ of (2.7) for harmonic l ≥ 1, quadratic in z = w²."""
    mu, nu, k, e, g = _coefficients(lam)
    a = lh**4 * mu**4 + k * nu**2 * lh**2 * mu**2
    b = e * lh**2 * mu**2 + g * nu**2
    c = g
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        return []
    # Both roots are positive (a, b, c > 0); this pairing avoids cancellation.
    q = 0.5 * (b + math.sqrt(disc))
    z_max = 1.0 / nu**2
    roots = sorted({q / a, c / q})
    return [math.sqrt(z) for z in roots if 0.0 < z < z_max]


def _real_roots_in(poly: Polynomial, lo: float, hi: float) -> list[float]:
    if poly.degree() < 1:
        return []
    out: list[float] = []
    deriv = poly.deriv()
    for r in poly.roots():
        if abs(r.imag) > 1e-7 * max(1.0, abs(r.real)):
            continue
        x = float(r.real)
        for _ in range(3):
            # Newton polishing: companion-matrix roots lose digits for clustered roots.
            d = float(deriv(x))
            if d == 0.0:
                break
            x -= float(poly(x)) / d
        if lo < x < hi:
            out.append(x)
    return sorted(out)


def _roots_26(lam: float, lh: int, m: int) -> list[tuple[float, str]]:
    mu, nu, k, e, g = _coefficients(lam)
    w = Polynomial([0.0, 1.0])
    y = Polynomial([float(lh), m * mu])
    f = y**4 - e * y**2 + k * nu**2 * w**2 * y**2 + g - g * nu**2 * w**2
    w_max = 1.0 / nu
    found = [(x, "natural frequency") for x in _real_roots_in(f.trim(), 0.0, w_max)]
    if m != 0:
        x = -lh / (m * mu)
        if 0.0 < x < w_max:
            found.append((x, "commensurability"))
    return found


def _make(
    lam: float, omega0: float, w: float, lh: int, m: int | None, condition: str, kind: str
) -> Resonance:
    mu, nu, *_ = _coefficients(lam)
    return Resonance(
        l=lh,
        m=m,
        omega_rad_s=w * omega0,
        omega_over_omega0=w,
        p0_rad_s=mu * w * omega0,
        beta0_rad=math.asin(nu * w),
        condition=condition,
        kind=kind,
    )


def resonances(
    lam: float, omega0_rad_s: float, l_max: int = 8, m_max: int | None = None
) -> tuple[Resonance, ...]:
    """Resonance values Ω > 0 of conditions (2.7), or of (2.6) when ``m_max`` is given.

    β₀(Ω) and P₀(Ω) of (2.3) are kept exactly, not linearised in Ω.

    Parameters
    ----------
    lam : float
        Inertia ratio λ = A/C, 0 < λ < 1.
    omega0_rad_s : float
        Orbital rate ω₀ > 0, rad/s.
    l_max : int, optional
        (2.7): harmonics l = 1..l_max of ψ. (2.6): orbital harmonics |l| ≤ l_max.
    m_max : int or None, optional
        (2.6) only: spin harmonics |m| ≤ m_max. Pairs (l, m) and (−l, −m) give the same
        condition and are reported once, with m > 0, or m = 0 and l > 0.

    Returns
    -------
    tuple of Resonance
        Sorted by Ω. Only Ω inside the existence range of (2.3) are returned. The point
        Ω = 0 (P₀ = 0), always resonant, is not listed.
    """
    lam, omega0 = _check_common(lam, omega0_rad_s)
    out: list[Resonance] = []
    if m_max is None:
        l_max = _check_order("l_max", l_max, 1)
        for lh in range(1, l_max + 1):
            for w in _roots_27(lam, lh):
                out.append(_make(lam, omega0, w, lh, None, "(2.7)", "natural frequency"))
    else:
        l_max = _check_order("l_max", l_max, 0)
        m_max = _check_order("m_max", m_max, 0)
        for m in range(0, m_max + 1):
            for lh in range(-l_max, l_max + 1):
                if m == 0 and lh <= 0:
                    continue
                for w, kind in _roots_26(lam, lh, m):
                    out.append(_make(lam, omega0, w, lh, m, "(2.6)", kind))
    out.sort(key=lambda r: (r.omega_rad_s, r.l, r.m if r.m is not None else 0))
    return tuple(out)


def largest_resonance(lam: float, omega0_rad_s: float, l_max: int = 8) -> Resonance:
    """The resonance of (2.7) with the largest Ω, over harmonics l = 1..l_max.

    For 0 < λ < 1 this is the l = 1 root near P₀ = ω₀√(4 − 3λ).

    Raises
    ------
    RuntimeError
        If (2.7) has no resonance with Ω > 0 in the existence range (not the case for
        any 0 < λ < 1 with l_max ≥ 1, but kept as a guard).
    """
    found = resonances(lam, omega0_rad_s, l_max=l_max)
    if not found:
        raise RuntimeError("conditions (2.7) have no resonance in the existence range")
    return max(found, key=lambda r: r.omega_rad_s)
