"""Domain of applicability of the exponential decay law (4.1), §4 of the damping paper.

The averaged law τΩ̇ + Ω = 0 (4.1), i.e. (3.1) with the factor cos²β₀(Ω) dropped, describes
the quasi-stationary rotations with error O(ε) over times ~ε⁻¹ where

* the conditions (2.7) hold along the way — the solution must stay above the largest
  resonant Ω, since crossing a resonance can spoil the averaging (§2); and
* cos²β₀(Ω) ≥ cos2_min (0.99 in the paper), so that dropping cos²β₀ costs at most 1 − cos2_min.

Since sin β₀ = λΩ/(ω₀(4 − 3λ)) (2.3), the second bound is the closed form
|Ω| ≤ ω₀(4 − 3λ)√(1 − cos2_min)/λ; for λ = 0.05 it is 7.7ω₀, and for the Salyut-7 complexes
(λ = 0.056, ω₀ = 0.067 deg/s) the domain is 0.13 ≤ |Ω| ≤ 0.46 deg/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from spinlab.parameter_checks import (
    ParameterValueError,
    check_finite,
    check_inertia_ratio,
    check_positive,
)
from spinlab.physics.conical_precession import existence_limit_rad_s
from spinlab.physics.resonances import MAX_HARMONIC, Resonance, resonances

__all__ = ["ApplicabilityDomain", "applicability_domain", "cos2_bound_rad_s"]


@dataclass(frozen=True)
class ApplicabilityDomain:
    """The band omega_min ≤ |Ω| ≤ omega_max where the exponential law (4.1) applies.

    Attributes
    ----------
    omega_min_rad_s : float
        Lower bound on |Ω|: the largest resonant Ω of (2.7), rad/s.
    omega_max_rad_s : float
        Upper bound on |Ω|: where cos²β₀(Ω) falls to cos2_min, rad/s.
    limited_by_min : str
        What sets the lower bound, e.g. "resonance l=1 (2.7)".
    limited_by_max : str
        What sets the upper bound, e.g. "cos²β₀ ≥ 0.99".
    is_empty : bool
        True when omega_min ≥ omega_max (e.g. for λ ≳ 0.17 at cos2_min = 0.99): no spin
        rate satisfies both conditions.
    cos2_min : float
        The threshold used.
    omega_existence_rad_s : float
        Bound ω₀(4 − 3λ)/λ beyond which the conical precession (2.3) does not exist, rad/s.
    p0_at_min_rad_s : float
        P₀ at the lower bound, rad/s (the quantity the paper quotes as "1.96ω₀").
    resonances : tuple of Resonance
        All resonances of (2.7) for l = 1..l_max, sorted by Ω.
    """

    omega_min_rad_s: float
    omega_max_rad_s: float
    limited_by_min: str
    limited_by_max: str
    is_empty: bool
    cos2_min: float
    omega_existence_rad_s: float
    p0_at_min_rad_s: float
    resonances: tuple[Resonance, ...]

    def contains(self, omega_rad_s: float) -> bool:
        """Whether |Ω| lies in the closed band [omega_min, omega_max]."""
        return self.omega_min_rad_s <= abs(omega_rad_s) <= self.omega_max_rad_s


def cos2_bound_rad_s(lam: float, omega0_rad_s: float, cos2_min: float = 0.99) -> float:
    """Largest |Ω| with cos²β₀(Ω) ≥ cos2_min, ω₀(4 − 3λ)√(1 − cos2_min)/λ, from (2.3).

    Parameters
    ----------
    lam : float
        Inertia ratio λ = A/C, 0 < λ < 1.
    omega0_rad_s : float
        Orbital rate ω₀ > 0, rad/s.
    cos2_min : float, optional
        Threshold on cos²β₀, 0 < cos2_min < 1.

    Returns
    -------
    float
        The bound on |Ω|, rad/s.
    """
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    c2 = check_finite("cos2_min", cos2_min)
    if not 0.0 < c2 < 1.0:
        raise ParameterValueError("cos2_min", f"must satisfy 0 < cos2_min < 1, got {c2!r}")
    return omega0 * (4.0 - 3.0 * lam) * math.sqrt(1.0 - c2) / lam


def applicability_domain(
    lam: float, omega0_rad_s: float, cos2_min: float = 0.99, l_max: int = 8
) -> ApplicabilityDomain:
    """Domain of the exponential decay law (4.1): between the largest resonance of (2.7) and
    the bound cos²β₀(Ω) ≥ cos2_min.

    Parameters
    ----------
    lam : float
        Inertia ratio λ = A/C, 0 < λ < 1.
    omega0_rad_s : float
        Orbital rate ω₀ > 0, rad/s.
    cos2_min : float, optional
        Threshold on cos²β₀(Ω), 0 < cos2_min < 1; the paper uses 0.99.
    l_max : int, optional
        Highest harmonic of (2.7) searched. For λ below about 0.8 higher harmonics resonate
        at smaller Ω and the lower bound is set by l = 1; near λ = 1 the roots of higher
        harmonics crowd towards the existence limit, so the bound is the maximum over all
        l ≤ l_max.

    Returns
    -------
    ApplicabilityDomain
        Bounds on |Ω| in rad/s and what sets each.

    Raises
    ------
    ParameterValueError
        For λ outside (0, 1), ω₀ ≤ 0, cos2_min outside (0, 1) or l_max outside [1, 200];
        ``field`` names the parameter.

    Examples
    --------
    >>> import math
    >>> d = applicability_domain(0.056, math.radians(0.067))
    >>> round(math.degrees(d.omega_min_rad_s), 2), round(math.degrees(d.omega_max_rad_s), 2)
    (0.13, 0.46)
    """
    omega_max = cos2_bound_rad_s(lam, omega0_rad_s, cos2_min)
    if isinstance(l_max, bool) or not isinstance(l_max, int) or not 1 <= l_max <= MAX_HARMONIC:
        raise ParameterValueError("l_max", f"must be an integer in [1, {MAX_HARMONIC}]")
    found = resonances(lam, omega0_rad_s, l_max=l_max)
    if found:
        top = max(found, key=lambda r: r.omega_rad_s)
        omega_min, p0_min = top.omega_rad_s, top.p0_rad_s
        limited_by_min = f"resonance l={top.l} (2.7)"
    else:
        # Only P₀ ≠ 0 of (2.7) is left; the decay law then holds down to (but not at) Ω = 0.
        omega_min, p0_min = 0.0, 0.0
        limited_by_min = "P₀ ≠ 0 (2.7)"
    return ApplicabilityDomain(
        omega_min_rad_s=omega_min,
        omega_max_rad_s=omega_max,
        limited_by_min=limited_by_min,
        limited_by_max=f"cos²β₀ ≥ {cos2_min:g}",
        is_empty=omega_min >= omega_max,
        cos2_min=float(cos2_min),
        omega_existence_rad_s=existence_limit_rad_s(lam, omega0_rad_s),
        p0_at_min_rad_s=p0_min,
        resonances=found,
    )
