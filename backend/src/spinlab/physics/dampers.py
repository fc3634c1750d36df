"""Damper models of §3 of the damping paper: viscous-fluid cavity and elastic flywheel.

Both are described per unit axial moment of inertia A of the carrier body, so no absolute
inertia is needed anywhere in the orientation-regime numerics.

* :class:`FluidDamper` — a cavity with viscous fluid at small Reynolds numbers (example 1,
  Chernousko's model). Only R₂₂ + R₃₃ enters the averaged evolution; it is given divided by A
  (unit: s), with the small parameter ε absorbed in it.
* :class:`FluidCavityDamper` — the same cavity with Chernousko's whole symmetric tensor R
  (kg·m²·s, stored per unit A, unit s), for the full equations: the fluid acts on the body as
  the moment m = Rω̈ + ω×(Rω̇) (:mod:`spinlab.physics.fluid_damper_motion`). Its averaged law
  depends on R₂₂ + R₃₃ only, so :meth:`FluidCavityDamper.averaged` is the shortcut above.
* :class:`FlywheelDamper` — a symmetric flywheel of axial moment J on an axis n, with viscous
  friction g₁ and spring g₂ (example 2): ε = J/A, κ₁ = g₁/J (1/s), κ₂ = g₂/J (1/s²). Its
  equation (ERRATA: dots restored) is q̈ + κ₁q̇ + κ₂q + n·ω̇ = 0, and along the conical
  precession (2.3) it has the periodic solution (3.2).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab.parameter_checks import (
    ParameterValueError,
    check_nonnegative,
    check_positive,
    check_unit_axis,
)

#: Relative tolerance on the symmetry and on negative eigenvalues of the cavity tensor R.
TENSOR_TOLERANCE = 1e-12

__all__ = [
    "Damper",
    "FluidCavityDamper",
    "FluidDamper",
    "FlywheelDamper",
    "fluid_cavity_damper",
    "fluid_cavity_damper_from_tensor",
    "fluid_damper",
    "flywheel_damper",
    "flywheel_periodic_solution",
]


@dataclass(frozen=True)
class FluidDamper:
    """Viscous-fluid damper of example 1, §3.

    Attributes
    ----------
    r22_plus_r33_over_a_s : float
        (R₂₂ + R₃₃)/A of Chernousko's matrix R, s (≥ 0; ε absorbed).
    """

    r22_plus_r33_over_a_s: float


@dataclass(frozen=True)
class FluidCavityDamper:
    """Viscous-fluid cavity of example 1, §3, with the whole tensor R of Chernousko's model.

    Attributes
    ----------
    r_over_a_s : tuple of tuple of float
        R/A, the symmetric positive semi-definite 3×3 tensor of the cavity in the body axes
        Ox₁x₂x₃ divided by the axial moment A, s (rows R₁ⱼ, R₂ⱼ, R₃ⱼ). R = 0 is the rigid body.
    """

    r_over_a_s: tuple[tuple[float, float, float], ...]

    @property
    def matrix(self) -> NDArray[np.float64]:
        """R/A as an array of shape (3, 3), s."""
        return np.array(self.r_over_a_s, dtype=np.float64)

    @property
    def r22_plus_r33_over_a_s(self) -> float:
        """(R₂₂ + R₃₃)/A, the only combination that enters the averaged law (3.1), s."""
        return self.r_over_a_s[1][1] + self.r_over_a_s[2][2]

    def averaged(self) -> FluidDamper:
        """The shortcut of the averaged law: a :class:`FluidDamper` with (R₂₂ + R₃₃)/A."""
        return FluidDamper(self.r22_plus_r33_over_a_s)


@dataclass(frozen=True)
class FlywheelDamper:
    """Elastic flywheel damper of example 2, §3.

    Attributes
    ----------
    j_over_a : float
        ε = J/A, flywheel axial moment over the carrier's axial moment, 0 ≤ ε < 1.
    kappa1_per_s : float
        κ₁ = g₁/J, viscous friction, 1/s (≥ 0; 0 switches dissipation off).
    kappa2_per_s2 : float
        κ₂ = g₂/J, spring stiffness, 1/s² (≥ 0).
    axis : tuple of float
        Unit vector n of the flywheel axis in the body frame Ox₁x₂x₃.
    """

    j_over_a: float
    kappa1_per_s: float
    kappa2_per_s2: float
    axis: tuple[float, float, float]

    @property
    def axis_array(self) -> NDArray[np.float64]:
        """n as an array of shape (3,)."""
        return np.array(self.axis, dtype=np.float64)

    @property
    def transverse_axis2(self) -> float:
        """n₂² + n₃², the part of the axis that the precession (2.3) excites."""
        return self.axis[1] ** 2 + self.axis[2] ** 2


Damper = FluidDamper | FlywheelDamper


def fluid_damper(r22_plus_r33_over_a_s: float) -> FluidDamper:
    """Validated :class:`FluidDamper`; raises ParameterValueError for negative damping."""
    return FluidDamper(check_nonnegative("r22_plus_r33_over_a_s", r22_plus_r33_over_a_s))


def fluid_cavity_damper(r_over_a_s: ArrayLike) -> FluidCavityDamper:
    """Validated :class:`FluidCavityDamper` from R/A, a symmetric 3×3 tensor in s.

    Raises
    ------
    ParameterValueError
        ``field`` "r_over_a_s": not a finite 3×3 array, not symmetric, or with a negative
        eigenvalue (Chernousko's R is positive definite; 0 is allowed, the rigid body). Both
        checks are relative to the largest entry, to :data:`TENSOR_TOLERANCE`.
    """
    return _cavity(r_over_a_s, "r_over_a_s", 1.0)


def fluid_cavity_damper_from_tensor(r_kg_m2_s: ArrayLike, a_kg_m2: float) -> FluidCavityDamper:
    """:class:`FluidCavityDamper` from R in kg·m²·s and the carrier's axial moment A in kg·m².

    Raises
    ------
    ParameterValueError
        ``field`` "r_kg_m2_s" as in :func:`fluid_cavity_damper`, or "a_kg_m2" (not > 0).
    """
    a = check_positive("a_kg_m2", a_kg_m2)
    return _cavity(r_kg_m2_s, "r_kg_m2_s", a)


def _cavity(r: ArrayLike, field: str, a: float) -> FluidCavityDamper:
    try:
        m = np.asarray(r, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError(field, "must be a 3×3 array of real numbers") from exc
    if m.shape != (3, 3):
        raise ParameterValueError(field, f"must have shape (3, 3), got {m.shape}")
    if not np.all(np.isfinite(m)):
        raise ParameterValueError(field, "entries must be finite")
    scale = float(np.max(np.abs(m)))
    if float(np.max(np.abs(m - m.T))) > TENSOR_TOLERANCE * scale:
        raise ParameterValueError(field, "must be symmetric (R_ij = R_ji)")
    m = 0.5 * (m + m.T) / a
    if scale > 0.0 and float(np.min(np.linalg.eigvalsh(m))) < -TENSOR_TOLERANCE * scale / a:
        raise ParameterValueError(
            field, "must be positive semi-definite: a negative eigenvalue would pump energy in"
        )
    rows = tuple((float(x[0]), float(x[1]), float(x[2])) for x in m)
    return FluidCavityDamper(rows)


def flywheel_damper(
    j_over_a: float,
    kappa1_per_s: float,
    kappa2_per_s2: float,
    axis: Sequence[float] | NDArray[np.float64],
) -> FlywheelDamper:
    """Validated :class:`FlywheelDamper`.

    Raises
    ------
    ParameterValueError
        ``field`` is "j_over_a" (outside [0, 1)), "kappa1_per_s" / "kappa2_per_s2" (negative
        or not finite) or "axis" (not three finite components, zero, or not of unit length).
    """
    eps = check_nonnegative("j_over_a", j_over_a)
    if eps >= 1.0:
        # With ε ≥ 1 the flywheel outweighs the body: the mass matrix of (1.1) can be singular.
        raise ParameterValueError("j_over_a", f"must satisfy 0 <= J/A < 1, got {eps!r}")
    k1 = check_nonnegative("kappa1_per_s", kappa1_per_s)
    k2 = check_nonnegative("kappa2_per_s2", kappa2_per_s2)
    n = check_unit_axis(axis)
    return FlywheelDamper(eps, k1, k2, (float(n[0]), float(n[1]), float(n[2])))


def flywheel_periodic_solution(
    damper: FlywheelDamper, omega0_rad_s: float, p0_rad_s: float, beta0_rad: float, gamma: float
) -> tuple[float, float]:
    """The flywheel angle and rate on the conical precession, solution (3.2).

    q = φ₀(γ, Ω) = ω₀P₀cos β₀ {[(κ₂ − P₀²)n₃ − κ₁P₀n₂] cos γ + [(κ₂ − P₀²)n₂ + κ₁P₀n₃] sin γ} / D,
    D = (κ₂ − P₀²)² + κ₁²P₀², and q̇ = P₀ ∂φ₀/∂γ.

    Parameters
    ----------
    damper : FlywheelDamper
    omega0_rad_s : float
        Orbital rate ω₀, rad/s.
    p0_rad_s, beta0_rad : float
        P₀(Ω) (rad/s) and β₀(Ω) (rad) of the precession (2.3).
    gamma : float
        Spin angle γ, rad.

    Returns
    -------
    (float, float)
        q (rad) and q̇ (rad/s).

    Raises
    ------
    ValueError
        At exact resonance of an undamped spring (κ₁ = 0 and κ₂ = P₀²), where (3.2) has no
        periodic solution.
    """
    k1, k2 = damper.kappa1_per_s, damper.kappa2_per_s2
    _, n2, n3 = damper.axis
    p0 = p0_rad_s
    detune = k2 - p0 * p0
    den = detune * detune + (k1 * p0) ** 2
    if den == 0.0:
        raise ValueError("no periodic damper solution (3.2): κ₁ = 0 and κ₂ = P₀²")
    amp = omega0_rad_s * p0 * math.cos(beta0_rad) / den
    x = amp * (detune * n3 - k1 * p0 * n2)
    y = amp * (detune * n2 + k1 * p0 * n3)
    q = x * math.cos(gamma) + y * math.sin(gamma)
    qdot = p0 * (-x * math.sin(gamma) + y * math.cos(gamma))
    return q, qdot
