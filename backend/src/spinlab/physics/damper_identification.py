"""Damper identification: the damper parameter that reproduces a fitted τ through the averaged law.

A fit of (4.2) to the measured ω₁ gives a decay time τ (with its interval) over the measured
rates Ω_lo ≤ |Ω| ≤ Ω_hi. Under the averaged law Ω̇ = εQ₁(Ω) of §3 the same rates are traversed
in the time ∫ dΩ/|Ω̇|, and the exponential with the same start and end takes τ·ln(Ω_hi/Ω_lo);
so the law's decay time over those rates is the log-rate average of its local decay time
τ_loc(Ω) = −Ω/Ω̇:

    τ_eff = ⟨τ_loc⟩ = (1/ln(Ω_hi/Ω_lo)) ∫ τ_loc(Ω) d ln Ω,     τ_loc(Ω) at a single rate.

(:func:`effective_tau_s`). For the two dampers of §3 τ_loc is (P₀ = Ω/k, k = (4 − 3λ)/(4(1 − λ)),
c² = cos²β₀(Ω) = 1 − ν²Ω², ν = λ/(ω₀(4 − 3λ)); c² = 1 in the closed forms (3.1), (3.3)):

* fluid (3.1):  τ_loc = 2k / (ω₀² R c²),  R = (R₂₂ + R₃₃)/A, so τ_eff = 2k⟨c⁻²⟩/(ω₀² R);
* flywheel (3.3): τ_loc = 2k [(κ₂ − P₀²)²/P₀² + κ₁²] / (ε κ₁ ω₀² (n₂² + n₃²) c²), so

      τ_eff = K/(ε κ₁) · [κ₂² A₋ − 2κ₂ A₀ + A₊ + κ₁² A₀],   K = 2k/(ω₀²(n₂² + n₃²)),

  with the averages A_m = ⟨P₀^m / c²⟩ (m = −2, 0, 2).

The map from the free parameter to τ_eff is therefore known in closed form, and its shape
decides the identification (:func:`identify_damper`):

* R (fluid) and ε = J/A (flywheel): τ ∝ 1/parameter, monotone; the interval of τ maps to the
  interval of the parameter with its ends swapped. J/A must stay below 1: a τ that needs
  J/A ≥ 1 is unreachable.
* κ₁: τ = (K/ε)(G/κ₁ + A₀κ₁), G = κ₂²A₋ − 2κ₂A₀ + A₊, is not monotone: it has the minimum
  τ_min = 2(K/ε)√(A₀G) at κ₁* = √(G/A₀) (friction that best matches the precession frequency
  damps fastest). A τ above τ_min is reproduced by two values of κ₁, a weak and a strong
  friction, both reported; a τ below τ_min by none.
* κ₂: τ is a parabola in κ₂ with the minimum at κ₂* = A₀/A₋ (the spring tuned to the
  precession); on κ₂ ≥ 0 a τ between τ_min and τ(κ₂ = 0) has two solutions, above τ(0) only
  the stiff one.

The interval of the parameter is the set {p : τ_lo ≤ τ_eff(p) ≤ τ_hi} — the preimage of the
interval of τ, which carries the interval's coverage over whatever the map's shape. On a
non-monotone map it is one interval around both solutions when τ_lo ≤ τ_min, else one
interval per branch.

Units: SI; rates rad/s, times s, R in s, κ₁ in 1/s, κ₂ in 1/s².
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from spinlab.parameter_checks import (
    ParameterValueError,
    check_finite,
    check_inertia_ratio,
    check_positive,
)
from spinlab.physics.averaged_decay import LAWS, omega_over_p0, sin_beta0_per_omega
from spinlab.physics.conical_precession import check_precession_exists
from spinlab.physics.dampers import Damper, FluidDamper, FlywheelDamper

__all__ = [
    "FLUID_PARAMETERS",
    "FLYWHEEL_PARAMETERS",
    "DamperIdentification",
    "IdentifiedValue",
    "effective_tau_s",
    "identify_damper",
    "parameter_values_at_tau",
    "with_parameter",
]

#: Free parameters of the fluid damper.
FLUID_PARAMETERS = ("r22_plus_r33_over_a_s",)
#: Free parameters of the flywheel damper (one of them; the others are given).
FLYWHEEL_PARAMETERS = ("j_over_a", "kappa1_per_s", "kappa2_per_s2")

#: Gauss–Legendre nodes of the averages over ln Ω: the integrands are polynomials in P₀² and
#: P₀⁻² times 1/cos²β₀, smooth on the rates where (2.3) exists, and 64 nodes integrate them to
#: rounding error over any range of rates of practical width.
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(64)


@dataclass(frozen=True)
class _Averages:
    """⟨c⁻²⟩, ⟨P₀⁻²c⁻²⟩, ⟨P₀²c⁻²⟩ over ln Ω on the rate range (c² = cos²β₀ or 1)."""

    a0: float
    a_minus: float
    a_plus: float


def _averages(
    lam: float, omega0: float, omega_lo: float, omega_hi: float, exact_cos2: bool
) -> _Averages:
    if omega_hi == omega_lo:
        x = np.array([math.log(omega_lo)])
        w = np.array([1.0])
    else:
        lo, hi = math.log(omega_lo), math.log(omega_hi)
        x = 0.5 * (hi + lo) + 0.5 * (hi - lo) * _NODES
        w = 0.5 * _WEIGHTS
    omega = np.exp(x)
    nu = sin_beta0_per_omega(lam, omega0)
    inv_c2 = 1.0 / (1.0 - (nu * omega) ** 2) if exact_cos2 else np.ones_like(omega)
    p2 = (omega / omega_over_p0(lam)) ** 2
    return _Averages(
        a0=float(np.dot(w, inv_c2)),
        a_minus=float(np.dot(w, inv_c2 / p2)),
        a_plus=float(np.dot(w, inv_c2 * p2)),
    )


def _checked_range(
    lam: float, omega0: float, omega_range_rad_s: Sequence[float]
) -> tuple[float, float]:
    try:
        lo, hi = (abs(float(v)) for v in omega_range_rad_s)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError(
            "omega_range_rad_s", "must be a pair (Ω_lo, Ω_hi) of rates"
        ) from exc
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo == 0.0 or lo > hi:
        raise ParameterValueError(
            "omega_range_rad_s",
            f"must satisfy 0 < |Ω_lo| <= |Ω_hi| with finite ends, got ({lo!r}, {hi!r})",
        )
    check_precession_exists(lam, omega0, hi, field="omega_range_rad_s")
    return lo, hi


def _checked_law(law: str) -> bool:
    if law not in LAWS:
        raise ParameterValueError("law", f"must be one of {LAWS}, got {law!r}")
    return law == "exact-average"


def _flywheel_factor(lam: float, omega0: float, damper: FlywheelDamper) -> float:
    """K = 2k/(ω₀²(n₂² + n₃²)), s², the prefactor of τ_eff = K/(εκ₁)·[…]."""
    return 2.0 * omega_over_p0(lam) / (omega0**2 * damper.transverse_axis2)


def _tau_of(lam: float, omega0: float, damper: Damper, av: _Averages) -> float:
    if isinstance(damper, FluidDamper):
        r = damper.r22_plus_r33_over_a_s
        return math.inf if r == 0.0 else 2.0 * omega_over_p0(lam) * av.a0 / (omega0**2 * r)
    eps, k1, k2 = damper.j_over_a, damper.kappa1_per_s, damper.kappa2_per_s2
    if eps == 0.0 or k1 == 0.0 or damper.transverse_axis2 == 0.0:
        return math.inf
    bracket = k2 * k2 * av.a_minus - 2.0 * k2 * av.a0 + av.a_plus + k1 * k1 * av.a0
    return _flywheel_factor(lam, omega0, damper) * bracket / (eps * k1)


def effective_tau_s(
    lam: float,
    omega0_rad_s: float,
    damper: Damper,
    omega_range_rad_s: Sequence[float],
    *,
    law: str = "exact-average",
) -> float:
    """Decay time of the averaged law of §3 over a range of rates, ⟨−Ω/Ω̇⟩ over ln Ω.

    The time the law (2.8)/(2.9) — (3.1) or (3.3) with ``law="closed-form"`` — takes from
    |Ω| = Ω_hi down to Ω_lo, divided by ln(Ω_hi/Ω_lo): the τ of the exponential (4.2) that
    joins the same rates in the same time. At a single rate (Ω_lo = Ω_hi) the local −Ω/Ω̇.

    Parameters
    ----------
    lam, omega0_rad_s : float
        λ = A/C (0 < λ < 1) and ω₀ (rad/s).
    damper : FluidDamper or FlywheelDamper
    omega_range_rad_s : (float, float)
        (Ω_lo, Ω_hi), the measured rates, 0 < |Ω_lo| <= |Ω_hi| below the existence limit of
        (2.3); signs are ignored.
    law : {"exact-average", "closed-form"}
        Keep cos²β₀(Ω) (the exact average) or set it to 1 as (3.1) and (3.3) do.

    Returns
    -------
    float
        τ_eff, s; ``math.inf`` for a damper that dissipates nothing (R = 0, ε = 0, κ₁ = 0 or
        an axis along Ox₁).

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) for λ, ω₀, the range or the law out of bounds.
    """
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    lo, hi = _checked_range(lam, omega0, omega_range_rad_s)
    exact = _checked_law(law)
    return _tau_of(lam, omega0, damper, _averages(lam, omega0, lo, hi, exact))


@dataclass(frozen=True)
class IdentifiedValue:
    """One value of the free parameter that reproduces τ, with its interval.

    Attributes
    ----------
    value : float
        The parameter (SI: R in s, J/A dimensionless, κ₁ in 1/s, κ₂ in 1/s²).
    interval : (float or None, float or None)
        The connected part of {p : τ_lo ≤ τ_eff(p) ≤ τ_hi} that contains ``value``. An end is
        ``None`` where the set reaches the edge of the parameter's admissible range (0, ∞, or
        J/A → 1), e.g. for an interval of τ open on that side.
    branch : str
        "monotone" for R and J/A; for κ₁ and κ₂ "below-optimum" or "above-optimum": on which
        side of the parameter that damps fastest (κ₁*, κ₂*) the value lies.
    damper : FluidDamper or FlywheelDamper
        The given damper with the free parameter set to ``value``.
    """

    value: float
    interval: tuple[float | None, float | None]
    branch: str
    damper: Damper


@dataclass(frozen=True)
class DamperIdentification:
    """Result of :func:`identify_damper`.

    Attributes
    ----------
    parameter : str
        The free parameter.
    solutions : tuple of IdentifiedValue
        Every value that reproduces τ, in increasing order: one for R and J/A, one or two for
        κ₁ and κ₂; empty when τ is unreachable.
    confidence_set : tuple of (float or None, float or None)
        {p : τ_lo ≤ τ_eff(p) ≤ τ_hi} as disjoint intervals in increasing order (ends as in
        ``IdentifiedValue.interval``); it can be non-empty when τ itself is unreachable but
        its interval is not.
    tau_s : float
        The τ identified, s.
    tau_interval_s : (float or None, float or None)
        Its interval, as given.
    tau_reachable_s : (float, float or None)
        The smallest and largest τ_eff the free parameter can give with the others fixed (None:
        unbounded), s.
    optimum : float or None
        For κ₁ and κ₂, the value that gives the smallest τ (κ₁*, κ₂*); None otherwise.
    omega_range_rad_s : (float, float)
        The rates the law was averaged over.
    law : str
    success : bool
        True when at least one value reproduces τ.
    message : str
        What was found, or why nothing was.
    """

    parameter: str
    solutions: tuple[IdentifiedValue, ...]
    confidence_set: tuple[tuple[float | None, float | None], ...]
    tau_s: float
    tau_interval_s: tuple[float | None, float | None]
    tau_reachable_s: tuple[float, float | None]
    optimum: float | None
    omega_range_rad_s: tuple[float, float]
    law: str
    success: bool
    message: str


def _checked_tau(
    tau_s: float, tau_interval_s: Sequence[float | None]
) -> tuple[float, float | None, float | None]:
    tau = check_positive("tau_s", tau_s)
    try:
        raw_lo, raw_hi = tau_interval_s
    except (TypeError, ValueError) as exc:
        raise ParameterValueError(
            "tau_interval_s", "must be a pair (lo, hi), None for an open end"
        ) from exc
    lo = None if raw_lo is None else check_finite("tau_interval_s", raw_lo)
    hi = None if raw_hi is None else check_finite("tau_interval_s", raw_hi)
    if (lo is not None and not 0.0 <= lo <= tau) or (hi is not None and hi < tau):
        raise ParameterValueError(
            "tau_interval_s", f"must satisfy 0 <= lo <= τ <= hi, got ({lo!r}, {hi!r}) for τ={tau!r}"
        )
    return tau, lo, hi


def _quadratic_roots(a: float, b: float, c: float) -> tuple[float, float] | None:
    """Real roots r₁ <= r₂ of a·x² + b·x + c = 0 (a > 0), or None; computed without the
    cancellation of the textbook formula."""
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        return None
    q = -0.5 * (b + math.copysign(math.sqrt(disc), b))
    r1, r2 = q / a, (c / q if q != 0.0 else q / a)
    return (min(r1, r2), max(r1, r2))


def identify_damper(
    damper: Damper,
    free_parameter: str,
    tau_s: float,
    tau_interval_s: Sequence[float | None],
    lam: float,
    omega0_rad_s: float,
    omega_range_rad_s: Sequence[float],
    *,
    law: str = "exact-average",
) -> DamperIdentification:
    """The value of one damper parameter that makes the averaged law reproduce a fitted τ.

    Solves τ_eff(p) = τ for the free parameter p with the others as given in ``damper``
    (:func:`effective_tau_s`; the closed forms are in the module notes), and maps the
    interval of τ to the set of p compatible with it.

    Parameters
    ----------
    damper : FluidDamper or FlywheelDamper
        The damper model with the known parameters; the value of the free one is ignored.
    free_parameter : str
        "r22_plus_r33_over_a_s" (fluid), or "j_over_a", "kappa1_per_s", "kappa2_per_s2"
        (flywheel).
    tau_s : float
        The fitted τ of (4.2), s, finite and > 0.
    tau_interval_s : (float or None, float or None)
        Its confidence interval (lo, hi), s, with lo <= τ <= hi; None for an open end (as in
        ``IntervalFit.tau_ci95_s``).
    lam, omega0_rad_s : float
        λ = A/C and ω₀ (rad/s).
    omega_range_rad_s : (float, float)
        The rates the τ was measured over, rad/s: best the fitted curve's |Ω| at the first and
        the last sample.
    law : {"exact-average", "closed-form"}
        The averaged law with cos²β₀ kept, or (3.1)/(3.3).

    Returns
    -------
    DamperIdentification
        ``success`` False with a ``message`` when no value of the parameter reproduces τ
        (below the shortest τ the damper can give, or needing J/A >= 1).

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) before any computation for: a parameter the damper does not have,
        τ not finite and positive, an interval that does not contain τ, λ, ω₀, the range or
        the law out of bounds, or given parameters with which the damper dissipates nothing
        whatever the free one (κ₁ = 0 or J/A = 0 given, or an axis along Ox₁).
    """
    allowed = FLUID_PARAMETERS if isinstance(damper, FluidDamper) else FLYWHEEL_PARAMETERS
    if free_parameter not in allowed:
        raise ParameterValueError(
            "free_parameter", f"must be one of {allowed} for this damper, got {free_parameter!r}"
        )
    tau, tau_lo, tau_hi = _checked_tau(tau_s, tau_interval_s)
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    lo, hi = _checked_range(lam, omega0, omega_range_rad_s)
    exact = _checked_law(law)
    if isinstance(damper, FlywheelDamper):
        if damper.transverse_axis2 == 0.0:
            raise ParameterValueError(
                "axis", "an axis along Ox₁ is not excited by the precession (2.3): no damping"
            )
        for name, value in (("j_over_a", damper.j_over_a), ("kappa1_per_s", damper.kappa1_per_s)):
            if free_parameter != name and value == 0.0:
                raise ParameterValueError(
                    name, "is zero: the flywheel then dissipates nothing, whatever the free one"
                )
    av = _averages(lam, omega0, lo, hi, exact)
    solve = (
        _solve_inverse
        if free_parameter in ("r22_plus_r33_over_a_s", "j_over_a")
        else (_solve_quadratic)
    )
    found = solve(damper, free_parameter, tau, tau_lo, tau_hi, lam, omega0, av)
    return DamperIdentification(
        parameter=free_parameter,
        solutions=found.solutions,
        confidence_set=found.confidence_set,
        tau_s=tau,
        tau_interval_s=(tau_lo, tau_hi),
        tau_reachable_s=found.tau_reachable_s,
        optimum=found.optimum,
        omega_range_rad_s=(lo, hi),
        law=law,
        success=bool(found.solutions),
        message=found.message,
    )


@dataclass(frozen=True)
class _Solved:
    solutions: tuple[IdentifiedValue, ...]
    confidence_set: tuple[tuple[float | None, float | None], ...]
    tau_reachable_s: tuple[float, float | None]
    optimum: float | None
    message: str


def parameter_values_at_tau(
    damper: Damper,
    free_parameter: str,
    tau_s: float,
    lam: float,
    omega0_rad_s: float,
    omega_range_rad_s: Sequence[float],
    *,
    law: str = "exact-average",
) -> tuple[float, ...]:
    """Every admissible value of the free parameter with τ_eff = ``tau_s``, in increasing order.

    The inverse of :func:`effective_tau_s` in the free parameter: one value for R and J/A (none
    if it would need J/A >= 1), none, one or two for κ₁ and κ₂ (κ >= 0). No interval, no
    checks of the given parameters beyond those of :func:`identify_damper`'s inputs.

    Raises
    ------
    ParameterValueError
        As :func:`identify_damper` for the parameter, λ, ω₀, the range and the law; for τ not
        finite and positive.
    """
    allowed = FLUID_PARAMETERS if isinstance(damper, FluidDamper) else FLYWHEEL_PARAMETERS
    if free_parameter not in allowed:
        raise ParameterValueError(
            "free_parameter", f"must be one of {allowed} for this damper, got {free_parameter!r}"
        )
    tau = check_positive("tau_s", tau_s)
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    lo, hi = _checked_range(lam, omega0, omega_range_rad_s)
    av = _averages(lam, omega0, lo, hi, _checked_law(law))
    if free_parameter in ("r22_plus_r33_over_a_s", "j_over_a"):
        c = _tau_of(lam, omega0, with_parameter(damper, free_parameter, 1.0), av)
        value = c / tau
        return () if free_parameter == "j_over_a" and value >= 1.0 else (value,)
    qmap = _quadratic_map(damper, free_parameter, lam, omega0, av)
    found = qmap.roots(tau) if tau >= qmap.tau_min else None
    if found is None:
        return ()
    return tuple(sorted({v for v in found if v >= 0.0}))


def with_parameter(damper: Damper, name: str, value: float) -> Damper:
    """The damper with parameter ``name`` set to ``value`` (a name checked by the caller)."""
    if isinstance(damper, FluidDamper):
        return replace(damper, r22_plus_r33_over_a_s=value)
    if name == "j_over_a":
        return replace(damper, j_over_a=value)
    if name == "kappa1_per_s":
        return replace(damper, kappa1_per_s=value)
    return replace(damper, kappa2_per_s2=value)


def _solve_inverse(
    damper: Damper,
    name: str,
    tau: float,
    tau_lo: float | None,
    tau_hi: float | None,
    lam: float,
    omega0: float,
    av: _Averages,
) -> _Solved:
    """R or J/A: τ_eff = C/p, C = τ_eff at p = 1."""
    c = _tau_of(lam, omega0, with_parameter(damper, name, 1.0), av)
    upper_bound = 1.0 if name == "j_over_a" else math.inf
    reachable_lo = c / upper_bound if math.isfinite(upper_bound) else 0.0

    def invert(t: float | None) -> float | None:
        # τ → 0 needs p → ∞, τ → ∞ needs p → 0; ends beyond the admissible range are open.
        if t is None or t == 0.0:
            return None
        p = c / t
        return None if p >= upper_bound else p

    p_lo = None if tau_hi is None else c / tau_hi
    p_hi = invert(tau_lo)
    if p_lo is not None and p_lo >= upper_bound:
        interval_set: tuple[tuple[float | None, float | None], ...] = ()
    else:
        interval_set = ((p_lo, p_hi),)
    value = c / tau
    if value >= upper_bound:
        return _Solved(
            solutions=(),
            confidence_set=interval_set,
            tau_reachable_s=(reachable_lo, None),
            optimum=None,
            message=(
                f"τ = {tau:.6g} s is shorter than this flywheel can give with J/A < 1 "
                f"(τ > {reachable_lo:.6g} s at these rates): no J/A reproduces it"
            ),
        )
    solution = IdentifiedValue(
        value=value,
        interval=interval_set[0],
        branch="monotone",
        damper=with_parameter(damper, name, value),
    )
    return _Solved(
        solutions=(solution,),
        confidence_set=interval_set,
        tau_reachable_s=(reachable_lo, None),
        optimum=None,
        message=f"{name} = {value:.6g} reproduces τ = {tau:.6g} s (τ ∝ 1/{name}: one solution)",
    )


@dataclass(frozen=True)
class _QuadraticMap:
    """τ_eff(p) = level as the quadratic a·p² + b·p + c = 0 whose coefficients depend on the
    level linearly: (a, b, c) = (a, b0 + b1·level, c0 + c1·level)."""

    a: float
    b0: float
    b1: float
    c0: float
    c1: float
    optimum: float
    tau_min: float
    tau_at_zero: float

    def roots(self, level: float) -> tuple[float, float] | None:
        return _quadratic_roots(self.a, self.b0 + self.b1 * level, self.c0 + self.c1 * level)


def _quadratic_map(
    damper: Damper, name: str, lam: float, omega0: float, av: _Averages
) -> _QuadraticMap:
    assert isinstance(damper, FlywheelDamper)
    factor = _flywheel_factor(lam, omega0, damper)
    eps, k1, k2 = damper.j_over_a, damper.kappa1_per_s, damper.kappa2_per_s2
    if name == "kappa1_per_s":
        # τ = (K/ε)(G/κ₁ + A₀κ₁)  ⇔  A₀κ₁² − (ετ/K)κ₁ + G = 0
        g = k2 * k2 * av.a_minus - 2.0 * k2 * av.a0 + av.a_plus
        return _QuadraticMap(
            a=av.a0,
            b0=0.0,
            b1=-eps / factor,
            c0=g,
            c1=0.0,
            optimum=math.sqrt(g / av.a0),
            tau_min=2.0 * factor * math.sqrt(av.a0 * g) / eps,
            tau_at_zero=math.inf,
        )
    # τ = (K/(εκ₁))(A₋κ₂² − 2A₀κ₂ + A₊ + κ₁²A₀)  ⇔  A₋κ₂² − 2A₀κ₂ + (A₊ + κ₁²A₀ − εκ₁τ/K) = 0
    base = av.a_plus + k1 * k1 * av.a0
    return _QuadraticMap(
        a=av.a_minus,
        b0=-2.0 * av.a0,
        b1=0.0,
        c0=base,
        c1=-eps * k1 / factor,
        optimum=av.a0 / av.a_minus,
        tau_min=factor * (base - av.a0 * av.a0 / av.a_minus) / (eps * k1),
        tau_at_zero=factor * base / (eps * k1),
    )


def _solve_quadratic(
    damper: Damper,
    name: str,
    tau: float,
    tau_lo: float | None,
    tau_hi: float | None,
    lam: float,
    omega0: float,
    av: _Averages,
) -> _Solved:
    """κ₁ or κ₂: τ_eff(p) = 0 is a quadratic in p for every level of τ."""
    qmap = _quadratic_map(damper, name, lam, omega0, av)
    roots, optimum, tau_min, tau_at_zero = qmap.roots, qmap.optimum, qmap.tau_min, qmap.tau_at_zero

    def admissible(p: float) -> float | None:
        # κ ≥ 0; an end at or below 0 means the set reaches the edge κ = 0
        return None if p <= 0.0 else p

    confidence: list[tuple[float | None, float | None]] = []
    outer = None if tau_hi is None else roots(tau_hi)
    inner = None if tau_lo is None or tau_lo <= tau_min else roots(tau_lo)
    if tau_hi is None or outer is not None:
        left = None if outer is None else admissible(outer[0])
        right = None if outer is None else outer[1]
        if inner is None:
            confidence.append((left, right))
        else:
            if inner[0] > 0.0:
                confidence.append((left, inner[0]))
            confidence.append((max(inner[1], 0.0) or None, right))

    solutions: list[IdentifiedValue] = []
    found = roots(tau) if tau >= tau_min else None
    if found is not None:
        for value, branch in ((found[0], "below-optimum"), (found[1], "above-optimum")):
            if value < 0.0 or (solutions and value == solutions[-1].value):
                continue
            piece = next(
                iv
                for iv in confidence
                if (iv[0] is None or iv[0] <= value * (1 + 1e-12))
                and (iv[1] is None or value <= iv[1] * (1 + 1e-12))
            )
            solutions.append(
                IdentifiedValue(
                    value=value,
                    interval=piece,
                    branch=branch,
                    damper=with_parameter(damper, name, value),
                )
            )
    symbol = "κ₁" if name == "kappa1_per_s" else "κ₂"
    if not solutions:
        message = (
            f"τ = {tau:.6g} s is shorter than the shortest decay time this damper gives at "
            f"these rates, τ_min = {tau_min:.6g} s at {symbol} = {optimum:.6g}: no {symbol} "
            "reproduces it"
        )
    elif len(solutions) == 2:
        message = (
            f"two values of {symbol} reproduce τ = {tau:.6g} s: {solutions[0].value:.6g} and "
            f"{solutions[1].value:.6g}, on either side of {symbol}* = {optimum:.6g}, which "
            f"damps fastest (τ_min = {tau_min:.6g} s); the decay alone cannot tell them apart"
        )
    else:
        message = (
            f"{symbol} = {solutions[0].value:.6g} reproduces τ = {tau:.6g} s (the other root of "
            f"the τ({symbol}) parabola is negative: τ exceeds τ({symbol} = 0) = "
            f"{tau_at_zero:.6g} s)"
        )
    return _Solved(
        solutions=tuple(solutions),
        confidence_set=tuple(confidence),
        tau_reachable_s=(tau_min, None),
        optimum=optimum,
        message=message,
    )
